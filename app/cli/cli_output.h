#pragma once
// Output conventions of gaitstudio-cli: with --json one JSON object on stdout, human text
// otherwise; errors on stderr (with --json one object {"error", "file", "key", "value"}); exit
// code 2 for bad input, 1 for other failures.
#include "common/json_util.h"

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace gs::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

struct Command {
    std::string name;
    std::function<int()> run;
};

/// Prints `result` as JSON (json = true) or as `human` text.
void emit(bool json, const Json& result, const std::string& human);
/// A progress line on stderr (overwritten in place when stderr is a terminal).
void progressLine(const std::string& text);
void endProgress();

/// Runs `body`, turning exceptions into messages on stderr and exit codes; with `json` the
/// message is a JSON object (errorJson).
int guarded(const std::function<int()>& body, bool json = false);
/// {"error": message, "file": ..., "key": ..., "value": ..., "exit_code": code}; the parts an
/// InputError names, null where it names none.
Json errorJson(const std::string& message, int exitCode, const std::string& file = {},
               const std::string& key = {}, const std::string& value = {});
/// Prints an error on stderr: "error: MESSAGE", or errorJson's object with `json`.
void printError(bool json, const Json& error);
/// True when the command line asks for JSON output (--json before any "--").
bool wantsJson(int argc, char** argv);

/// Ctrl-C support for long commands: installs a SIGINT handler that sets a flag.
void installInterruptHandler();
bool interrupted();

/// CLI11 registration of each subcommand; `selected` is set to the one to run.
void addSimulateCommand(CLI::App& app, std::function<int()>& selected);
void addBenchCommand(CLI::App& app, std::function<int()>& selected);
void addEvolveCommand(CLI::App& app, std::function<int()>& selected);
void addFig14Command(CLI::App& app, std::function<int()>& selected);
void addIdentCommands(CLI::App& app, std::function<int()>& selected);
void addRenderCommand(CLI::App& app, std::function<int()>& selected);
void addRobotCommand(CLI::App& app, std::function<int()>& selected);
void addCheckGaitCommand(CLI::App& app, std::function<int()>& selected);
void addImportBenchCommand(CLI::App& app, std::function<int()>& selected);

} // namespace gs::cli
