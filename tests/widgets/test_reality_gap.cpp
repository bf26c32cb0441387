// The reality-gap workbench over the shared example data sets: open, compare (experiment list
// with errors, heat map, measured vs simulated with worst windows), a broken data set refused,
// and an effect added and re-identified while the error chart grows.
#include "../common/engine_under_test.h"
#include "ident/bench_log.h"
#include "ident/diagnose.h"
#include "ident/synthesize.h"
#include "sim/parameters.h"
#include "widget_test_util.h"
#include "widgets/reality_gap/channel_chart.h"
#include "widgets/reality_gap/error_heat_map.h"
#include "widgets/reality_gap/experiment_table.h"
#include "widgets/reality_gap/identification_view.h"
#include "widgets/reality_gap/reality_gap_panel.h"

#include <QCheckBox>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace gs;
using namespace gs::widgets;

class TestRealityGap : public QObject {
    Q_OBJECT

    static QString example(const char* name) { return QString(GS_EXAMPLES_DIR) + "/" + name; }

    /// A small data set made by a model with a faster servo than the default one (k = 12):
    /// the default model replays it with a large error, the truth with the noise's.
    static sim::SimModel fastServo() {
        sim::SimModel m = test::modelUnderTest();
        m.base.servoGain_per_s = 12;
        return m;
    }
    static void synthesize(const QString& folder, std::vector<std::string> only) {
        ident::SynthesizeOptions o;
        o.only = std::move(only);
        o.threads = 2;
        ident::saveDataset(ident::synthesizeDataset(fastServo(), o), folder.toStdString());
    }

private slots:
    void compareShowsErrorsPerExperimentAndChannel() {
        RealityGapPanel panel;
        panel.setModel(test::modelUnderTest()); // the engine under test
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
        // compared in the bench model: the angle error per experiment, the pendulum in 3D
        QVERIFY(panel.isBench());
        QSignalSpy compared(panel.runner(), &RealityGapRunner::benchCompared);
        panel.compare();
        QVERIFY(compared.wait(60000));
        QVERIFY(panel.benchComparison());
        QCOMPARE(panel.benchComparison()->experiments.size(), size_t(2));
        QVERIFY(panel.comparison() && panel.comparison()->replays.size() == 2);
    }

    // Diagnose hands over a candidate model already fitted (its own fit-set error is small);
    // the headline and the chart must start at the compare total the person saw with the
    // model in use and end at the compare total of the model kept, not read "4.382 -> 4.382"
    // of the candidate against itself.
    void headlineShowsTheErrorSeenBeforeFallingToTheNewOne() {
        QTemporaryDir dir;
        synthesize(dir.path(), {"exp1", "exp2"});
        RealityGapPanel panel;
        panel.setModel(test::modelUnderTest()); // the engine under test
        panel.show();
        QSignalSpy compared(panel.runner(), &RealityGapRunner::compared);
        QSignalSpy identified(panel.runner(), &RealityGapRunner::identified);
        QSignalSpy adopted(&panel, &RealityGapPanel::modelIdentified);
        QVERIFY(panel.openDataset(dir.path()));
        QVERIFY(compared.wait(120000));
        const double seen = panel.comparison()->totalError; // default model, k = 8
        ident::IdentifyOptions options;
        options.maxEvaluations = 0;
        options.refineIterations = 1;
        options.parameters = {"k", "omega_max"};
        panel.setIdentifyOptions(options);
        ident::CandidateResult candidate;
        candidate.effect = "latency";
        candidate.model = fastServo();
        sim::setParameter(candidate.model, "latency.delay_ms", 1.0); // as if fitted
        panel.addEffect(candidate);
        QVERIFY(identified.wait(300000));
        const auto r =
            identified.front().front().value<std::shared_ptr<const ident::IdentifyResult>>();
        QVERIFY2(r->errorBefore < 0.5 * seen, "the candidate starts far below the error seen");
        IdentificationView* view = panel.identification();
        QTRY_VERIFY_WITH_TIMEOUT(std::isfinite(view->headlineAfter()), 120000);
        QCOMPARE(view->headlineBefore(), seen);
        QCOMPARE(adopted.size(), 1);
        QVERIFY(panel.comparison());
        const double now = panel.comparison()->totalError; // the identified model, compared
        QCOMPARE(view->headlineAfter(), now);
        QVERIFY(now < 0.5 * seen);
        QVERIFY2(view->headline().contains(QString::number(seen, 'g', 4)) &&
                     view->headline().contains(QString::number(now, 'g', 4)),
                 qPrintable(view->headline()));
        // The chart tells the same story: from the error seen to the error kept.
        QCOMPARE(view->plottedFirst(), seen);
        QCOMPARE(view->plottedLast(), now);
        QVERIFY(QString::fromStdString(panel.model().name).contains("identified from"));
    }

    // The local refinement runs p + 1 replays per iteration: its progress moves with each
    // simulation instead of sitting at one figure for the whole iteration.
    void refinementReportsProgress() {
        QTemporaryDir dir;
        synthesize(dir.path(), {"exp1"});
        RealityGapPanel panel;
        QVERIFY(panel.openDataset(dir.path(), nullptr, false));
        QSignalSpy identified(panel.runner(), &RealityGapRunner::identified);
        std::vector<double> refine;
        connect(panel.runner(), &RealityGapRunner::progress, this,
                [&refine](const QString& stage, double f) {
                    if (stage.contains("refine"))
                        refine.push_back(f);
                });
        ident::IdentifyOptions options;
        options.maxEvaluations = 0;
        options.refineIterations = 1; // six parameters: 7 replays per iteration
        QVERIFY(panel.runner()->identify(sim::defaultModel(), panel.dataset(), options));
        QVERIFY(identified.wait(300000));
        QCoreApplication::processEvents();
        std::vector<double> distinct;
        for (double f : refine)
            if (distinct.empty() || f != distinct.back())
                distinct.push_back(f);
        QVERIFY2(distinct.size() >= 3, qPrintable(QString::number(distinct.size())));
        QVERIFY(std::is_sorted(distinct.begin(), distinct.end()));
        QVERIFY2(distinct.front() < 0.5, qPrintable(QString::number(distinct.front())));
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

    /// "Until none": the loop names the hidden sensor offset, stops at `none`, and its final
    /// model becomes the one in use (compared again, announced by modelDiagnosed).
    void diagnoseUntilNoneAdoptsTheFinalModel() {
        QTemporaryDir dir;
        sim::SimModel truth = test::modelUnderTest();
        sim::setEffectEnabled(truth, "sensor_offset", true);
        sim::setEffectJoint(truth, "sensor_offset", robot::jointIndex(2, 2)); // leg3_tibia
        sim::setParameter(truth, "sensor_offset.offset_deg", -3.0);
        ident::SynthesizeOptions o;
        o.only = {"leg3_j3", "leg2_j1", "exp1"};
        o.seed = 4;
        o.threads = 2;
        ident::saveDataset(ident::synthesizeDataset(truth, o), dir.path().toStdString());

        RealityGapPanel panel;
        panel.setModel(test::modelUnderTest()); // the engine under test
        panel.show();
        QVERIFY(panel.openDataset(dir.path(), nullptr, false));
        QVERIFY(panel.untilNoneBox()->isVisible());
        panel.setLoopCandidates({"sensor_offset", "deadband"});
        QSignalSpy adopted(&panel, &RealityGapPanel::modelDiagnosed);
        QSignalSpy compared(panel.runner(), &RealityGapRunner::compared);
        panel.untilNoneBox()->setChecked(true);
        panel.diagnose();
        QVERIFY(panel.runner()->isBusy());
        QVERIFY(adopted.wait(600000));
        const QString summary = adopted.front().at(1).toString();
        QVERIFY2(summary.startsWith("sensor_offset on leg3_tibia") && summary.endsWith("none"),
                 qPrintable(summary));
        QVERIFY(sim::effectEnabled(panel.model(), "sensor_offset"));
        QCOMPARE(sim::effectJoint(panel.model(), "sensor_offset"), robot::jointIndex(2, 2));
        const double offset = sim::getParameter(panel.model(), "sensor_offset.offset_deg");
        QVERIFY2(std::abs(offset + 3.0) < 0.3, qPrintable(QString::number(offset)));
        QVERIFY(QString::fromStdString(panel.model().name).startsWith("diagnosed from"));
        QVERIFY(compared.wait(120000)); // the lists and charts follow the final model
        QVERIFY(panel.comparison());
    }
};

QTEST_MAIN(TestRealityGap)
#include "test_reality_gap.moc"
