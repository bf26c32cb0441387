// The 60 s streaming measurement (label `long`): SET_REFS at 10 Hz to gaitstudio-robotd while
// FEEDBACK comes back at 100 Hz; prints the send-interval jitter, the FEEDBACK rate, round
// trips and losses, and checks the stream kept its period.
#include "link_test_util.h"
#include "robotd_process.h"

#include <QElapsedTimer>
#include <QTest>
#include <algorithm>
#include <cmath>

using namespace linktest;

class TestLinkStreamingLong : public QObject {
    Q_OBJECT

private slots:
    void sixtySecondsAt10Hz() {
        const int seconds = qEnvironmentVariableIntValue("GS_LINK_STREAM_SECONDS") > 0
                                ? qEnvironmentVariableIntValue("GS_LINK_STREAM_SECONDS")
                                : 60;
        RobotdProcess robotd;
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        RobotClient::Options o;
        o.feedbackRate_hz = 100;
        auto c = connectClient(robotd.tcpUrl(), o);
        QVERIFY(c->isConnected());
        // A slow sway of every femur, one step per control period.
        std::vector<JointCentideg> steps;
        for (int k = 0; k < seconds * 10; ++k) {
            JointCentideg refs{};
            for (int leg = 0; leg < 6; ++leg)
                refs[leg * 3 + 1] = int16_t(std::lround(1000 * std::sin(k * 0.1)));
            steps.push_back(refs);
        }
        std::vector<double> sentAt_ms;
        QElapsedTimer clock;
        clock.start();
        QObject::connect(c.get(), &RobotClient::referencesSent, c.get(),
                         [&](quint16, const JointCentideg&, int) {
                             sentAt_ms.push_back(clock.nsecsElapsed() / 1e6);
                         });
        bool finished = false;
        QObject::connect(c.get(), &RobotClient::scheduleFinished, c.get(),
                         [&] { finished = true; });
        QTimer ping;
        QObject::connect(&ping, &QTimer::timeout, c.get(), [&] { c->requestStatus(); });
        ping.start(1000);
        c->resetStatistics();
        c->playSchedule(steps);
        QVERIFY(waitFor([&] { return finished; }, (seconds + 10) * 1000));
        const LinkStatistics s = c->statistics();
        qInfo("%d s of SET_REFS: %llu sent, interval %.3f ms mean, jitter (sd) %.3f ms, min %.2f, "
              "max %.2f, "
              "max deviation %.2f ms",
              seconds, (unsigned long long)s.refsSent, s.refInterval_ms.mean(), s.refJitter_ms(),
              s.refInterval_ms.min(), s.refInterval_ms.max(), s.maxRefDeviation_ms);
        qInfo("FEEDBACK %.3f Hz (%llu frames, arrival sd %.3f ms); round trip %.2f ms mean, %.2f "
              "max (%llu); "
              "ref->FEEDBACK %.2f ms mean; frames lost %llu, CRC errors %llu",
              s.feedbackRate_hz, (unsigned long long)s.feedbackFrames,
              s.feedbackInterval_ms.stddev(), s.rtt_ms.mean(), s.rtt_ms.max(),
              (unsigned long long)s.rtt_ms.count(), c->refLatency().mean(),
              (unsigned long long)s.framesLost, (unsigned long long)s.decoder.crcErrors);
        // Deviations from the 100 ms period, sorted: the median and the tail.
        std::vector<double> dev;
        for (size_t i = 1; i < sentAt_ms.size(); ++i)
            dev.push_back(std::abs(sentAt_ms[i] - sentAt_ms[i - 1] - 100.0));
        std::sort(dev.begin(), dev.end());
        const auto pct = [&](double p) {
            return dev[std::min(dev.size() - 1, size_t(p * double(dev.size())))];
        };
        const double within2 =
            double(std::count_if(dev.begin(), dev.end(), [](double d) { return d <= 2.0; })) /
            double(dev.size());
        qInfo("|interval - 100 ms|: median %.3f ms, 95th percentile %.3f ms, 99th %.3f ms, max "
              "%.3f ms; "
              "%.1f %% within 2 ms",
              pct(0.5), pct(0.95), pct(0.99), dev.back(), 100 * within2);
        QVERIFY(std::abs(s.refInterval_ms.mean() - 100.0) < 1.0); // no drift
        QVERIFY(pct(0.5) < 2.0);
        QVERIFY(pct(0.95) < 10.0); // a busy machine may hold the process up now and then
        QCOMPARE(s.framesLost, uint64_t(0));
        // The daemon's FEEDBACK keeps its rate when the machine lets it run in real time; it
        // says so in its log when it could not.
        const QString log = robotd.log();
        const bool lagged = log.contains("x real time") || log.contains("behind the wall clock");
        if (lagged) {
            for (const QString& line : log.split('\n'))
                if (line.contains("real time") || line.contains("wall clock"))
                    qInfo("robotd: %s", qPrintable(line));
            qWarning("the machine was too busy for the simulation to keep real time: FEEDBACK rate "
                     "not checked");
        } else {
            QVERIFY(s.feedbackRate_hz > 98 && s.feedbackRate_hz < 102);
        }
    }
};

QTEST_GUILESS_MAIN(TestLinkStreamingLong)
#include "test_link_streaming_long.moc"
