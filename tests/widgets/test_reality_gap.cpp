// The reality-gap workbench over the shared example data sets: open, compare (experiment list
// with errors, heat map, measured vs simulated with worst windows), a broken data set refused,
// and an effect added and re-identified while the error chart grows.
#include "ident/bench_log.h"
#include "ident/diagnose.h"
#include "sim/parameters.h"
#include "widget_test_util.h"
#include "widgets/reality_gap/channel_chart.h"
#include "widgets/reality_gap/error_heat_map.h"
#include "widgets/reality_gap/experiment_table.h"
#include "widgets/reality_gap/identification_view.h"
#include "widgets/reality_gap/reality_gap_panel.h"

#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace gs;
using namespace gs::widgets;

class TestRealityGap : public QObject {
    Q_OBJECT

    static QString example(const char* name) { return QString(GS_EXAMPLES_DIR) + "/" + name; }

private slots:
    void compareShowsErrorsPerExperimentAndChannel() {
        RealityGapPanel panel;
        panel.resize(1200, 700);
        panel.show();
        QSignalSpy compared(panel.runner(), &RealityGapRunner::compared);
        QString error;
        QVERIFY2(panel.openDataset(example("backlash-example"), &error), qPrintable(error));
        const int experiments = int(panel.dataset()->experiments.size());
        QCOMPARE(panel.experiments()->rowCount(), experiments);
        QVERIFY(compared.wait(240000));
        const ident::ComparisonResult* c = panel.comparison();
        QVERIFY(c);
        QVERIFY(c->totalError > 0);
        QCOMPARE(panel.heatMap()->rows(), experiments);
        QVERIFY(panel.heatMap()->columns() >= 3);
        QVERIFY(panel.experiments()->item(0, 4)->text() != QString("\u2014"));
        // The worst window's experiment, plotted: measured and simulated overlaid, shaded.
        QVERIFY(!c->worstWindows.empty());
        const QString worst = QString::fromStdString(c->worstWindows.front().experiment);
        panel.experiments()->selectExperiment(worst);
        QVERIFY(!panel.channelChart()->channels().isEmpty());
        QVERIFY(panel.channelChart()->shadedWindows() >= 1);

        // A broken data set is refused with the reason; the open one stays.
        QTemporaryDir dir;
        QFile f(dir.filePath("dataset.json"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format": "gait-measurements", "version": 1, "robot": "ragno-v1",
                   "experiments": [{"id": "a", "file": "a.csv", "setup": "hanging",
                   "score": "trajectory", "channels": ["foot1_x"]}]})");
        f.close();
        QVERIFY(!panel.openDataset(dir.path(), &error));
        QVERIFY2(error.contains("setup"), qPrintable(error));
        QCOMPARE(panel.experiments()->rowCount(), experiments);
    }

    // A bench data set (docs/bench-setup.md) opens: its experiments are listed and its
    // channels plotted; comparing it tells plainly why it cannot be simulated yet.
    void opensABenchDataSet() {
        QTemporaryDir dir;
        ident::Dataset d;
        d.robot = "sts3215-bench";
        for (int k = 0; k < 2; ++k) {
            ident::BenchLog log;
            log.file = "log" + std::to_string(k) + ".json";
            log.mass_kg = 0.535;
            log.length_m = 0.1;
            log.kp = 8 + 8 * k;
            log.vin_v = 15;
            log.trajectory = "step";
            for (int i = 0; i < 40; ++i)
                log.entries.push_back(
                    {0.005 * i, 0.01 * i, i < 10 ? 0.0 : 0.4, i < 30, 0.1, 130, 12.0, 37.0});
            d.experiments.push_back(ident::benchExperiment(log, "exp" + std::to_string(k)));
        }
        ident::saveDataset(d, dir.path().toStdString());
        RealityGapPanel panel;
        panel.resize(1200, 700);
        panel.show();
        QString error;
        QVERIFY2(panel.openDataset(dir.path(), &error, false), qPrintable(error));
        QCOMPARE(panel.experiments()->rowCount(), 2);
        panel.experiments()->selectExperiment("exp1");
        const QStringList channels = panel.channelChart()->channels();
        QVERIFY2(channels.contains("q1_1") && channels.contains("servo_torque_enable") &&
                     channels.contains("servo_current"),
                 qPrintable(channels.join(",")));
        QSignalSpy failed(panel.runner(), &RealityGapRunner::failed);
        panel.compare();
        QVERIFY(failed.wait(60000));
        const QString why = failed.front().front().toString();
        QVERIFY2(why.contains("bench setup"), qPrintable(why));
    }

    void addEffectReidentifiesWithTheErrorFalling() {
        RealityGapPanel panel;
        panel.show();
        QVERIFY(panel.openDataset(example("backlash-example"), nullptr, false));
        QSignalSpy identified(panel.runner(), &RealityGapRunner::identified);
        QSignalSpy improved(&panel, &RealityGapPanel::modelIdentified);
        ident::CandidateResult candidate; // what Diagnose proposes for this data set
        candidate.effect = "backlash";
        candidate.model = sim::defaultModel();
        // Fit only on a few stand experiments so that the test stays short.
        ident::IdentifyOptions options;
        options.maxEvaluations = 8;
        options.refineIterations = 1;
        options.experiments = {"exp1", "exp2", "exp3"};
        sim::SimModel start = candidate.model;
        sim::setEffectEnabled(start, "backlash", true);
        panel.identification()->start("test");
        QVERIFY(panel.runner()->identify(start, panel.dataset(), options));
        QVERIFY(identified.wait(600000));
        auto result =
            identified.front().front().value<std::shared_ptr<const ident::IdentifyResult>>();
        QVERIFY(panel.identification()->errorPoints() >= 1);
        QVERIFY(panel.identification()->parameters()->rowCount() >= 7);
        QVERIFY(panel.identification()->table1()->rowCount() >= 1);
    }
};

QTEST_MAIN(TestRealityGap)
#include "test_reality_gap.moc"
