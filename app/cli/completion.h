#pragma once
// Shell integration generated from the CLI11 definition, so it never drifts from the options:
// the bash completion script and the list of subcommands (one man page each).
//   gaitstudio-cli --bash-completion     the script (installed by the package)
//   gaitstudio-cli --list-subcommands    "simulate<TAB>description", ..., one a line
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace gs::cli {

struct SubcommandInfo {
    std::string path; ///< "simulate", "robot status"
    std::string description;
};
/// Every subcommand, depth first in definition order.
std::vector<SubcommandInfo> subcommandPaths(const CLI::App& app);
/// A bash completion script for `program` (subcommands, then each one's options; file names
/// for the arguments).
std::string bashCompletion(const CLI::App& app, const std::string& program);

} // namespace gs::cli
