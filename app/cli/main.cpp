// gaitstudio-cli: every engine capability from the command line (see README.md).
#include "cli_output.h"
#include "completion.h"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"Gait Studio command-line tool: simulate, evolve, identify and diagnose gaits and "
                 "models of the hexapod Ragno"};
    app.require_subcommand(1);
    std::function<int()> selected;
    gs::cli::addSimulateCommand(app, selected);
    gs::cli::addBenchCommand(app, selected);
    gs::cli::addCheckGaitCommand(app, selected);
    gs::cli::addEvolveCommand(app, selected);
    gs::cli::addFig14Command(app, selected);
    gs::cli::addIdentCommands(app, selected);
    gs::cli::addImportBenchCommand(app, selected);
    gs::cli::addRenderCommand(app, selected);
    gs::cli::addRobotCommand(app, selected);
    // Shell integration from the definition above (packaging: completion, man pages).
    if (argc == 2 && std::string(argv[1]) == "--bash-completion") {
        std::cout << gs::cli::bashCompletion(app, "gaitstudio-cli");
        return gs::cli::kExitOk;
    }
    if (argc == 2 && std::string(argv[1]) == "--list-subcommands") {
        for (const gs::cli::SubcommandInfo& s : gs::cli::subcommandPaths(app))
            std::cout << s.path << "\t" << s.description << "\n";
        return gs::cli::kExitOk;
    }
    const bool json = gs::cli::wantsJson(argc, argv);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0)
            return app.exit(e); // --help
        if (!json) {
            // One line, as every other bad input (CLI11's own exit() adds a second).
            std::cerr << "error: " << e.what() << " (--help lists the options)\n";
            return gs::cli::kExitBadInput;
        }
        gs::cli::printError(true, gs::cli::errorJson(e.what(), gs::cli::kExitBadInput));
        return gs::cli::kExitBadInput;
    }
    return gs::cli::guarded(selected, json);
}
