// Qt's `emit` keyword would collide with gs::cli::emit (cli_output.h).
#define QT_NO_EMIT
#include "robot_recording.h"

#include "ident/dataset_recorder.h"
#include "link/transport/link_text.h"
#include "robot_rows.h"

#include <QSocketNotifier>
#include <cmath>
#include <iostream>
#include <map>
#include <stdexcept>
#include <unistd.h>

namespace gs::cli {

namespace {

link::JointCentideg toCentideg(const robot::JointArray& deg) {
    link::JointCentideg out{};
    for (int j = 0; j < link::kJointCount; ++j)
        out[j] = link::centidegFromDeg(deg[j]);
    return out;
}

robot::JointArray toDeg(const link::JointCentideg& cdeg) {
    robot::JointArray out{};
    for (int j = 0; j < link::kJointCount; ++j)
        out[j] = link::degFromCentideg(cdeg[j]);
    return out;
}

void prepareSetup(RobotSession& session, const PlannedExperiment& plan, const RecordOptions& o) {
    link::RobotClient& c = session.client();
    session.command([&] { return c.stop(); });
    const bool stand = plan.entry.setup == ident::Setup::Stand;
    if (c.robotHas(link::caps::kSimSetup)) {
        session.command(
            [&] { return c.setSetup(stand ? link::SimSetup::Stand : link::SimSetup::Floor); });
        return;
    }
    if (!o.manualSetup)
        throw std::runtime_error("the robot cannot select its setup (no SET_SETUP): put it " +
                                 std::string(stand ? "on the stand" : "on the floor") +
                                 " yourself and run again with --manual-setup");
    // The operator: the link is kept alive by the client's heartbeats meanwhile.
    std::cerr << plan.entry.id << ": put the robot " << (stand ? "on the stand" : "on the floor")
              << " in the neutral pose, then press Enter" << std::endl;
    bool entered = false;
    QSocketNotifier stdinReady(STDIN_FILENO, QSocketNotifier::Read);
    QObject::connect(&stdinReady, &QSocketNotifier::activated, &stdinReady, [&] {
        std::string line;
        std::getline(std::cin, line);
        entered = true;
    });
    if (!session.waitUntil([&] { return entered || std::cin.eof(); }, 600))
        throw std::runtime_error("nobody pressed Enter within 10 minutes");
}

} // namespace

RecordOutcome recordExperiment(RobotSession& session, const PlannedExperiment& plan,
                               const RecordOptions& o) {
    link::RobotClient& c = session.client();
    RecordOutcome out;
    out.id = plan.entry.id;
    prepareSetup(session, plan, o);

    ident::RecordingSpec spec;
    spec.folder = o.folder;
    spec.experiment = plan.entry;
    spec.measuredColumns = plan.measuredColumns;
    spec.robot = o.robotId;
    spec.description = o.description;
    spec.overwrite = o.overwrite;
    ident::ExperimentRecorder recorder(spec);
    out.csvPath = recorder.csvPath();

    c.setReferences(link::JointCentideg{}); // rest in the neutral pose
    session.waitFor(o.rest_s);

    RowAssembler rows(plan.measuredColumns,
                      c.robotHas(link::caps::kMocap) && c.options().requestMocap);
    std::map<uint16_t, robot::JointArray> ours; // SET_REFS of this experiment, by seq
    bool started = false, done = false;
    int64_t t0_ms = 0;
    double lastT = -1;
    std::string writeError;
    const auto append = [&](const std::vector<RecordedRow>& ready) {
        for (const RecordedRow& r : ready) {
            if (r.t_s <= lastT + 0.5e-6 || !writeError.empty())
                continue;
            try {
                recorder.appendRow(r.t_s, r.refs_deg, r.measured);
                lastT = r.t_s;
            } catch (const std::exception& e) {
                writeError = e.what();
            }
        }
    };
    const auto c1 = QObject::connect(
        &c, &link::RobotClient::referencesSent, &c,
        [&](quint16 seq, const link::JointCentideg& refs, int) { ours[seq] = toDeg(refs); });
    const auto c2 = QObject::connect(
        &c, &link::RobotClient::feedbackReceived, &c, [&](const link::Feedback& fb) {
            if (done)
                return;
            const auto it = ours.find(fb.refSeq);
            if (!started) {
                if (it == ours.end())
                    return; // still the rest, or an older reference
                started = true;
                t0_ms = fb.robotTime_ms;
            }
            const double t =
                static_cast<int64_t>(fb.robotTime_ms - static_cast<uint32_t>(t0_ms)) / 1000.0;
            if (t > plan.duration_s + 1e-6) {
                append(rows.flush());
                done = true;
                return;
            }
            const robot::JointArray refs = it != ours.end() ? it->second : ours.rbegin()->second;
            append(rows.feedback(t, fb, refs));
        });
    const auto c3 = QObject::connect(&c, &link::RobotClient::mocapReceived, &c,
                                     [&](const link::Mocap& m) { append(rows.mocap(m)); });

    std::vector<link::JointCentideg> steps;
    for (const robot::JointArray& s : plan.steps_deg)
        steps.push_back(toCentideg(s));
    try {
        c.playSchedule(std::move(steps));
        const bool ok =
            session.waitUntil([&] { return done || !writeError.empty(); }, plan.duration_s + 3.0);
        if (!writeError.empty())
            out.message = "writing " + recorder.csvPath() + " failed: " + writeError;
        else if (!ok)
            out.message = started ? "FEEDBACK stopped before the end of the experiment"
                                  : "no FEEDBACK named the experiment's references";
    } catch (const std::exception& e) {
        out.message = e.what();
    }
    QObject::disconnect(c1);
    QObject::disconnect(c2);
    QObject::disconnect(c3);
    out.rows = recorder.rows();
    out.complete = out.message.empty();
    recorder.finish(out.complete);
    if (!out.complete)
        out.message += "; " + std::to_string(out.rows) + " rows kept, experiment marked incomplete";
    if (!session.linkLost() && c.isConnected())
        session.command([&] { return c.stop(); });
    return out;
}

} // namespace gs::cli
