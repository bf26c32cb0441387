// The reality-gap workbench's 3D replay: the measured robot posed from the data set (forward
// kinematics of the measured joint angles, the measured trunk pose) drawn as a translucent
// ghost over the simulated robot, switched by "Show measured ghost" (offscreen image view).
#include "../common/engine_under_test.h"
#include "ident/replay.h"
#include "render/robot_scene.h"
#include "widgets/reality_gap/experiment_replay_view.h"
#include "widgets/reality_gap/experiment_table.h"
#include "widgets/reality_gap/reality_gap_panel.h"
#include "widgets/view3d/playback_controller.h"
#include "widgets/view3d/robot_image_view.h"

#include <QCheckBox>
#include <QTabWidget>
#include <QtTest>

using namespace gs;
using namespace gs::widgets;

class TestExperimentReplay : public QObject {
    Q_OBJECT

    static QString example() { return QString(GS_EXAMPLES_DIR) + "/backlash-example"; }

    static QImage rendered(ExperimentReplayView& view) {
        auto* image = dynamic_cast<RobotImageView*>(view.robotView()->view());
        return image ? image->renderImage() : QImage();
    }

    static long long differingPixels(const QImage& a, const QImage& b) {
        if (a.size() != b.size())
            return -1;
        long long n = 0;
        for (int y = 0; y < a.height(); ++y) {
            for (int x = 0; x < a.width(); ++x) {
                const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
                if (std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) +
                        std::abs(p.blue() - q.blue()) >
                    24)
                    ++n;
            }
        }
        return n;
    }

private slots:
    void ghostToggleChangesTheImage() {
        const ident::Dataset data = ident::loadDataset(example().toStdString());
        const ident::Experiment* e = data.find("exp5"); // a floor gait: trunk pose measured
        QVERIFY(e);
        const sim::SimModel model = test::modelUnderTest();
        ident::ReplaySession session(model);
        const ident::ExperimentReplay replay = session.replay(*e);

        ExperimentReplayView view(ViewBackend::Headless);
        view.resize(480, 360);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setExperiment(model.robot, *e, &replay);
        view.robotView()->playback()->seek(view.robotView()->playback()->frameCount() / 2);
        QVERIFY(view.ghostToggle()->isChecked());
        const QImage withGhost = rendered(view);
        QVERIFY(!withGhost.isNull());
        view.ghostToggle()->setChecked(false);
        const QImage withoutGhost = rendered(view);
        const long long changed = differingPixels(withGhost, withoutGhost);
        QVERIFY2(changed > 200, qPrintable(QString::number(changed)));
        view.ghostToggle()->setChecked(true);
        QCOMPARE(differingPixels(rendered(view), withGhost), 0LL);
    }

    void ghostIsPosedFromTheMeasurements() {
        const ident::Dataset data = ident::loadDataset(example().toStdString());
        const sim::SimModel model = sim::defaultModel();
        const auto rowAt = [](const std::vector<double>& t, double frame_s) {
            size_t row = 0;
            while (row + 1 < t.size() && t[row + 1] - t.front() <= frame_s + 1e-9)
                ++row;
            return row;
        };
        // On the stand: forward kinematics of the measured angles lands on the separately
        // measured foot (trunk frame) within the measurement noise.
        const ident::Experiment* stand = data.find("exp1");
        QVERIFY(stand && stand->table.has("q1_1") && stand->table.has("foot1_x"));
        ExperimentReplayView view(ViewBackend::Headless);
        view.setExperiment(model.robot, *stand, nullptr);
        QVERIFY(view.measured() && view.measured()->frames.size() > 10);
        for (size_t i = 0; i < view.measured()->frames.size(); i += 7) {
            const render::PlaybackFrame& f = view.measured()->frames[i];
            const size_t row = rowAt(stand->table.t_s, f.t_s);
            const sim::BodyBox& trunk = f.boxes.front();
            QCOMPARE(trunk.position_m.z(), model.robot.standHeight_m);
            const Eigen::Vector3d foot =
                trunk.orientation.inverse() * (f.foot_m[0] - trunk.position_m);
            const Eigen::Vector3d measured(stand->table.column("foot1_x")[row],
                                           stand->table.column("foot1_y")[row],
                                           stand->table.column("foot1_z")[row]);
            QVERIFY2(
                (foot - measured).norm() < 0.004,
                qPrintable(QString("frame %1: %2 mm").arg(i).arg((foot - measured).norm() * 1000)));
        }
        // On the floor: the trunk box sits at the measured trunk position, turned as the
        // format defines (R = Rz(yaw) Rx(pitch) Ry(roll)).
        const ident::Experiment* floor = data.find("exp5");
        QVERIFY(floor && floor->table.has("trunk_x") && floor->table.has("trunk_yaw"));
        view.setExperiment(model.robot, *floor, nullptr);
        const double deg = M_PI / 180.0;
        for (size_t i = 0; i < view.measured()->frames.size(); i += 7) {
            const render::PlaybackFrame& f = view.measured()->frames[i];
            const size_t row = rowAt(floor->table.t_s, f.t_s);
            const auto& c = [&](const char* name) { return floor->table.column(name)[row]; };
            const sim::BodyBox& trunk = f.boxes.front();
            QVERIFY((trunk.position_m - Eigen::Vector3d(c("trunk_x"), c("trunk_y"), c("trunk_z")))
                        .norm() < 1e-9);
            const Eigen::Matrix3d r =
                (Eigen::AngleAxisd(c("trunk_yaw") * deg, Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(c("trunk_pitch") * deg, Eigen::Vector3d::UnitX()) *
                 Eigen::AngleAxisd(c("trunk_roll") * deg, Eigen::Vector3d::UnitY()))
                    .toRotationMatrix();
            QVERIFY((trunk.orientation.toRotationMatrix() - r).norm() < 1e-9);
        }
    }

    void workbenchHasTheReplayTab() {
        RealityGapPanel panel;
        panel.resize(1200, 700);
        panel.show();
        QVERIFY(panel.openDataset(example(), nullptr, false));
        QVERIFY(panel.replayView());
        QVERIFY(!panel.replayView()->measured());
        panel.experiments()->selectExperiment("exp4");
        QVERIFY(panel.replayView()->measured());
        QVERIFY(panel.replayView()->robotView()->playback()->frameCount() > 10);
        QVERIFY(panel.replayView()->findChild<QCheckBox*>("showMeasuredGhost"));
    }
};

QTEST_MAIN(TestExperimentReplay)
#include "test_experiment_replay.moc"
