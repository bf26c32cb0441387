// The workbench on a bench data set (setup bench): the pendulum instead of Ragno in the 3D
// replay, measured vs simulated angle after a compare in the bench model, and the diagnosis
// loop's held-out error per step. Golden screenshots (tests/widgets/golden/, tolerance in
// widget_test_util.h; GS_UPDATE_GOLDEN=1 regenerates them): the pendulum view rendered through
// OSMesa (RobotImageView) and the per-step chart.
#include "ident/bench_log.h"
#include "widget_test_util.h"
#include "widgets/reality_gap/bench_loop_view.h"
#include "widgets/reality_gap/bench_replay_view.h"
#include "widgets/reality_gap/channel_chart.h"
#include "widgets/reality_gap/experiment_table.h"
#include "widgets/reality_gap/reality_gap_panel.h"
#include "widgets/view3d/playback_controller.h"
#include "widgets/view3d/robot_image_view.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace gs;
using namespace gs::widgets;

namespace {

/// Two logs of a goal step on the 150 mm arm: 2 s at 200 Hz, the torque off for the last 0.5 s.
void writeBenchDataset(const QString& folder) {
    ident::Dataset d;
    d.robot = "sts3215-bench";
    for (int k = 0; k < 2; ++k) {
        ident::BenchLog log;
        log.file = "log" + std::to_string(k) + ".json";
        log.mass_kg = 0.535;
        log.length_m = 0.15;
        log.kp = 16 + 16 * k;
        log.vin_v = 15;
        log.trajectory = "step";
        for (int i = 0; i < 400; ++i) {
            const double t = 0.005 * i;
            const double goal = t < 0.3 ? 0.0 : 0.8;
            const double q = goal * (1 - std::exp(-std::max(0.0, t - 0.3) / 0.12));
            log.entries.push_back({t, q, goal, t < 1.5, 0.0, 100, 12.0, 35.0});
        }
        d.experiments.push_back(ident::benchExperiment(log, "step" + std::to_string(k)));
    }
    ident::saveDataset(d, folder.toStdString());
}

} // namespace

class TestBenchWorkbench : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QFont f("DejaVu Sans");
        f.setPixelSize(12);
        QApplication::setFont(f);
    }

    void benchDataSetShowsThePendulum() {
        QTemporaryDir dir;
        writeBenchDataset(dir.path());
        RealityGapPanel panel;
        panel.resize(1200, 700);
        panel.show();
        QSignalSpy compared(panel.runner(), &RealityGapRunner::benchCompared);
        QString error;
        QVERIFY2(panel.openDataset(dir.path(), &error), qPrintable(error));
        QVERIFY(panel.isBench());
        // the 3D tab holds the pendulum, not Ragno, and opens in front
        auto* stack = qobject_cast<QStackedWidget*>(panel.tabs()->currentWidget());
        QVERIFY(stack && stack->currentWidget() == panel.benchReplayView());
        QVERIFY(compared.wait(60000));
        QCOMPARE(panel.benchComparison()->experiments.size(), size_t(2));
        const double mae = panel.benchComparison()->angleMae_rad;
        QVERIFY2(std::isfinite(mae) && mae > 0 && mae < 0.5, qPrintable(QString::number(mae)));
        panel.experiments()->selectExperiment("step1");
        // measured vs simulated angle
        QCOMPARE(panel.channelChart()->channel(), QString("q1_1"));
        BenchReplayView* view = panel.benchReplayView();
        QVERIFY(view->playback()->frameCount() >= 99);
        view->playback()->seek(40); // t = 0.8 s: the arm swung up, torque on
        auto* image = dynamic_cast<RobotImageView*>(view->view());
        QVERIFY(image);
        image->resize(480, 360);
        const QImage withGhost = image->renderImage();
        if (withGhost.isNull())
            QSKIP(qPrintable("no headless GL here: " + image->renderError()));
        std::string why;
        QVERIFY2(test::matchesGolden(withGhost, "bench_pendulum_osmesa", &why), why.c_str());
        view->ghostToggle()->setChecked(false);
        QVERIFY(image->renderImage() != withGhost);
    }

    void loopChartShowsTheHeldOutErrorPerStep() {
        auto r = std::make_shared<ident::BenchDiagnoseResult>();
        const std::pair<const char*, std::pair<double, double>> steps[] = {
            {"dc_motor", {0.1088, 0.0401}},
            {"command_delay", {0.0401, 0.0268}},
            {"goal_rate_limit", {0.0268, 0.0164}},
            {"none", {0.0164, 0.0164}}};
        for (const auto& [name, e] : steps) {
            ident::BenchDiagnoseStep s;
            s.added = name;
            s.heldOutBefore_rad = e.first;
            s.heldOutAfter_rad = e.second;
            s.window = {"exp7", 2.5, 3.5, 0.42, 0.04, 3.0, 1, true};
            r->steps.push_back(s);
        }
        BenchLoopView view;
        view.resize(640, 420);
        view.setResult(r);
        QCOMPARE(view.chartedErrors(), (std::vector<double>{0.1088, 0.0401, 0.0268, 0.0164}));
        QCOMPARE(view.table()->rowCount(), 4);
        QCOMPARE(view.table()->item(3, 1)->text(), QString("none"));
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.chart()->replot();
        std::string why;
        QVERIFY2(test::matchesGolden(view.grab().toImage(), "bench_loop_chart", &why), why.c_str());
    }
};

QTEST_MAIN(TestBenchWorkbench)
#include "test_bench_workbench.moc"
