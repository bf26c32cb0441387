// Gait uploads through a fault-injecting TCP proxy (drops, bit flips, duplicates, delays,
// splits; seeded): every upload either completes and is verified by the robot, or fails with a
// clear message, and no slot ever holds a gait that is not exactly one of the uploaded gaits.
#include "fault_proxy.h"
#include "link/crc32.h"
#include "link_test_util.h"
#include "robotd_process.h"

#include <QFile>
#include <QRegularExpression>
#include <QTest>
#include <map>
#include <set>

using namespace linktest;

namespace {

QByteArray baseGait() {
    QFile f(QStringLiteral(GS_SOURCE_DIR "/resources/gaits/hand-tripod.json"));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read hand-tripod.json");
    return f.readAll();
}

/// A distinct, valid gait file per trial, ~3 KB (a dozen chunks).
QByteArray trialGait(int trial) {
    QByteArray g = baseGait();
    g.replace("\"name\": \"Hand-designed tripod\"",
              QString("\"name\": \"Hand-designed tripod, trial %1\"").arg(trial).toUtf8());
    const QByteArray pad(2000 + 97 * trial, 'x');
    g.replace("\"notes\": \"", "\"notes\": \"" + pad + " ");
    return g;
}

uint32_t crcOf(const QByteArray& b) {
    return gs::link::crc32(reinterpret_cast<const uint8_t*>(b.constData()), size_t(b.size()));
}

struct Trial {
    int slot = 0;
    uint32_t crc = 0;
    bool connected = false;
    bool ok = false;
    QString message;
    int resends = 0;
};

Trial runTrial(const QString& url, int index, int slot) {
    Trial t;
    t.slot = slot;
    const QByteArray gait = trialGait(index);
    t.crc = crcOf(gait);
    RobotClient::Options o;
    o.feedbackRate_hz = 10;
    o.helloTimeout_ms = 1000;
    std::unique_ptr<RobotClient> c;
    for (int attempt = 0; attempt < 4 && !t.connected; ++attempt) {
        c = connectClient(url, o);
        t.connected = c->isConnected();
    }
    if (!t.connected) {
        t.message = "could not connect through the proxy";
        return t;
    }
    bool finished = false;
    QObject::connect(c.get(), &RobotClient::uploadFinished, c.get(),
                     [&](bool ok, const QString& m) {
                         finished = true;
                         t.ok = ok;
                         t.message = m;
                     });
    c->uploadGait(uint8_t(slot), gait);
    (void)waitFor([&] { return finished; }, 40000);
    if (!finished)
        t.message = "(no outcome reported)";
    const QRegularExpressionMatch m = QRegularExpression("(\\d+) resends").match(t.message);
    t.resends = m.hasMatch() ? m.captured(1).toInt() : 0;
    c->disconnectFromRobot();
    return t;
}

void printCounts(const char* what, const FaultCounts& c) {
    qInfo(
        "  %s: %llu pieces (%llu bytes): %llu drops (%llu bytes), %llu bit flips, %llu duplicates, "
        "%llu delays, %llu splits",
        what, (unsigned long long)c.pieces, (unsigned long long)c.bytes,
        (unsigned long long)c.drops, (unsigned long long)c.droppedBytes,
        (unsigned long long)c.corruptions, (unsigned long long)c.duplicates,
        (unsigned long long)c.delays, (unsigned long long)c.splits);
}

} // namespace

class TestLinkFaults : public QObject {
    Q_OBJECT

private slots:
    void uploadsThroughFaultyLink() {
        RobotdProcess robotd;
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        const QString target = robotd.tcpUrl().mid(6);
        const QString host = target.left(target.lastIndexOf(':'));
        const quint16 port = target.mid(target.lastIndexOf(':') + 1).toUShort();

        FaultMix moderate;
        moderate.drop = 0.04;
        moderate.corrupt = 0.04;
        moderate.duplicate = 0.04;
        moderate.delay = 0.06;
        moderate.maxDelay_ms = 300;
        moderate.split = 0.2;
        FaultMix heavy = moderate;
        heavy.drop = 0.15;
        heavy.corrupt = 0.15;
        heavy.duplicate = 0.1;
        FaultProxy proxy(host, port, moderate, 20240611);
        FaultProxy heavyProxy(host, port, heavy, 777);

        std::vector<Trial> trials;
        constexpr int kModerate = 8, kHeavy = 3;
        for (int i = 0; i < kModerate + kHeavy; ++i) {
            const bool isHeavy = i >= kModerate;
            QElapsedTimer clock;
            clock.start();
            trials.push_back(runTrial(isHeavy ? heavyProxy.url() : proxy.url(), i, i % 6));
            const Trial& t = trials.back();
            qInfo("trial %2d (%s, slot %d, CRC 0x%08X, %.1f s): %s", i,
                  isHeavy ? "heavy" : "moderate", t.slot, t.crc, clock.elapsed() / 1000.0,
                  qPrintable((t.ok ? "OK: " : "FAILED: ") + t.message));
            QVERIFY2(!t.message.isEmpty(), "an outcome without a message");
        }

        // What the robot committed, in order, from its log.
        std::vector<std::pair<int, uint32_t>> commits;
        const QRegularExpression commitLine(
            "slot (\\d+): committed (\\d+) bytes, CRC-32 0x([0-9A-F]{8})");
        for (auto it = commitLine.globalMatch(robotd.log()); it.hasNext();) {
            const auto m = it.next();
            commits.push_back({m.captured(1).toInt(), m.captured(3).toUInt(nullptr, 16)});
        }
        std::set<uint32_t> uploadedCrcs;
        for (const Trial& t : trials)
            uploadedCrcs.insert(t.crc);
        // 1. Nothing but complete, verified gaits ever became valid.
        for (const auto& [slot, crc] : commits)
            QVERIFY2(uploadedCrcs.count(crc),
                     qPrintable(QString("slot %1 committed an unknown CRC 0x%2")
                                    .arg(slot)
                                    .arg(crc, 8, 16, QChar('0'))));
        // 2. Every reported success was committed with exactly that gait.
        int ok = 0, failed = 0, unconfirmed = 0, resends = 0;
        std::map<QString, int> failureKinds;
        for (const Trial& t : trials) {
            const bool committed = std::any_of(commits.begin(), commits.end(), [&](const auto& c) {
                return c.first == t.slot && c.second == t.crc;
            });
            resends += t.resends;
            if (t.ok) {
                ++ok;
                QVERIFY2(committed,
                         qPrintable(QString("trial CRC 0x%1 reported OK but not committed")
                                        .arg(t.crc, 8, 16, QChar('0'))));
            } else {
                ++failed;
                unconfirmed += committed ? 1 : 0;
                QString kind = t.message;
                kind = kind.contains("no UPLOAD_ACK") ? "no answer after 3 resends"
                       : kind.contains("the robot answered")
                           ? kind.mid(kind.indexOf("answered") + 9).section(' ', 0, 0)
                       : kind.contains("lost")    ? "link lost"
                       : kind.contains("connect") ? "could not connect"
                                                  : kind.left(40);
                ++failureKinds[kind];
            }
        }
        // 3. The slots the robot reports valid are those with a commit, and the last commit of
        //    each slot is what it holds (checked by a clean connection).
        // (The robot may not have seen the last proxied connection close yet: BUSY for a moment.)
        std::unique_ptr<RobotClient> direct;
        for (int attempt = 0; attempt < 5 && !(direct && direct->isConnected()); ++attempt) {
            if (attempt)
                wait(300);
            direct = connectClient(robotd.tcpUrl());
        }
        QVERIFY2(direct->isConnected(), qPrintable(robotd.log().right(2000)));
        Collector col(*direct);
        direct->requestStatus();
        QVERIFY(waitFor([&] { return !col.status.empty(); }, 2000));
        uint16_t expectValid = 0;
        std::map<int, uint32_t> lastCommit;
        for (const auto& [slot, crc] : commits) {
            expectValid = uint16_t(expectValid | (1u << slot));
            lastCommit[slot] = crc;
        }
        QCOMPARE(col.status.back().validSlots, expectValid);
        for (const auto& [slot, crc] : lastCommit) {
            // The last trial into this slot that succeeded must be what it holds now, unless a
            // later trial committed without hearing the answer.
            for (auto t = trials.rbegin(); t != trials.rend(); ++t) {
                if (t->slot != slot)
                    continue;
                if (t->ok) {
                    QCOMPARE(crc, t->crc);
                    break;
                }
                if (crc == t->crc)
                    break; // committed, unconfirmed
            }
            const auto slotNumber = uint8_t(slot); // clang 14 cannot capture a structured binding
            QVERIFY(runCommand(*direct, [&] { return direct->play(slotNumber, 1); }).ok);
            QVERIFY(runCommand(*direct, [&] { return direct->stop(); }).ok);
        }

        qInfo("fault injection (moderate mix: drop %.2f, bit flip %.2f, duplicate %.2f, delay %.2f "
              "up to %d ms, "
              "split %.2f per piece; heavy: drop %.2f, flip %.2f, duplicate %.2f):",
              moderate.drop, moderate.corrupt, moderate.duplicate, moderate.delay,
              moderate.maxDelay_ms, moderate.split, heavy.drop, heavy.corrupt, heavy.duplicate);
        printCounts("moderate, host -> robot", proxy.toRobot());
        printCounts("moderate, robot -> host", proxy.toHost());
        printCounts("heavy, host -> robot", heavyProxy.toRobot());
        printCounts("heavy, robot -> host", heavyProxy.toHost());
        qInfo(
            "outcomes: %d uploads, %d completed and verified, %d failed with a message (%d of them "
            "committed by the robot but unconfirmed to the host), %d resends; %zu commits, valid "
            "slots 0x%04X",
            int(trials.size()), ok, failed, unconfirmed, resends, commits.size(), expectValid);
        for (const auto& [kind, n] : failureKinds)
            qInfo("  failed: %d x %s", n, qPrintable(kind));
        QVERIFY(ok >= kModerate / 2); // the moderate mix lets most uploads through
    }
};

QTEST_GUILESS_MAIN(TestLinkFaults)
#include "test_link_faults.moc"
