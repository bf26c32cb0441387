// gaitstudio-robotd end to end through the RobotClient: handshake, the 10 Hz stream, upload +
// verify + play, ESTOP, the watchdog, clamping, the token, the serial line (--pty).
#include "link/frame.h"
#include "link/transport/link_text.h"
#include "link_test_util.h"
#include "robotd_process.h"

#include <QFile>
#include <QTcpSocket>
#include <QTest>
#include <cmath>
#include <set>

using namespace linktest;

namespace {

QByteArray gaitBytes() {
    QFile f(QStringLiteral(GS_SOURCE_DIR "/resources/gaits/hand-tripod.json"));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read hand-tripod.json");
    return f.readAll();
}

bool uploadAndWait(RobotClient& c, uint8_t slot, const QByteArray& bytes, QString* message) {
    bool finished = false, ok = false;
    const auto conn =
        QObject::connect(&c, &RobotClient::uploadFinished, &c, [&](bool good, const QString& m) {
            finished = true;
            ok = good;
            *message = m;
        });
    c.uploadGait(slot, bytes);
    (void)waitFor([&] { return finished; }, 15000);
    QObject::disconnect(conn);
    return ok;
}

Status statusOf(RobotClient& c) {
    Collector col(c);
    c.requestStatus();
    (void)waitFor([&] { return !col.status.empty(); }, 2000);
    return col.status.empty() ? Status{} : col.status.back();
}

/// Back to a known state: not streaming, not e-stopped, at rest on the floor.
void resetRobot(RobotClient& c) {
    c.setKeepAlive(true);
    runCommand(c, [&] { return c.stop(); });
    runCommand(c, [&] { return c.clearEstop(); });
    QVERIFY(runCommand(c, [&] { return c.setSetup(SimSetup::Floor); }).ok);
}

double maxAbsAngle(const Feedback& f) {
    double m = 0;
    for (int16_t a : f.angles_cdeg)
        m = std::max(m, std::abs(deg(a)));
    return m;
}

/// Raw frames over a plain socket, for the rules the client never breaks.
struct RawPeer {
    QTcpSocket socket;
    FrameDecoder decoder;
    std::vector<DecodedFrame> frames;
    uint16_t seq = 0;

    bool open(const QString& url) {
        const QString hostPort = url.mid(6);
        const int colon = int(hostPort.lastIndexOf(':'));
        socket.connectToHost(hostPort.left(colon), hostPort.mid(colon + 1).toUShort());
        QObject::connect(&socket, &QTcpSocket::readyRead, &socket, [this] {
            const QByteArray b = socket.readAll();
            decoder.feed(reinterpret_cast<const uint8_t*>(b.constData()), size_t(b.size()));
            while (auto f = decoder.next())
                frames.push_back(*f);
        });
        return socket.waitForConnected(3000);
    }
    void send(const Message& m) {
        const auto bytes = encode(m, seq++);
        socket.write(reinterpret_cast<const char*>(bytes.data()), qint64(bytes.size()));
    }
    template <class T> const T* waitForFrame(int timeout_ms = 2000) {
        const T* found = nullptr;
        (void)linktest::waitFor(
            [&] {
                for (const auto& f : frames)
                    if ((found = std::get_if<T>(&f.message)))
                        return true;
                return false;
            },
            timeout_ms);
        return found;
    }
};

} // namespace

class TestRobotd : public QObject {
    Q_OBJECT

    RobotdProcess robotd_;

private slots:
    void initTestCase() {
        QVERIFY2(robotd_.start(), qPrintable(robotd_.log()));
        QVERIFY(robotd_.tcpUrl().startsWith("tcp://127.0.0.1:"));
    }

    void handshake() {
        RobotClient::Options o;
        o.feedbackRate_hz = 50;
        auto c = connectClient(robotd_.tcpUrl(), o);
        QVERIFY(c->isConnected());
        const HelloReply& r = c->robotInfo();
        QCOMPARE(r.protocolVersion, kProtocolVersion);
        QCOMPARE(int(r.jointCount), kJointCount);
        QCOMPARE(int(r.feedbackRate_hz), 50);
        QVERIFY(c->robotHas(caps::kFeedback) && c->robotHas(caps::kImu) &&
                c->robotHas(caps::kUpload) && c->robotHas(caps::kPlay) &&
                c->robotHas(caps::kClampReport) && c->robotHas(caps::kMocap) &&
                c->robotHas(caps::kSimSetup));
        QVERIFY(!c->robotHas(caps::kTokenRequired));
        QCOMPARE(QString::fromStdString(r.name), QString("Ragno (virtual)"));
        Collector col(*c);
        wait(1000);
        qInfo("FEEDBACK at 50 Hz requested: %zu frames in 1 s", col.feedback.size());
        QVERIFY(col.feedback.size() >= 40 && col.feedback.size() <= 56);
        c->disconnectFromRobot();

        o.feedbackRate_hz = 200; // above the daemon's maximum (--rate, 100)
        auto fast = connectClient(robotd_.tcpUrl(), o);
        QVERIFY(fast->isConnected());
        QCOMPARE(int(fast->robotInfo().feedbackRate_hz), 100);
    }

    void rawProtocolRules() {
        RawPeer peer;
        QVERIFY(peer.open(robotd_.tcpUrl()));
        peer.send(Stop{}); // before HELLO
        const Error* e = peer.waitForFrame<Error>();
        QVERIFY(e);
        QCOMPARE(e->code, ErrorCode::NotConnected);
        peer.send(EStop{}); // honoured without HELLO
        const Ack* a = peer.waitForFrame<Ack>();
        QVERIFY(a);
        QCOMPARE(a->ackedType, MessageType::EStop);
        Hello hello;
        peer.send(hello);
        QVERIFY(peer.waitForFrame<HelloReply>());
        peer.frames.clear();
        peer.send(ClearEStop{});
        QVERIFY(peer.waitForFrame<Ack>());
        peer.socket.disconnectFromHost();

        RawPeer old;
        QVERIFY(old.open(robotd_.tcpUrl()));
        hello.protocolVersion = 2;
        old.send(hello);
        const Error* v = old.waitForFrame<Error>();
        QVERIFY(v);
        QCOMPARE(v->code, ErrorCode::VersionMismatch);
        QCOMPARE(QString::fromStdString(v->text), QString("robot speaks protocol 1"));
        QVERIFY(
            waitFor([&] { return old.socket.state() == QAbstractSocket::UnconnectedState; }, 2000));
    }

    void secondHostIsBusy() {
        auto first = connectClient(robotd_.tcpUrl());
        QVERIFY(first->isConnected());
        QString reason;
        RobotClient second(createTransport(robotd_.tcpUrl()));
        QObject::connect(&second, &RobotClient::disconnected, &second,
                         [&](const QString& r) { reason = r; });
        second.connectToRobot();
        QVERIFY(waitFor([&] { return !reason.isEmpty(); }, 4000));
        QVERIFY2(reason.contains("BUSY"), qPrintable(reason));
        QVERIFY(first->isConnected());
    }

    void streamingKeeps10Hz() {
        RobotClient::Options o;
        o.feedbackRate_hz = 100;
        auto c = connectClient(robotd_.tcpUrl(), o);
        QVERIFY(c->isConnected());
        resetRobot(*c);
        Collector col(*c);
        JointCentideg refs{};
        refs[1] = 1000; // leg 1 femur +10 deg
        c->setReferences(refs);
        wait(200);
        c->resetStatistics();
        col.clear();
        wait(3000);
        const LinkStatistics s = c->statistics();
        std::set<uint16_t> applied;
        for (const Feedback& f : col.feedback)
            applied.insert(f.refSeq);
        qInfo("SET_REFS over 3 s: %llu sent, interval %.3f ms mean, jitter (sd) %.3f ms, min %.3f, "
              "max "
              "%.3f, max deviation %.3f ms; FEEDBACK %.2f Hz (%llu frames), %zu distinct refSeq, "
              "ref->feedback latency %.2f ms mean, RTT n/a, lost %llu, CRC errors %llu",
              (unsigned long long)s.refsSent, s.refInterval_ms.mean(), s.refJitter_ms(),
              s.refInterval_ms.min(), s.refInterval_ms.max(), s.maxRefDeviation_ms,
              s.feedbackRate_hz, (unsigned long long)s.feedbackFrames, applied.size(),
              c->refLatency().mean(), (unsigned long long)s.framesLost,
              (unsigned long long)s.decoder.crcErrors);
        QVERIFY(s.refsSent >= 29 && s.refsSent <= 31);
        QVERIFY(std::abs(s.refInterval_ms.mean() - 100.0) < 2.0);
        QVERIFY2(s.refJitter_ms() < 10.0, "SET_REFS jitter above 10 ms");
        QVERIFY(s.feedbackRate_hz > 85 &&
                s.feedbackRate_hz < 105); // < 100: a busy machine slows the simulation
        QVERIFY(applied.size() >= 28);    // the robot applied (nearly) every SET_REFS
        QCOMPARE(s.framesLost, uint64_t(0));
        QCOMPARE(s.decoder.crcErrors, uint64_t(0));
        QVERIFY(col.feedback.back().flags & flags::kStreaming);
        QVERIFY(std::abs(deg(col.feedback.back().angles_cdeg[1]) - 10.0) < 1.0);
        runCommand(*c, [&] { return c->stop(); });
    }

    void uploadVerifyPlayShowsMotion() {
        RobotClient::Options o;
        o.feedbackRate_hz = 20;
        o.requestMocap = true;
        auto c = connectClient(robotd_.tcpUrl(), o);
        QVERIFY(c->isConnected());
        resetRobot(*c);
        QString message;
        QVERIFY2(uploadAndWait(*c, 1, gaitBytes(), &message), qPrintable(message));
        QVERIFY2(message.contains("verified by the robot (CRC-32 0x"), qPrintable(message));
        QVERIFY(statusOf(*c).validSlots & (1u << 1));
        QVERIFY(robotd_.log().contains("slot 1: committed"));

        Collector col(*c);
        const CommandResult play = runCommand(*c, [&] { return c->play(1, 3); });
        QVERIFY2(play.ok, qPrintable(play.message));
        wait(1500);
        QVERIFY(col.feedback.size() >= 25);
        double lo = 1e9, hi = -1e9;
        bool playingFlag = false;
        for (const Feedback& f : col.feedback) {
            lo = std::min(lo, deg(f.angles_cdeg[0]));
            hi = std::max(hi, deg(f.angles_cdeg[0]));
            playingFlag = playingFlag || (f.flags & flags::kPlaying);
        }
        QVERIFY(playingFlag);
        QVERIFY(!col.mocap.empty());
        const double forward_m =
            (col.mocap.back().trunk_um[1] - col.mocap.front().trunk_um[1]) / 1e6;
        qInfo("playing: leg 1 coxa %.1f..%.1f deg, trunk moved %.1f mm forward in 1.5 s", lo, hi,
              forward_m * 1000);
        QVERIFY(hi - lo > 10.0);
        QVERIFY(forward_m > 0.02);
        // PLAY of an empty slot is refused with a clear answer.
        const CommandResult empty = runCommand(*c, [&] { return c->play(5, 1); });
        QVERIFY(empty.answered && !empty.ok);
        QVERIFY2(empty.message.contains("SLOT_EMPTY"), qPrintable(empty.message));
        runCommand(*c, [&] { return c->stop(); });
    }

    /// The virtual robot on the MuJoCo engine (--engine mujoco) walks the hand tripod too.
    void walksOnTheMujocoEngine() {
        RobotdProcess mujoco({"--engine", "mujoco"});
        if (!mujoco.start()) {
            if (mujoco.log().contains("libmujoco-dev"))
                QSKIP("this build has no MuJoCo engine");
            QFAIL(qPrintable(mujoco.log()));
        }
        QVERIFY2(mujoco.log().contains("on the mujoco engine"), qPrintable(mujoco.log()));
        RobotClient::Options o;
        o.requestMocap = true;
        auto c = connectClient(mujoco.tcpUrl(), o);
        QVERIFY(c->isConnected());
        resetRobot(*c);
        QString message;
        QVERIFY2(uploadAndWait(*c, 0, gaitBytes(), &message), qPrintable(message));
        Collector col(*c);
        QVERIFY(runCommand(*c, [&] { return c->play(0, 3); }).ok);
        wait(1500);
        QVERIFY(col.mocap.size() >= 2);
        const double forward_mm =
            (col.mocap.back().trunk_um[1] - col.mocap.front().trunk_um[1]) / 1e3;
        qInfo("on MuJoCo: trunk moved %.1f mm forward in 1.5 s", forward_mm);
        QVERIFY(forward_mm > 20);
    }

    void engineOptionIsChecked() {
        for (const QStringList& args :
             {QStringList{"--engine", "bullet"}, QStringList{"--engine", "mujoco", "--quick"}}) {
            QProcess p;
            p.start(RobotdProcess::robotdPath(), QStringList{"--listen", "127.0.0.1:0"} + args);
            QVERIFY(p.waitForFinished(10000));
            QCOMPARE(p.exitCode(), 2);
            const QString err = QString::fromUtf8(p.readAllStandardError());
            QVERIFY2(err.contains("--engine") || err.contains("--quick"), qPrintable(err));
            QVERIFY2(err.contains(args.last()) || err.contains("libmujoco-dev"), qPrintable(err));
        }
    }

    void estopFreezes() {
        auto c = connectClient(robotd_.tcpUrl(), [] {
            RobotClient::Options o;
            o.feedbackRate_hz = 100;
            return o;
        }());
        QVERIFY(c->isConnected());
        resetRobot(*c);
        QString message;
        QVERIFY(uploadAndWait(*c, 2, gaitBytes(), &message));
        Collector playing(*c);
        QVERIFY(runCommand(*c, [&] { return c->play(2, 0); }).ok);
        wait(650);
        // How far the joints moved while playing, over the last 0.5 s before the ESTOP.
        double moving = 0;
        for (int j = 0; j < kJointCount; ++j) {
            double lo = 1e9, hi = -1e9;
            for (size_t i = playing.feedback.size() > 50 ? playing.feedback.size() - 50 : 0;
                 i < playing.feedback.size(); ++i) {
                lo = std::min(lo, deg(playing.feedback[i].angles_cdeg[j]));
                hi = std::max(hi, deg(playing.feedback[i].angles_cdeg[j]));
            }
            moving = std::max(moving, hi - lo);
        }
        Collector col(*c);
        QVERIFY(runCommand(*c, [&] { return c->estop(); }).ok);
        wait(100);
        QVERIFY(!col.feedback.empty());
        const Feedback atStop = col.feedback.back();
        wait(900);
        const Feedback later = col.feedback.back();
        double drift = 0;
        for (int j = 0; j < kJointCount; ++j)
            drift =
                std::max(drift, std::abs(deg(later.angles_cdeg[j]) - deg(atStop.angles_cdeg[j])));
        qInfo(
            "ESTOP: largest joint motion between 0.1 s and 1.0 s after the ACK: %.2f deg (%.1f deg "
            "in 0.5 s while playing; pose held at up to %.1f deg from neutral)",
            drift, moving, maxAbsAngle(later));
        QVERIFY(drift < 1.5 &&
                drift < moving / 10);      // on three legs the held pose still settles a little
        QVERIFY(maxAbsAngle(later) > 2.0); // frozen where it was, not sent to neutral
        QVERIFY(later.flags & flags::kEStop);
        QVERIFY(!(later.flags & flags::kPlaying));
        // Motion refused while e-stopped.
        col.clear();
        c->setReferences(JointCentideg{});
        QVERIFY(waitFor([&] { return !col.nacks.empty(); }, 1000));
        QCOMPARE(col.nacks.front().code, ErrorCode::EStopActive);
        c->stopStreaming();
        const CommandResult play = runCommand(*c, [&] { return c->play(2, 0); });
        QVERIFY(!play.ok && play.message.contains("ESTOP_ACTIVE"));
        QVERIFY(runCommand(*c, [&] { return c->clearEstop(); }).ok);
        QCOMPARE(statusOf(*c).state, RobotState::Idle);
    }

    void watchdogReturnsToNeutral() {
        RobotClient::Options o;
        o.feedbackRate_hz = 100;
        auto c = connectClient(robotd_.tcpUrl(), o);
        QVERIFY(c->isConnected());
        resetRobot(*c);
        JointCentideg refs{};
        for (int leg = 0; leg < 6; ++leg)
            refs[leg * 3] = 2000; // every coxa +20 deg
        c->setReferences(refs);
        wait(1200);
        Collector col(*c);
        double lastSent_ms = -1;
        const auto sent = QObject::connect(c.get(), &RobotClient::referencesSent, c.get(),
                                           [&](quint16, const JointCentideg&, int) {
                                               lastSent_ms = col.clock.nsecsElapsed() / 1e6;
                                           });
        QVERIFY(waitFor([&] { return lastSent_ms >= 0; }, 500));
        c->stopStreaming();
        c->setKeepAlive(false); // the host falls silent
        QObject::disconnect(sent);
        const double silentFrom = lastSent_ms;
        QVERIFY(waitFor([&] { return !col.errors.empty(); }, 2000));
        QCOMPARE(col.errors.front(), ErrorCode::WatchdogTimeout);
        const double trippedAfter = col.errorAt_ms.front() - silentFrom;
        wait(1500);
        c->setKeepAlive(true);
        const Feedback last = col.feedback.back();
        qInfo("watchdog: ERROR WATCHDOG_TIMEOUT %.0f ms after the last frame; 1.5 s later the "
              "largest joint angle is %.2f deg (from 20 deg)",
              trippedAfter, maxAbsAngle(last));
        QVERIFY(trippedAfter >= 295 && trippedAfter <= 450);
        QVERIFY(last.flags & flags::kWatchdog);
        QVERIFY(maxAbsAngle(last) < 2.0); // neutral, up to the floor's load on the servos
        QCOMPARE(statusOf(*c).state, RobotState::Watchdog);
        // Resumes on a new SET_REFS (at the safe speed).
        c->setReferences(JointCentideg{});
        QVERIFY(waitFor([&] { return !(col.feedback.back().flags & flags::kWatchdog); }, 1000));
        runCommand(*c, [&] { return c->stop(); });
    }

    void outOfRangeRefsClamped() {
        RobotClient::Options o;
        o.feedbackRate_hz = 50;
        auto c = connectClient(robotd_.tcpUrl(), o);
        QVERIFY(c->isConnected());
        resetRobot(*c);
        QVERIFY(runCommand(*c, [&] { return c->setSetup(SimSetup::Stand); }).ok);
        Collector col(*c);
        JointCentideg refs{};
        refs[0] = 9000;  // leg 1 coxa 90 deg: range +-60
        refs[5] = -5000; // leg 2 tibia -50 deg: range -40..120
        refs[7] = 3000;  // leg 3 femur 30 deg: inside
        c->setReferences(refs);
        QVERIFY(waitFor([&] { return !col.clamped.empty(); }, 1000));
        const RefClamped& r = col.clamped.front();
        QCOMPARE(r.clampedMask, (1u << 0) | (1u << 5));
        QCOMPARE(r.applied_cdeg[0], int16_t(6000));
        QCOMPARE(r.applied_cdeg[5], int16_t(-4000));
        QCOMPARE(r.applied_cdeg[7], int16_t(3000));
        QVERIFY(c->sentReferences(r.refSeq).has_value());
        wait(1500);
        bool flagged = false;
        for (const Feedback& f : col.feedback)
            flagged = flagged || (f.flags & flags::kRefClamped);
        QVERIFY(flagged);
        const Feedback last = col.feedback.back();
        qInfo("clamped: %zu REF_CLAMPED reports; coxa settles at %.2f deg, tibia at %.2f deg",
              col.clamped.size(), deg(last.angles_cdeg[0]), deg(last.angles_cdeg[5]));
        QVERIFY(col.clamped.size() >= 10); // one per SET_REFS, never silent
        QVERIFY(std::abs(deg(last.angles_cdeg[0]) - 60.0) < 2.0);
        QVERIFY(std::abs(deg(last.angles_cdeg[5]) + 40.0) < 2.0);
        QVERIFY(last.flags & flags::kStreaming); // clamping never stops the robot
        runCommand(*c, [&] { return c->stop(); });
        runCommand(*c, [&] { return c->setSetup(SimSetup::Floor); });
    }

    void tokenRequired() {
        RobotdProcess guarded({"--require-token", "--token", "s3cret"});
        QVERIFY2(guarded.start(), qPrintable(guarded.log()));
        for (const QByteArray& token : {QByteArray(), QByteArray("wrong")}) {
            RobotClient::Options o;
            o.token = token;
            QElapsedTimer clock;
            clock.start();
            QString reason;
            RobotClient c(createTransport(guarded.tcpUrl()), o);
            QObject::connect(&c, &RobotClient::disconnected, &c,
                             [&](const QString& r) { reason = r; });
            c.connectToRobot();
            QVERIFY(waitFor([&] { return !reason.isEmpty(); }, 5000));
            qInfo("token \"%s\": refused after %lld ms: %s", token.constData(),
                  (long long)clock.elapsed(), qPrintable(reason));
            QVERIFY2(reason.contains("AUTH"), qPrintable(reason));
            QVERIFY(clock.elapsed() >= 950); // the robot waits 1 s before answering a wrong token
        }
        RobotClient::Options o;
        o.token = "s3cret";
        auto c = connectClient(guarded.tcpUrl(), o);
        QVERIFY(c->isConnected());
        QVERIFY(c->robotHas(caps::kTokenRequired));
    }

    void nonLoopbackNeedsToken() {
        QProcess p;
        p.start(RobotdProcess::robotdPath(), {"--listen", "0.0.0.0:0"});
        QVERIFY(p.waitForFinished(10000));
        QCOMPARE(p.exitCode(), 2);
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QVERIFY2(err.contains("--token") && err.contains("0.0.0.0:0"), qPrintable(err));
    }

    void serialViaPty() {
        RobotdProcess serial({"--pty"});
        QVERIFY2(serial.start(), qPrintable(serial.log()));
        QVERIFY2(serial.serialUrl().startsWith("serial:/dev/"), qPrintable(serial.serialUrl()));
        RobotClient::Options o;
        o.feedbackRate_hz = 50;
        auto c = connectClient(serial.serialUrl(), o);
        QVERIFY2(c->isConnected(), qPrintable(serial.log()));
        Collector col(*c);
        JointCentideg refs{};
        refs[2] = 1500;
        c->setReferences(refs);
        wait(1000);
        QString message;
        QVERIFY2(uploadAndWait(*c, 0, gaitBytes(), &message), qPrintable(message));
        const LinkStatistics s = c->statistics();
        qInfo("serial %s: %llu FEEDBACK frames (%.1f Hz), %llu SET_REFS, %s, CRC errors %llu",
              qPrintable(serial.serialUrl()), (unsigned long long)s.feedbackFrames,
              s.feedbackRate_hz, (unsigned long long)s.refsSent, qPrintable(message),
              (unsigned long long)s.decoder.crcErrors);
        QVERIFY(s.feedbackFrames >= 40);
        QCOMPARE(s.decoder.crcErrors, uint64_t(0));
        QVERIFY(std::abs(deg(col.feedback.back().angles_cdeg[2]) - 15.0) < 2.0);
        QVERIFY(runCommand(*c, [&] { return c->estop(); }).ok);
        QVERIFY(runCommand(*c, [&] { return c->clearEstop(); }).ok);
        // A second session on the same line after this one closes.
        c->disconnectFromRobot();
        auto again = connectClient(serial.serialUrl(), o);
        QVERIFY2(again->isConnected(), qPrintable(serial.log()));
    }
};

QTEST_GUILESS_MAIN(TestRobotd)
#include "test_robotd.moc"
