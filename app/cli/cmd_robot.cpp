// gaitstudio-cli robot info|upload|play|stop|estop|clear-estop|record --robot URL [--json]
//   URL: tcp://HOST:PORT or serial:/dev/PATH (Bluetooth SPP: serial:/dev/rfcomm0)
//   robot upload GAIT.json [--slot S]          upload, verified by the robot (CRC-32)
//   (upload and play with a gait run the safety check first: refused, exit 2, unless
//   --override-safety; --model M is the model the check simulates)
//   robot play [GAIT.json] [--slot S] [--cycles N] [--time S]
//   robot record --experiments paper --out DATASET [--only ID,...] [--overwrite]
// Qt's `emit` keyword would collide with gs::cli::emit (cli_output.h).
#define QT_NO_EMIT
#include "cli_output.h"
#include "common/error.h"
#include "common/secret_file.h"
#include "common/text.h"
#include "gait/gait_file.h"
#include "link/transport/link_text.h"
#include "robot/robot.h"
#include "robot_experiments.h"
#include "robot_recording.h"
#include "robot_session.h"
#include "safety_gate.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <cstdio>
#include <optional>
#include <sstream>

namespace gs::cli {

namespace {

struct RobotArgs {
    std::string url;
    std::string token;
    std::string tokenFile;
    bool json = false;
    // upload / play
    std::string gaitPath;
    int slot = 0;
    bool overrideSafety = false;
    std::string modelPath; // the model the safety check simulates
    int cycles = 1;
    double time_s = 0;
    // record
    std::string experiments;
    std::string out;
    std::vector<std::string> only;
    bool overwrite = false;
    int rate_hz = 100;
    double rest_s = 0.5;
    bool manualSetup = false;
};

int withQt(const std::function<int()>& body) {
    static int argc = 1;
    static char name[] = "gaitstudio-cli";
    static char* argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);
    installInterruptHandler();
    return body();
}

RobotSessionOptions sessionOptions(const RobotArgs& a, int rate_hz, bool mocap) {
    RobotSessionOptions o;
    o.url = a.url;
    // --token-file, then --token, then GAITSTUDIO_ROBOT_TOKEN_FILE / GAITSTUDIO_ROBOT_TOKEN.
    o.token = resolveToken(a.token, a.tokenFile);
    o.feedbackRate_hz = rate_hz;
    o.mocap = mocap;
    return o;
}

Json statsJson(const link::RobotClient& c) {
    const link::LinkStatistics s = c.statistics();
    return {
        {"rtt_ms",
         {{"count", s.rtt_ms.count()}, {"mean", s.rtt_ms.mean()}, {"max", s.rtt_ms.max()}}},
        {"feedback", {{"frames", s.feedbackFrames}, {"rate_hz", s.feedbackRate_hz}}},
        {"set_refs",
         {{"sent", s.refsSent},
          {"interval_mean_ms", s.refInterval_ms.mean()},
          {"jitter_ms", s.refJitter_ms()},
          {"max_deviation_ms", s.maxRefDeviation_ms}}},
        {"frames_received", s.framesReceived},
        {"frames_lost", s.framesLost},
        {"crc_errors", s.decoder.crcErrors},
        {"bytes_skipped", s.decoder.bytesSkipped},
    };
}

std::string statsText(const link::RobotClient& c) {
    const link::LinkStatistics s = c.statistics();
    std::ostringstream h;
    h << "  link: round trip " << fixedDecimals(s.rtt_ms.mean(), 2) << " ms (" << s.rtt_ms.count()
      << " answers, max " << fixedDecimals(s.rtt_ms.max(), 2) << "), FEEDBACK "
      << fixedDecimals(s.feedbackRate_hz, 1) << " Hz (" << s.feedbackFrames << " frames), "
      << s.framesLost << " frames lost, " << s.decoder.crcErrors << " CRC errors\n";
    if (s.refsSent > 1)
        h << "  SET_REFS: " << s.refsSent << " sent, every "
          << fixedDecimals(s.refInterval_ms.mean(), 2) << " ms, jitter "
          << fixedDecimals(s.refJitter_ms(), 2) << " ms (max deviation "
          << fixedDecimals(s.maxRefDeviation_ms, 2) << " ms)\n";
    return h.str();
}

std::string slotsText(uint16_t mask) {
    std::string out;
    for (int s = 0; s < 16; ++s)
        if (mask & (1u << s))
            out += (out.empty() ? "" : ", ") + std::to_string(s);
    return out.empty() ? "none" : out;
}

Json statusJson(const link::Status& s) {
    return {{"state", link::robotStateText(s.state)},
            {"flags", link::statusFlagsText(s.flags)},
            {"valid_slots", s.validSlots},
            {"playing_slot", s.playingSlot == 0xFF ? -1 : int(s.playingSlot)},
            {"cycles_done", s.cyclesDone},
            {"battery_mv", s.battery_mv}};
}

// --- info --------------------------------------------------------------------------------------

int runInfo(const RobotArgs& a) {
    RobotSession session(sessionOptions(a, 10, false));
    session.connect();
    link::RobotClient& c = session.client();
    for (int i = 0; i < 5; ++i) {
        session.status();
        session.waitFor(0.1);
    }
    session.waitFor(0.5);
    const link::Status st = session.status();
    const link::HelloReply& r = c.robotInfo();
    Json out = {{"robot", r.name},
                {"url", a.url},
                {"protocol", r.protocolVersion},
                {"joints", r.jointCount},
                {"capabilities", link::capabilitiesText(r.capabilities)},
                {"feedback_rate_hz", r.feedbackRate_hz},
                {"gait_slots", r.gaitSlots},
                {"max_chunk_bytes", r.maxChunkSize},
                {"max_gait_bytes", r.maxGaitSize},
                {"status", statusJson(st)},
                {"link", statsJson(c)}};
    std::ostringstream h;
    h << "robot \"" << r.name << "\" at " << a.url << ", protocol " << r.protocolVersion << ", "
      << int(r.jointCount) << " joints\n"
      << "  capabilities: " << link::capabilitiesText(r.capabilities) << "\n"
      << "  FEEDBACK " << int(r.feedbackRate_hz) << " Hz; " << int(r.gaitSlots)
      << " gait slots (valid: " << slotsText(st.validSlots) << "); chunks up to " << r.maxChunkSize
      << " bytes, gaits up to " << r.maxGaitSize << " bytes\n"
      << "  state " << link::robotStateText(st.state) << ", flags "
      << (st.flags ? link::statusFlagsText(st.flags) : "none") << ", battery "
      << (st.battery_mv ? fixedDecimals(st.battery_mv / 1000.0, 2) + " V" : "not measured") << "\n"
      << statsText(c);
    emit(a.json, out, h.str());
    return kExitOk;
}

// --- upload / play / stop ----------------------------------------------------------------------

/// Uploads and returns the robot's verified message; throws on failure.
std::string upload(RobotSession& session, const RobotArgs& a) {
    QFile file(QString::fromStdString(a.gaitPath));
    if (!file.open(QIODevice::ReadOnly))
        throwInputError(a.gaitPath, "", "cannot read the file");
    const QByteArray bytes = file.readAll();
    link::RobotClient& c = session.client();
    bool finished = false, ok = false;
    QString message;
    const auto conn = QObject::connect(&c, &link::RobotClient::uploadFinished, &c,
                                       [&](bool good, const QString& text) {
                                           finished = true;
                                           ok = good;
                                           message = text;
                                       });
    const auto progress =
        QObject::connect(&c, &link::RobotClient::uploadProgress, &c, [&](int done, int count) {
            if (!a.json && (done == count || done % 8 == 0))
                progressLine("upload: chunk " + std::to_string(done) + " of " +
                             std::to_string(count));
        });
    c.uploadGait(static_cast<uint8_t>(a.slot), bytes);
    const double budget = 10.0 + bytes.size() / 64.0 * 0.01;
    const bool answered = session.waitUntil([&] { return finished; }, budget);
    QObject::disconnect(conn);
    QObject::disconnect(progress);
    endProgress();
    if (!answered)
        throw std::runtime_error("upload did not finish within " + fixedDecimals(budget, 0) + " s");
    if (!ok)
        throw std::runtime_error(message.toStdString());
    const link::Status st = session.status();
    if (!(st.validSlots & (1u << a.slot)))
        throw std::runtime_error("the robot acknowledged the upload but reports slot " +
                                 std::to_string(a.slot) + " as not valid");
    return message.toStdString();
}

int runUpload(const RobotArgs& a) {
    gait::loadGait(a.gaitPath); // bad input before touching the robot
    requireSafeGait(a.gaitPath, a.modelPath, a.overrideSafety);
    RobotSession session(sessionOptions(a, 10, false));
    session.connect();
    const std::string message = upload(session, a);
    emit(a.json, {{"gait", a.gaitPath}, {"slot", a.slot}, {"ok", true}, {"message", message}},
         message + "\n");
    return kExitOk;
}

int runPlay(const RobotArgs& a) {
    if (a.cycles < 0 || a.cycles > 0xFFFF)
        throwInputError("", "--cycles", "0..65535 (0: until --time or Ctrl-C)",
                        std::to_string(a.cycles));
    if (a.cycles == 0 && !(a.time_s > 0) && !a.json)
        std::fprintf(stderr, "playing until Ctrl-C\n");
    if (!a.gaitPath.empty()) {
        gait::loadGait(a.gaitPath);
        requireSafeGait(a.gaitPath, a.modelPath, a.overrideSafety);
    }
    RobotSession session(sessionOptions(a, 10, false));
    session.connect();
    link::RobotClient& c = session.client();
    std::string uploaded;
    if (!a.gaitPath.empty())
        uploaded = upload(session, a);
    const link::Status before = session.status();
    if (!(before.validSlots & (1u << a.slot)))
        throw std::runtime_error("slot " + std::to_string(a.slot) +
                                 " holds no valid gait on the robot: upload one first "
                                 "(gaitstudio-cli robot upload GAIT.json --slot " +
                                 std::to_string(a.slot) + ")");
    std::optional<link::Status> last;
    const auto conn = QObject::connect(&c, &link::RobotClient::statusReceived, &c,
                                       [&](const link::Status& s) { last = s; });
    session.command(
        [&] { return c.play(static_cast<uint8_t>(a.slot), static_cast<uint16_t>(a.cycles)); });
    bool stopped = false;
    std::string why = "finished its cycles";
    try {
        const double limit = a.time_s > 0 ? a.time_s : 1e9;
        QElapsedTimer clock;
        clock.start();
        session.waitUntil(
            [&] {
                if (a.time_s > 0 && clock.elapsed() >= a.time_s * 1000) {
                    why = "--time reached";
                    return true;
                }
                return last && last->state != link::RobotState::Playing && clock.elapsed() > 200;
            },
            limit + 1);
        if (last && last->state != link::RobotState::Playing && why != "--time reached")
            why = last->state == link::RobotState::Idle
                      ? "finished its cycles"
                      : "robot left playing: " + link::robotStateText(last->state);
    } catch (const std::exception& e) {
        if (session.linkLost())
            throw;
        why = e.what();
    }
    QObject::disconnect(conn);
    session.ignoreInterrupts();
    if (!last || last->state == link::RobotState::Playing) {
        session.command([&] { return c.stop(); });
        stopped = true;
    }
    const link::Status st = session.status();
    Json out = {{"slot", a.slot},     {"cycles_done", st.cyclesDone}, {"ended", why},
                {"stopped", stopped}, {"status", statusJson(st)},     {"link", statsJson(c)}};
    if (!uploaded.empty())
        out["upload"] = uploaded;
    std::ostringstream h;
    if (!uploaded.empty())
        h << uploaded << "\n";
    h << "played slot " << a.slot << ": " << why << (stopped ? " (STOP sent)" : "") << ", "
      << st.cyclesDone << " cycles\n"
      << statsText(c);
    emit(a.json, out, h.str());
    return kExitOk;
}

int runSimpleCommand(const RobotArgs& a, const char* what) {
    RobotSession session(sessionOptions(a, 10, false));
    session.connect();
    link::RobotClient& c = session.client();
    const std::string w = what;
    session.command([&] {
        return w == "stop" ? c.stop() : w == "estop" ? c.estop() : c.clearEstop();
    });
    const link::Status st = session.status();
    const std::string text = w == "stop"    ? "robot stopped: walking back to the neutral pose"
                             : w == "estop" ? "robot e-stopped: holding its pose until clear-estop"
                                            : "e-stop cleared: the robot is idle where it stands";
    emit(a.json, {{"ok", true}, {"message", text}, {"status", statusJson(st)}}, text + "\n");
    return kExitOk;
}

// --- record ------------------------------------------------------------------------------------

int runRecord(const RobotArgs& a) {
    if (a.rate_hz < 10 || a.rate_hz > 255)
        throwInputError("", "--rate", "FEEDBACK rate 10..255 Hz", std::to_string(a.rate_hz));
    if (!(a.rest_s >= 0) || a.rest_s > 60)
        throwInputError("", "--rest", "0..60 s", fixedDecimals(a.rest_s, 3));
    const robot::RobotDescription robot = robot::loadDefaultRobot();
    const std::vector<PlannedExperiment> plan = experimentPlan(a.experiments, robot, a.only);
    RobotSession session(sessionOptions(a, a.rate_hz, true));
    session.connect();
    link::RobotClient& c = session.client();

    RecordOptions o;
    o.folder = a.out;
    o.overwrite = a.overwrite;
    o.rest_s = a.rest_s;
    o.manualSetup = a.manualSetup;
    o.robotId = robot.id;
    o.description = "Recorded by gaitstudio-cli robot record from \"" + c.robotInfo().name +
                    "\" at " + a.url + " (FEEDBACK " +
                    std::to_string(c.robotInfo().feedbackRate_hz) + " Hz" +
                    (c.robotHas(link::caps::kMocap) ? ", MOCAP" : "") +
                    "). t = 0 at the first FEEDBACK that applied the experiment's first reference; "
                    "refs as applied by the robot (centidegree resolution of the link). Floor "
                    "experiments: trunk_x/y relative to the trunk at t = 0 in its heading, "
                    "trunk_z above the floor.";
    Json results = Json::array();
    int failures = 0;
    for (size_t i = 0; i < plan.size(); ++i) {
        const PlannedExperiment& p = plan[i];
        if (!a.json)
            progressLine("record " + std::to_string(i + 1) + "/" + std::to_string(plan.size()) +
                         ": " + p.entry.id + " (" + ident::setupName(p.entry.setup) + ", " +
                         fixedDecimals(p.duration_s, 1) + " s)");
        const RecordOutcome r = recordExperiment(session, p, o);
        results.push_back({{"id", r.id},
                           {"rows", r.rows},
                           {"complete", r.complete},
                           {"file", r.csvPath},
                           {"message", r.message}});
        if (!r.complete) {
            ++failures;
            endProgress();
            std::fprintf(stderr, "%s: %s\n", r.id.c_str(), r.message.c_str());
            break; // the link (or the disk) failed: do not go on
        }
    }
    endProgress();
    Json out = {{"dataset", a.out}, {"experiments", results}, {"link", statsJson(c)}};
    std::ostringstream h;
    h << "recorded " << results.size() << " of " << plan.size() << " experiments into " << a.out
      << "\n";
    for (const auto& r : results)
        h << "  " << r["id"].get<std::string>() << ": " << r["rows"].get<size_t>() << " rows"
          << (r["complete"].get<bool>() ? ""
                                        : " (INCOMPLETE: " + r["message"].get<std::string>() + ")")
          << "\n";
    h << statsText(c);
    emit(a.json, out, h.str());
    return failures == 0 && results.size() == plan.size() ? kExitOk : kExitFailure;
}

CLI::App* addRobotSub(CLI::App* robot, const std::string& name, const std::string& help,
                      const std::shared_ptr<RobotArgs>& args) {
    CLI::App* sub = robot->add_subcommand(name, help);
    sub->add_option("--robot", args->url,
                    "tcp://HOST:PORT or serial:/dev/PATH (Bluetooth: /dev/rfcomm0)")
        ->required();
    sub->add_option("--token", args->token,
                    "HELLO token (robots on a network; visible in ps: prefer --token-file or "
                    "GAITSTUDIO_ROBOT_TOKEN)");
    sub->add_option("--token-file", args->tokenFile,
                    "File holding the HELLO token (first line); must not be readable by others");
    sub->add_flag("--json", args->json, "One JSON object on stdout");
    return sub;
}

void addSafetyOptions(CLI::App* sub, const std::shared_ptr<RobotArgs>& args) {
    sub->add_flag("--override-safety", args->overrideSafety,
                  "Send the gait even if it fails the safety check (check-gait)");
    sub->add_option("--model", args->modelPath,
                    "Model the safety check simulates (default: bundled Ragno)");
}

} // namespace

void addRobotCommand(CLI::App& app, std::function<int()>& selected) {
    auto args = std::make_shared<RobotArgs>();
    CLI::App* robot =
        app.add_subcommand("robot", "Talk to the robot (or gaitstudio-robotd) over the link");
    robot->require_subcommand(1);
    const auto select = [&selected, args](std::function<int(const RobotArgs&)> run) {
        return [&selected, args, run] {
            selected = [args, run] { return withQt([&] { return run(*args); }); };
        };
    };

    addRobotSub(robot, "info", "Handshake, capabilities, state and link quality", args)
        ->callback(select(runInfo));

    CLI::App* up =
        addRobotSub(robot, "upload", "Upload a gait into a slot (verified by the robot)", args);
    up->add_option("gait", args->gaitPath, "Gait file (JSON)")->required();
    up->add_option("--slot", args->slot, "Gait slot (default 0)");
    addSafetyOptions(up, args);
    up->callback(select(runUpload));

    CLI::App* play = addRobotSub(
        robot, "play", "Play an uploaded gait (uploading GAIT.json first if given)", args);
    play->add_option("gait", args->gaitPath, "Gait file to upload first (optional)");
    play->add_option("--slot", args->slot, "Gait slot (default 0)");
    play->add_option("--cycles", args->cycles,
                     "Gait cycles, 0 = until --time or Ctrl-C (default 1)");
    play->add_option("--time", args->time_s, "Stop after this many seconds");
    addSafetyOptions(play, args);
    play->callback(select(runPlay));

    addRobotSub(robot, "stop", "STOP: end streaming or playing, walk back to neutral", args)
        ->callback(select([](const RobotArgs& a) { return runSimpleCommand(a, "stop"); }));
    addRobotSub(robot, "estop", "ESTOP: freeze every joint now", args)
        ->callback(select([](const RobotArgs& a) { return runSimpleCommand(a, "estop"); }));
    addRobotSub(robot, "clear-estop", "CLEAR_ESTOP: leave the e-stop (the robot stays where it is)",
                args)
        ->callback(select([](const RobotArgs& a) { return runSimpleCommand(a, "clear"); }));

    CLI::App* rec =
        addRobotSub(robot, "record", "Record an experiment plan into a measurement data set", args);
    rec->add_option("--experiments", args->experiments, "Experiment plan: paper")->required();
    rec->add_option("--out", args->out, "Data set folder (created if missing)")->required();
    rec->add_option("--only", args->only, "Only these experiment ids (e.g. exp1,exp5)")
        ->delimiter(',');
    rec->add_flag("--overwrite", args->overwrite, "Replace experiments already in the data set");
    rec->add_option("--rate", args->rate_hz,
                    "FEEDBACK rate to ask for, Hz (default 100: 10 ms rows)");
    rec->add_option("--rest", args->rest_s,
                    "Rest in the neutral pose before each experiment, s (default 0.5)");
    rec->add_flag("--manual-setup", args->manualSetup,
                  "The robot cannot select stand/floor itself: ask on the terminal");
    rec->callback(select(runRecord));
}

} // namespace gs::cli
