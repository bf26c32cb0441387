// Screenshot regression: the gait editor and the fitness chart grabbed under the offscreen
// platform, and the 3D view rendered through OSMesa (RobotImageView), against golden PNGs in
// tests/widgets/golden/ (tolerance in widget_test_util.h). GS_UPDATE_GOLDEN=1 regenerates
// them; a failed comparison writes NAME.actual.png and NAME.diff.png to the build folder.
#include "evaluation/gait_evaluator.h"
#include "render/robot_recording.h"
#include "render/robot_scene.h"
#include "widget_test_util.h"
#include "widgets/evolution/fitness_chart.h"
#include "widgets/gait/gait_diagram_editor.h"
#include "widgets/gait/gait_edit_model.h"
#include "widgets/view3d/robot_image_view.h"

#include <QtTest>

#include <cmath>

using namespace gs;
using namespace gs::widgets;

class TestWidgetGolden : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        QFont f("DejaVu Sans");
        f.setPixelSize(12);
        QApplication::setFont(f);
    }

    void gaitEditor() {
        GaitEditModel model;
        model.load(test::handTripod());
        GaitDiagramEditor editor(&model);
        editor.resize(editor.sizeHint());
        editor.selectColumns(2, 3);
        editor.setCursorCell(1, 2);
        gait::Gait g = model.gait();
        g.states[0][1] = 3; // a step with two legs down: hatched
        g.states[2][1] = 3;
        model.load(g);
        editor.show();
        QVERIFY(QTest::qWaitForWindowExposed(&editor));
        std::string why;
        QVERIFY2(test::matchesGolden(editor.grab().toImage(), "gait_editor", &why), why.c_str());
    }

    void fitnessChart() {
        FitnessChart chart;
        chart.resize(640, 420);
        chart.setMaxPopulation(30);
        chart.setPaperSpeed(0.098);
        chart.setShowMeanBand(true);
        for (int run = 0; run < 3; ++run) {
            const int i = chart.addRun(QString("stage 6, seed %1").arg(run + 1));
            std::vector<evo::HistoryPoint> h;
            for (int it = 0; it <= 400; it += 8) {
                const double best = 0.1 * (1 - std::exp(-it / (60.0 + 30 * run))) - 0.01 * run;
                h.push_back({it, it * 2 + 20, best, best - 0.25 * std::exp(-it / 150.0),
                             int(23 - 8 * std::exp(-it / 80.0)), best});
            }
            chart.appendPoints(i, h);
        }
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        chart.replotNow();
        std::string why;
        QVERIFY2(test::matchesGolden(chart.grab().toImage(), "fitness_chart", &why), why.c_str());
        QTemporaryDir dir;
        QVERIFY(chart.exportPng(dir.filePath("c.png"), 400, 300));
        QVERIFY(chart.exportPdf(dir.filePath("c.pdf")));
        QVERIFY(chart.exportCsv(dir.filePath("c.csv")));
        QFile csv(dir.filePath("c.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(csv.readAll().count('\n'), 1 + 3 * 51);
    }

    void robotViewThroughOsMesa() {
        evaluation::GaitEvaluator evaluator(sim::defaultModel());
        const render::Recording rec = render::recordGait(evaluator, test::handTripod(), 1.2, 0.02);
        QVERIFY(rec.frames.size() >= 60);
        RobotImageView view;
        view.resize(480, 360);
        const int frame = 50;
        view.setScene(
            render::buildScene(rec, frame, render::SceneOptions{}, view.orbitCamera().camera()),
            rec.frames[frame].centreOfMass_m);
        const QImage image = view.renderImage();
        if (image.isNull())
            QSKIP(qPrintable("no headless GL here: " + view.renderError()));
        QCOMPARE(image.size(), QSize(480, 360));
        std::string why;
        QVERIFY2(test::matchesGolden(image, "robot_view_osmesa", &why), why.c_str());
    }
};

QTEST_MAIN(TestWidgetGolden)
#include "test_widget_golden.moc"
