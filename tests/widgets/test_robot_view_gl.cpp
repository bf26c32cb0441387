// The real QOpenGLWidget (RobotView) under a real X server (xvfb-run -a): it initialises the
// scene renderer through QOpenGLContext::getProcAddress, draws the robot and the floor, and
// its framebuffer is grabbed and probed. Skips cleanly without a display or GL 3.3.
#include "evaluation/gait_evaluator.h"
#include "render/robot_recording.h"
#include "render/robot_scene.h"
#include "widget_test_util.h"
#include "widgets/view3d/robot_image_view.h"
#include "widgets/view3d/robot_view.h"

#include <QGuiApplication>
#include <QtTest>

using namespace gs;
using namespace gs::widgets;

class TestRobotViewGl : public QObject {
    Q_OBJECT

private slots:
    void drawsTheRobot() {
        const QString platform = QGuiApplication::platformName();
        if (platform == "offscreen" || platform == "minimal")
            QSKIP("QOpenGLWidget needs a window system (run under xvfb-run -a)");
        evaluation::GaitEvaluator evaluator(sim::defaultModel());
        const render::Recording rec = render::recordGait(evaluator, test::handTripod(), 0.6, 0.02);
        RobotView view;
        view.resize(400, 300);
        view.setScene(
            render::buildScene(rec, 20, render::SceneOptions{}, view.orbitCamera().camera()),
            rec.frames[20].centreOfMass_m);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        const QImage image = view.grabFramebuffer();
        if (!view.renderError().isEmpty())
            QSKIP(qPrintable("no usable GL: " + view.renderError()));
        QVERIFY(!image.isNull());
        qInfo("GL: %s", qPrintable(view.glVersion()));
        // The same scene rendered headlessly (OSMesa) looks the same, up to antialiasing.
        HeadlessSceneRenderer headless;
        const QImage reference = headless.render(view.scene(), image.width(), image.height());
        if (!reference.isNull()) {
            const render::ImageDiff d =
                render::compareImages(test::toImage(image), test::toImage(reference), 24);
            qInfo("QOpenGLWidget vs OSMesa: %.2f %% of pixels differ", 100 * d.fractionOver);
            if (d.fractionOver > 0.05) {
                std::filesystem::create_directories(GS_WIDGETS_OUTPUT_DIR);
                image.save(QString(GS_WIDGETS_OUTPUT_DIR) + "/robot_view_gl.actual.png");
            }
            QVERIFY(!d.sizeMismatch);
            QVERIFY(d.fractionOver < 0.05);
        }
        int trunkish = 0, coloured = 0;
        for (int y = 0; y < image.height(); y += 2)
            for (int x = 0; x < image.width(); x += 2) {
                const QColor c = image.pixelColor(x, y);
                if (std::abs(c.red() - c.green()) < 12 && std::abs(c.green() - c.blue()) < 20 &&
                    c.red() > 70 && c.red() < 140)
                    ++trunkish;
                if (c.saturation() > 120)
                    ++coloured;
            }
        QVERIFY2(trunkish > 200, "no trunk pixels");
        QVERIFY2(coloured > 200, "no coloured leg pixels");
    }
};

QTEST_MAIN(TestRobotViewGl)
#include "test_robot_view_gl.moc"
