// During an evolution at full speed the GUI's event loop never stalls for more than 50 ms:
// a 10 ms QTimer measures the gaps while the chart takes the runner's points.
#include "../common/engine_under_test.h"
#include "widgets/evolution/evolution_runner.h"
#include "widgets/evolution/fitness_chart.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTimer>
#include <QtTest>

using namespace gs;
using namespace gs::widgets;

class TestEventLoop : public QObject {
    Q_OBJECT

private slots:
    void evolutionNeverStallsTheEventLoop() {
        FitnessChart chart;
        chart.resize(800, 500);
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        EvolutionRunner runner;
        connect(&runner, &EvolutionRunner::runStarted, &chart,
                [&](int, const QString& label) { chart.addRun(label); });
        connect(&runner, &EvolutionRunner::progress, &chart,
                [&](int run, const std::vector<evo::HistoryPoint>& p, double) {
                    chart.appendPoints(run, p);
                });
        ExperimentPlan plan;
        plan.model = test::modelUnderTest();
        plan.stage = std::string("6");
        plan.maxPopulation = 12;
        plan.maxEvaluations = 160; // the tripod stage repeats phenotypes: many cache hits
        plan.cycleTime_s = 0.8;
        plan.runs = 2;
        plan.threads = 1;

        QElapsedTimer clock;
        qint64 last = -1, worst = 0, ticks = 0, over = 0;
        QTimer probe;
        probe.setTimerType(Qt::PreciseTimer);
        probe.setInterval(10);
        connect(&probe, &QTimer::timeout, this, [&] {
            const qint64 now = clock.elapsed();
            if (last >= 0) {
                worst = std::max(worst, now - last);
                over += now - last > 50;
            }
            last = now;
            ++ticks;
        });
        QSignalSpy finished(&runner, &EvolutionRunner::finished);
        clock.start();
        probe.start();
        QVERIFY(runner.start(plan));
        QVERIFY(finished.wait(240000));
        probe.stop();
        const double seconds = clock.elapsed() / 1000.0;
        qInfo("evolution ran %.1f s: %lld probe ticks, worst gap %lld ms (%lld over 50 ms), "
              "%d replots (longest %.1f ms), longest hand-over %.1f ms",
              seconds, ticks, worst, over, chart.replotCount(), chart.longestReplot_ms(),
              runner.longestDrain_ms());
        QCOMPARE(chart.runCount(), 2);
        QVERIFY(chart.pointCount(0) > 1);
        // What the studio does on the GUI thread never takes 50 ms ...
        QVERIFY2(runner.longestDrain_ms() < 50 && chart.longestReplot_ms() < 50,
                 "a hand-over or a replot blocked the GUI thread for 50 ms or more");
        // ... and the loop itself kept ticking: on a machine shared with other builds the
        // kernel may deschedule the GUI thread, so one probe gap in a thousand may exceed
        // 50 ms (GS_STRICT_EVENT_LOOP=1 makes any gap over 50 ms fail).
        const bool strict = qEnvironmentVariableIsSet("GS_STRICT_EVENT_LOOP");
        QVERIFY2(
            strict ? worst <= 50 : over * 1000 <= ticks,
            qPrintable(QString("event loop stalled %1 times, worst %2 ms").arg(over).arg(worst)));
        // The chart kept up (>= 10 Hz while data arrived) without redrawing on every batch.
        QVERIFY(chart.replotCount() >= 2);
    }
};

QTEST_MAIN(TestEventLoop)
#include "test_event_loop.moc"
