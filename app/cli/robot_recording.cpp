// Qt's `emit` keyword would collide with gs::cli::emit (cli_output.h).
#define QT_NO_EMIT
#include "robot_recording.h"

#include <QSocketNotifier>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

namespace gs::cli {

RecordOutcome recordExperiment(RobotSession& session, const PlannedExperiment& plan,
                               const RecordOptions& o) {
    link::ExperimentRecording recording(session.client(), plan, o);
    // The operator (--manual-setup): the link is kept alive by the client's heartbeats meanwhile.
    std::unique_ptr<QSocketNotifier> stdinReady;
    QObject::connect(
        &recording, &link::ExperimentRecording::setupNeeded, &recording, [&](bool stand) {
            std::cerr << plan.entry.id << ": put the robot "
                      << (stand ? "on the stand" : "on the floor")
                      << " in the neutral pose, then press Enter" << std::endl;
            stdinReady = std::make_unique<QSocketNotifier>(STDIN_FILENO, QSocketNotifier::Read);
            QObject::connect(stdinReady.get(), &QSocketNotifier::activated, &recording, [&] {
                std::string line;
                std::getline(std::cin, line);
                stdinReady->setEnabled(false);
                recording.continueAfterSetup();
            });
        });
    recording.start();
    try {
        // Generous: the recording has its own deadlines (commands, FEEDBACK, the operator).
        const double budget = 600 + plan.duration_s + o.rest_s + 30;
        if (!session.waitUntil([&] { return recording.isFinished(); }, budget))
            recording.cancel("the recording did not finish within " +
                             std::to_string(static_cast<int>(budget)) + " s");
    } catch (const std::exception& e) { // link lost or Ctrl-C
        recording.cancel(e.what());
    }
    const RecordOutcome& out = recording.outcome();
    if (out.startFailed)
        throw std::runtime_error(out.message);
    return out;
}

} // namespace gs::cli
