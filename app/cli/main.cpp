// gaitstudio-cli: every engine capability from the command line (see README.md).
#include "cli_output.h"

#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
    CLI::App app{"Gait Studio command-line tool: simulate, evolve, identify and diagnose gaits and "
                 "models of the hexapod Ragno"};
    app.require_subcommand(1);
    std::function<int()> selected;
    gs::cli::addSimulateCommand(app, selected);
    gs::cli::addBenchCommand(app, selected);
    gs::cli::addCheckGaitCommand(app, selected);
#ifdef GS_CLI_HAS_EVOLVE
    gs::cli::addEvolveCommand(app, selected);
#endif
#ifdef GS_CLI_HAS_IDENT
    gs::cli::addIdentCommands(app, selected);
    gs::cli::addImportBenchCommand(app, selected);
#endif
#ifdef GS_CLI_HAS_RENDER
    gs::cli::addRenderCommand(app, selected);
#endif
#ifdef GS_CLI_HAS_ROBOT
    gs::cli::addRobotCommand(app, selected);
#endif
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : gs::cli::kExitBadInput;
    }
    return gs::cli::guarded(selected);
}
