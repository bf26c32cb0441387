// The plain parts of the robot link around the codec, in process: robot URLs, link statistics,
// the resynchronising decoder, commands and their answers, the host's upload machine against
// the robot's gait store over a lossy channel, data-set rows from FEEDBACK + MOCAP, and the
// "paper" experiment plan against the shared example data set.
#include "common/error.h"
#include "common/rng.h"
#include "gait_store.h"
#include "ident/dataset.h"
#include "link/crc32.h"
#include "link/frame.h"
#include "link/recording/row_assembler.h"
#include "link/transport/command_tracker.h"
#include "link/transport/link_stats.h"
#include "link/transport/resyncing_decoder.h"
#include "link/transport/transport_url.h"
#include "link/transport/upload_machine.h"
#include "robot/robot.h"
#include "robot_experiments.h"

#include <QFile>
#include <QTest>
#include <cmath>
#include <deque>

using namespace gs::link;
using gs::robotd::GaitStore;

namespace {

std::vector<uint8_t> gaitFile() {
    QFile f(QStringLiteral(GS_SOURCE_DIR "/resources/gaits/hand-tripod.json"));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read hand-tripod.json");
    const QByteArray b = f.readAll();
    return {b.begin(), b.end()};
}

std::vector<uint8_t> renamed(const std::vector<uint8_t>& bytes, const std::string& name) {
    std::string text(bytes.begin(), bytes.end());
    const std::string from = "\"Hand-designed tripod\"";
    text.replace(text.find(from), from.size(), "\"" + name + "\"");
    return {text.begin(), text.end()};
}

GaitStore makeStore() {
    GaitStore::Config config;
    config.gaitSlots = 4;
    config.maxChunkSize = 64;
    return GaitStore(config, [](const std::string&) {});
}

/// The robot's answer to one upload frame.
UploadAck robotAnswer(GaitStore& store, const Message& m, int64_t now, int playingSlot = -1) {
    if (const auto* b = std::get_if<UploadBegin>(&m))
        return store.begin(*b, playingSlot, now);
    if (const auto* c = std::get_if<UploadChunk>(&m))
        return store.chunk(*c, now);
    if (const auto* e = std::get_if<UploadEnd>(&m))
        return store.end(*e);
    return store.abort(std::get<UploadAbort>(m));
}

struct LossyRun {
    bool ok = false;
    std::string message;
    int frames = 0;
};

/// The host's machine and the robot's store over a channel that loses (both ways) and
/// duplicates frames, with `tamper` applied to what reaches the robot.
LossyRun uploadOverLossyChannel(GaitStore& store, uint8_t slot, const std::vector<uint8_t>& bytes,
                                gs::Rng& rng, double loss, double dup,
                                const std::function<void(Message&)>& tamper = {}) {
    UploadMachine machine;
    UploadMachine::Config config;
    config.maxChunkSize = 64;
    int64_t now = 0;
    LossyRun run;
    UploadMachine::Step step = machine.start(slot, bytes, config, now);
    for (int guard = 0; guard < 10000; ++guard) {
        if (step.finished) {
            run.ok = step.ok;
            run.message = step.message;
            return run;
        }
        std::deque<UploadAck> answers;
        if (step.send) {
            ++run.frames;
            Message m = *step.send;
            if (tamper)
                tamper(m);
            const int copies = rng.chance(loss) ? 0 : rng.chance(dup) ? 2 : 1;
            for (int i = 0; i < copies; ++i) {
                const UploadAck a = robotAnswer(store, m, now);
                if (!rng.chance(loss))
                    answers.push_back(a);
            }
            if (std::holds_alternative<UploadAbort>(m) && !step.finished)
                continue;
        }
        now += 2;
        if (answers.empty()) {
            now = *machine.deadline();
            step = machine.onTimeout(now);
            continue;
        }
        step = {};
        for (const UploadAck& a : answers) {
            UploadMachine::Step s = machine.onAck(a, now);
            if (s.send || s.finished)
                step = s;
        }
        if (!step.send && !step.finished) {
            now = *machine.deadline();
            step = machine.onTimeout(now);
        }
    }
    run.message = "runaway";
    return run;
}

} // namespace

class TestLinkTransport : public QObject {
    Q_OBJECT

private slots:
    void robotUrls() {
        TransportUrl u = parseTransportUrl("tcp://127.0.0.1:5555");
        QVERIFY(u.kind == TransportUrl::Kind::Tcp);
        QCOMPARE(u.host, QString("127.0.0.1"));
        QCOMPARE(u.port, quint16(5555));
        u = parseTransportUrl("tcp://[::1]:6000");
        QCOMPARE(u.host, QString("::1"));
        QCOMPARE(u.toString(), QString("tcp://[::1]:6000"));
        u = parseTransportUrl("serial:/dev/rfcomm0");
        QVERIFY(u.kind == TransportUrl::Kind::Serial);
        QCOMPARE(u.device, QString("/dev/rfcomm0"));
        QCOMPARE(u.baud, 115200);
        u = parseTransportUrl("serial:/dev/ttyUSB0?baud=57600");
        QCOMPARE(u.baud, 57600);
        QCOMPARE(u.toString(), QString("serial:/dev/ttyUSB0?baud=57600"));
        for (const char* bad : {"tcp://ragno.local", "http://x:1", "serial:ttyUSB0", "tcp://h:0",
                                "tcp://h:70000", "", "serial:/dev/x?parity=odd", "tcp://:5555"}) {
            try {
                parseTransportUrl(bad);
                QFAIL(bad);
            } catch (const gs::InputError& e) {
                QVERIFY2(QString(e.what()).contains("robot URL"), e.what());
            }
        }
    }

    void sequenceGapsAndStats() {
        SequenceGapCounter gaps;
        for (uint16_t s :
             {uint16_t(65533), uint16_t(65534), uint16_t(1), uint16_t(2), uint16_t(1), uint16_t(5)})
            gaps.add(s);
        QCOMPARE(gaps.lost(), uint64_t(4)); // 65535, 0, 3, 4
        QCOMPARE(gaps.old(), uint64_t(1));
        QVERIFY(seqNewer(0, 65535) && !seqNewer(65535, 0) && !seqNewer(7, 7));
        RunningStats st;
        for (double x : {98.0, 100.0, 102.0})
            st.add(x);
        QCOMPARE(st.mean(), 100.0);
        QCOMPARE(st.stddev(), 2.0);
        QCOMPARE(st.max(), 102.0);
    }

    void resyncAfterFalseHeader() {
        // A header whose length was damaged to 500 swallows the ESTOP behind it ...
        std::vector<uint8_t> bytes = {kSync0, kSync1, 0xF4, 0x01, 0x31, 0x00, 0x00};
        const std::vector<uint8_t> estop = encode(EStop{}, 9);
        bytes.insert(bytes.end(), estop.begin(), estop.end());
        ResyncingDecoder d(200);
        d.feed(bytes.data(), bytes.size(), 0);
        QVERIFY(!d.next());
        QVERIFY(!d.poll(150));
        // ... until the stall is noticed and the bytes are rescanned.
        QVERIFY(d.poll(201));
        const auto frame = d.next();
        QVERIFY(frame && std::holds_alternative<EStop>(frame->message));
        QCOMPARE(frame->seq, uint16_t(9));
        QCOMPARE(d.resyncs(), uint64_t(1));
        // A frame arriving slowly but within the stall time is not cut.
        ResyncingDecoder slow(200);
        const std::vector<uint8_t> fb = encode(Feedback{}, 3);
        slow.feed(fb.data(), 20, 1000);
        QVERIFY(!slow.poll(1150));
        slow.feed(fb.data() + 20, fb.size() - 20, 1190);
        QVERIFY(slow.next().has_value());
        QVERIFY(!slow.poll(1500));
        QCOMPARE(slow.resyncs(), uint64_t(0));
    }

    void commandsAndAnswers() {
        CommandTracker t;
        t.sent(10, Play{1, 0}, 0);
        t.sent(11, Stop{}, 0);
        QVERIFY(!t.onAck(Ack{10, MessageType::Stop}, 5)); // wrong type for that seq
        auto a = t.onAck(Ack{11, MessageType::Stop}, 7);
        QVERIFY(a && a->ok && a->id == 11);
        QCOMPARE(a->rtt_ms, 7.0);
        auto due = t.onTick(600, 500, 1);
        QCOMPARE(due.resend.size(), size_t(1));
        t.resent(due.resend[0].id, 12, 600);
        auto n = t.onNack(Nack{12, MessageType::Play, ErrorCode::SlotEmpty}, 604);
        QVERIFY(n && !n->ok && n->id == 10);
        QVERIFY2(QString::fromStdString(n->message).contains("SLOT_EMPTY"), n->message.c_str());
        t.sent(13, EStop{}, 1000);
        t.onTick(1600, 500, 0);
        QVERIFY(t.empty());
    }

    void uploadStoreRules() {
        GaitStore store = makeStore();
        const std::vector<uint8_t> bytes = gaitFile();
        gs::Rng rng(1);
        // Clean channel: OK, committed byte for byte.
        LossyRun r = uploadOverLossyChannel(store, 1, bytes, rng, 0, 0);
        QVERIFY2(r.ok, r.message.c_str());
        QVERIFY(store.slot(1) && store.slot(1)->bytes == bytes);
        QCOMPARE(store.validMask(), uint16_t(1u << 1));
        // A chunk whose data changed on the way (a CRC-16 collision) is caught at the commit.
        const std::vector<uint8_t> second = renamed(bytes, "second");
        r = uploadOverLossyChannel(store, 1, second, rng, 0, 0, [](Message& m) {
            if (auto* c = std::get_if<UploadChunk>(&m); c && c->index == 3)
                c->data[5] ^= 0x01;
        });
        QVERIFY(!r.ok);
        QVERIFY2(QString::fromStdString(r.message).contains("CHECKSUM_MISMATCH"),
                 r.message.c_str());
        QVERIFY(store.slot(1)->bytes == bytes); // the previous gait stays
        // Right checksum, but not a gait: INVALID_GAIT, nothing committed.
        const std::string junk = "{\"format\": \"gaitstudio-gait\", \"version\": 1}";
        r = uploadOverLossyChannel(store, 2, {junk.begin(), junk.end()}, rng, 0, 0);
        QVERIFY(!r.ok && QString::fromStdString(r.message).contains("INVALID_GAIT"));
        QVERIFY(!store.slot(2));
        // Refusals at BEGIN.
        QCOMPARE(store.begin(UploadBegin{7, 100, 2, 0}, -1, 0).status, UploadStatus::BadSlot);
        QCOMPARE(store.begin(UploadBegin{0, 300 * 1024, 5000, 0}, -1, 0).status,
                 UploadStatus::TooLarge);
        QCOMPARE(store.begin(UploadBegin{0, 100, 1, 0}, -1, 0).status,
                 UploadStatus::TooLarge); // 100 > 64
        QCOMPARE(store.begin(UploadBegin{1, 100, 2, 0}, 1, 0).status, UploadStatus::Busy);
        QCOMPARE(store.chunk(UploadChunk{0, {1}}, 0).status, UploadStatus::NotStarted);
        // Chunks out of order, repeats, overflow, incomplete END.
        QCOMPARE(store.begin(UploadBegin{0, 3, 2, 0}, -1, 0).status, UploadStatus::Ok);
        QCOMPARE(store.chunk(UploadChunk{1, {1}}, 0).status, UploadStatus::BadChunkIndex);
        QCOMPARE(store.chunk(UploadChunk{0, {1, 2}}, 0).status, UploadStatus::Ok);
        QCOMPARE(store.chunk(UploadChunk{0, {1, 2}}, 0).bytesReceived,
                 uint32_t(2)); // repeat: no append
        QCOMPARE(store.end(UploadEnd{0, 3, 0}).status, UploadStatus::Incomplete);
        QVERIFY(!store.uploading());
        QCOMPARE(store.begin(UploadBegin{0, 3, 2, 0}, -1, 0).status, UploadStatus::Ok);
        QCOMPARE(store.chunk(UploadChunk{0, {1, 2}}, 0).status, UploadStatus::Ok);
        QCOMPARE(store.chunk(UploadChunk{1, {3, 4}}, 0).status, UploadStatus::Overflow);
        QVERIFY(!store.uploading());
        // Silence aborts the staging area; the slot is untouched.
        QCOMPARE(store.begin(UploadBegin{1, 3, 1, 0}, -1, 0).status, UploadStatus::Ok);
        store.tick(2500);
        QVERIFY(!store.uploading());
        QVERIFY(store.slot(1)->bytes == bytes);
    }

    void uploadsOverLossyChannel() {
        // Frames and answers lost and duplicated: every upload either ends verified with the
        // exact bytes committed, or fails with a message and the slot keeps what it had.
        gs::Rng rng(42);
        GaitStore store = makeStore();
        const std::vector<uint8_t> base = gaitFile();
        std::vector<uint8_t> held; // what slot 0 should hold
        int ok = 0, failed = 0;
        for (int trial = 0; trial < 60; ++trial) {
            const std::vector<uint8_t> bytes = renamed(base, "trial " + std::to_string(trial));
            const double loss = trial < 40 ? 0.1 : 0.45;
            const LossyRun r = uploadOverLossyChannel(store, 0, bytes, rng, loss, 0.1);
            QVERIFY(!r.message.empty() && r.message != "runaway");
            if (r.ok) {
                ++ok;
                held = bytes;
            } else {
                ++failed;
                // A lost answer to the commit can leave the new gait committed unconfirmed.
                if (store.slot(0) && store.slot(0)->bytes == bytes)
                    held = bytes;
            }
            if (held.empty())
                QVERIFY(!store.slot(0));
            else
                QVERIFY(store.slot(0) && store.slot(0)->bytes == held);
        }
        qInfo("lossy in-process uploads: %d verified, %d failed cleanly", ok, failed);
        QVERIFY(ok > 20 && failed > 0);
    }

    void rowsFromFeedbackAndMocap() {
        RowAssembler rows({"q1_1", "foot1_z", "trunk_x", "trunk_y", "trunk_yaw", "acc_x", "gyro_z"},
                          true);
        Feedback fb;
        fb.robotTime_ms = 100;
        fb.angles_cdeg[0] = -4500;
        fb.acc_cm_s2 = {-12, 981};
        fb.gyro_ddeg_s = {0, 0, 155};
        gs::robot::JointArray refs{};
        refs[0] = -45;
        QVERIFY(rows.feedback(0.0, fb, refs).empty()); // waits for its MOCAP
        Mocap m;
        m.robotTime_ms = 100;
        m.feet_um[2] = -45608;
        m.trunk_um = {1000, 2000, 42000};
        m.rpy_mdeg = {0, 0, 90000}; // heading +90 deg at t = 0
        auto out = rows.mocap(m);
        QCOMPARE(out.size(), size_t(1));
        QCOMPARE(out[0].measured[0], -45.0);
        QCOMPARE(out[0].measured[1], -0.045608);
        QCOMPARE(out[0].measured[2], 0.0);
        QCOMPARE(out[0].measured[4], 0.0);
        QCOMPARE(out[0].measured[5], -0.12);
        QCOMPARE(out[0].measured[6], 15.5);
        // The trunk moves 10 mm along world -x: forward (+y) in the heading of t = 0.
        fb.robotTime_ms = 110;
        m.robotTime_ms = 110;
        m.trunk_um = {-9000, 2000, 42000};
        m.rpy_mdeg = {0, 0, 95000};
        QVERIFY(rows.feedback(0.01, fb, refs).empty());
        out = rows.mocap(m);
        QCOMPARE(out[0].measured[2], 0.0);
        QCOMPARE(out[0].measured[3], 0.01);
        QCOMPARE(out[0].measured[4], 5.0);
        // A FEEDBACK whose MOCAP never came: its row has the motion-capture cells empty.
        fb.robotTime_ms = 120;
        QVERIFY(rows.feedback(0.02, fb, refs).empty());
        fb.robotTime_ms = 130;
        out = rows.feedback(0.03, fb, refs);
        QCOMPARE(out.size(), size_t(1));
        QVERIFY(std::isnan(out[0].measured[1]) && std::isnan(out[0].measured[2]));
        QCOMPARE(out[0].measured[0], -45.0);
    }

    void paperPlanMatchesSharedExample() {
        const std::string folder = GS_EXAMPLES_DIR "/backlash-example";
        const gs::ident::Dataset example = gs::ident::loadDataset(folder);
        const auto plan = gs::cli::standardRecordingPlans(gs::robot::loadDefaultRobot());
        QCOMPARE(plan.size(), example.experiments.size());
        QCOMPARE(plan.size(), size_t(25));
        double worst = 0;
        for (size_t i = 0; i < plan.size(); ++i) {
            const auto& p = plan[i];
            const auto& e = example.experiments[i];
            QCOMPARE(p.entry.id, e.id);
            QCOMPARE(p.entry.title, e.title);
            QCOMPARE(p.entry.file, e.file);
            QVERIFY(p.entry.setup == e.setup && p.entry.score == e.score);
            QVERIFY(p.entry.channels == e.channels);
            QCOMPARE(p.entry.weight, e.weight);
            std::vector<std::string> measured(e.table.columns.begin() + 19, e.table.columns.end());
            QVERIFY2(p.measuredColumns == measured, p.entry.id.c_str());
            QCOMPARE(p.duration_s, e.table.t_s.back());
            // The reference of each control step, and the held last one at t = duration.
            for (size_t row = 0; row < e.table.rows(); ++row) {
                const double t = e.table.t_s[row];
                const size_t k =
                    std::min(p.steps_deg.size() - 1, size_t(std::floor(t * 10 + 1e-6)));
                for (int j = 0; j < 18; ++j) {
                    const double d = std::abs(p.steps_deg[k][j] - e.table.refs_deg[row][j]);
                    worst = std::max(worst, d);
                    if (d > 0.0015)
                        QFAIL(qPrintable(QString("%1 t=%2 joint %3: plan %4, example %5")
                                             .arg(QString::fromStdString(p.entry.id))
                                             .arg(t)
                                             .arg(j)
                                             .arg(p.steps_deg[k][j])
                                             .arg(e.table.refs_deg[row][j])));
                }
            }
        }
        qInfo("paper plan: 25 experiments, references within %.4f deg of the shared example",
              worst);
    }
};

QTEST_GUILESS_MAIN(TestLinkTransport)
#include "test_link_transport.moc"
