// gaitstudio-robotd: a virtual Ragno that speaks the robot link protocol. The engine's
// simulator runs in real time (1 ms steps against the wall clock) on the floor (or on the
// stand, SET_SETUP), behind the same safety rules as the robot's firmware: watchdog, joint
// range clamping with REF_CLAMPED, ESTOP. See docs/robot-protocol.md.
//
//   gaitstudio-robotd [--listen 127.0.0.1:PORT] [--pty] [--model MODEL.json]
//                     [--token-file FILE | --token T] [--require-token] [--rate HZ]
//                     [--slots N] [--safe-speed DEG_S] [--max-connections N]
//                     [--hello-timeout-ms MS] [--max-output-kib KIB]
// The token may also come from GAITSTUDIO_ROBOT_TOKEN_FILE or GAITSTUDIO_ROBOT_TOKEN.
//
// Prints "gaitstudio-robotd: listening on tcp://ADDRESS:PORT" (and "... serial line on
// serial:/dev/pts/N" with --pty), then "gaitstudio-robotd: ready" on stdout; logs on stderr.
#include "common/error.h"
#include "robot_server.h"
#include "robotd_options.h"
#include "sim/engine.h"
#include "sim/model.h"
#include "virtual_robot.h"

#include <CLI/CLI.hpp>
#include <QCoreApplication>
#include <QSocketNotifier>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace {

int gSignalPipe[2] = {-1, -1};
extern "C" void onSignal(int) {
    const char c = 1;
    [[maybe_unused]] const ssize_t n = ::write(gSignalPipe[1], &c, 1);
}

void log(const gs::robotd::RobotController* controller, const std::string& text) {
    const long long t = controller ? controller->now_ms() : 0;
    std::fprintf(stderr, "gaitstudio-robotd [%lld.%03lld s] %s\n", t / 1000, t % 1000,
                 text.c_str());
    std::fflush(stderr);
}

int run(gs::robotd::RobotdOptions& o, int argc, char** argv) {
    using namespace gs::robotd;
    checkOptions(o);
    gs::sim::SimModel model =
        o.modelPath.empty() ? gs::sim::defaultModel() : gs::sim::loadModel(o.modelPath);
    if (!o.engine.empty())
        gs::sim::selectEngine(model, o.engine, "--engine");
    if (o.quickSolver && model.engine != gs::sim::Engine::Ode)
        gs::throwInputError("", "--quick",
                            "is ODE's iterative stepper; the model runs on the " +
                                gs::sim::engineName(model.engine) + " engine");
    if (o.quickSolver)
        model.solver.stepper = gs::sim::Stepper::Quick;

    QCoreApplication app(argc, argv);
    const RobotController* controllerPtr = nullptr;
    const auto logFn = [&controllerPtr](const std::string& text) { log(controllerPtr, text); };

    VirtualRobot robot(model, o.safeSpeed_deg_s);
    AuthGuard auth(o.token, o.tokenRequired());
    ControllerConfig config;
    config.robotName = o.name;
    config.maxFeedbackRate_hz = o.maxFeedbackRate_hz;
    config.store.gaitSlots = o.gaitSlots;
    config.store.ranges = model.robot.range_deg;
    config.helloTimeout_ms = o.helloTimeout_ms;
    RobotController controller(robot, auth, config, logFn);
    controllerPtr = &controller;
    ServerLimits limits;
    limits.maxConnections = o.maxConnections;
    limits.maxOutgoing_bytes = static_cast<qint64>(o.maxOutput_kib) * 1024;
    RobotServer server(controller, logFn, limits);

    QString error;
    if (!server.listen(o.address, o.port, &error)) {
        std::cerr << "error: --listen " << o.listen << ": " << error.toStdString() << std::endl;
        return 1;
    }
    const QString host = o.address.protocol() == QAbstractSocket::IPv6Protocol
                             ? "[" + o.address.toString() + "]"
                             : o.address.toString();
    std::cout << "gaitstudio-robotd: listening on tcp://" << host.toStdString() << ":"
              << server.port() << "\n";
    if (o.pty) {
        std::string path, ptyError;
        if (!server.openPty(&path, &ptyError)) {
            std::cerr << "error: --pty: " << ptyError << std::endl;
            return 1;
        }
        std::cout << "gaitstudio-robotd: serial line on serial:" << path << "\n";
    }
    log(&controller, "model \"" + model.name + "\"" +
                         (o.modelPath.empty() ? "" : " from " + o.modelPath) + " on the " +
                         gs::sim::engineName(model.engine) + " engine" +
                         (auth.required() ? ", HELLO token required" : "") + ", FEEDBACK up to " +
                         std::to_string(o.maxFeedbackRate_hz) + " Hz");

    if (::pipe(gSignalPipe) == 0) {
        std::signal(SIGINT, onSignal);
        std::signal(SIGTERM, onSignal);
    }
    QSocketNotifier quitNotifier(gSignalPipe[0], QSocketNotifier::Read);
    QObject::connect(&quitNotifier, &QSocketNotifier::activated, &app, [&] { app.quit(); });

    server.start();
    std::cout << "gaitstudio-robotd: ready" << std::endl;
    const int code = app.exec();
    const RobotController::Defences& d = controller.defences();
    log(&controller, "stopping; " + std::to_string(server.overruns()) + " overruns (" +
                         std::to_string(server.skipped_ms()) + " ms of simulation dropped); " +
                         std::to_string(server.connectionsAccepted()) + " connections, " +
                         std::to_string(server.connectionsRefused()) + " refused (cap), " +
                         std::to_string(d.helloTimeouts) + " closed without HELLO, " +
                         std::to_string(d.overflows) + " dropped for not reading, " +
                         std::to_string(d.errorsSuppressed) + " ERRORs suppressed, " +
                         std::to_string(d.floodsClosed) + " closed for flooding before HELLO, " +
                         std::to_string(d.authRejected) + " wrong tokens, " +
                         std::to_string(d.authLocked) + " HELLOs from locked addresses");
    return code;
}

} // namespace

int main(int argc, char** argv) {
    gs::robotd::RobotdOptions o;
    CLI::App cli{"gaitstudio-robotd: a virtual Ragno (the engine's simulator in real time) behind "
                 "the robot link protocol"};
    cli.add_option("--listen", o.listen,
                   "ADDRESS:PORT to listen on (default 127.0.0.1:5555; port 0: any free port)");
    cli.add_flag("--pty", o.pty, "Also offer a pseudo-terminal as the robot's serial line");
    cli.add_option("--model", o.modelPath, "Model file (default: bundled Ragno, no effects)");
    cli.add_option("--token", o.token,
                   "HELLO token (required on a non-loopback address; visible in ps: prefer "
                   "--token-file or GAITSTUDIO_ROBOT_TOKEN)");
    cli.add_option("--token-file", o.tokenFile,
                   "File holding the HELLO token (its first line); must not be readable by others");
    cli.add_flag("--require-token", o.requireToken, "Check the token even on a loopback address");
    cli.add_option("--rate", o.maxFeedbackRate_hz,
                   "Highest FEEDBACK rate offered, Hz (default 100)");
    cli.add_option("--slots", o.gaitSlots, "Gait slots (default 8)");
    cli.add_option(
        "--safe-speed", o.safeSpeed_deg_s,
        "Joint speed of moves the host did not command (STOP, watchdog), deg/s (default 60)");
    cli.add_option("--name", o.name, "Robot name in HELLO_REPLY");
    cli.add_flag("--quick", o.quickSolver, "ODE's iterative stepper (faster, less exact)");
    cli.add_option("--engine", o.engine,
                   "Physics engine: ode (the paper's, default) or mujoco (when built with it)");
    cli.add_option("--max-connections", o.maxConnections,
                   "TCP connections at once; more are closed at once (default 16)");
    cli.add_option("--hello-timeout-ms", o.helloTimeout_ms,
                   "Close a connection that is not admitted by HELLO within this (default 5000)");
    cli.add_option("--max-output-kib", o.maxOutput_kib,
                   "Drop a connection that leaves this much output unread, KiB (default 256)");
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = cli.exit(e);
        return code == 0 ? 0 : 2;
    }
    try {
        return run(o, argc, argv);
    } catch (const gs::InputError& e) {
        std::cerr << "error: " << e.what() << std::endl;
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << std::endl;
        return 1;
    }
}
