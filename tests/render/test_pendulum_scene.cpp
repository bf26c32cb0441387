// The servo bench's pendulum as the workbench draws it (render/pendulum_scene.h), on OSMesa and
// EGL surfaceless: a golden image per backend (tests/render/golden/pendulum_<backend>.png,
// GS_UPDATE_GOLDEN=1 rewrites them; look at them before committing) compared with the tolerance
// of test_render (a channel off by more than 8/255 in at most 0.5 % of the pixels), and probes
// that the arm follows the angle and the measured ghost is drawn where the measured angle puts it.
#include "render/geometry.h"
#include "render/headless.h"
#include "render/pendulum_scene.h"
#include "render/png.h"

#include <QtTest>

#include <cmath>
#include <filesystem>

using namespace gs::render;

namespace {

constexpr int kWidth = 320, kHeight = 240;
constexpr int kChannelTolerance = 8;
constexpr double kMaxFractionOver = 0.005;

PendulumPose testPose() {
    PendulumPose p;
    p.length_m = 0.15;
    p.angle_rad = 0.7;
    p.ghost_rad = -0.3;
    return p;
}

QPoint project(const Camera& camera, const Eigen::Vector3d& p) {
    const Eigen::Matrix4d m = projectionMatrix(camera, double(kWidth) / kHeight) *
                              lookAt(camera.eye_m, camera.target_m, camera.up);
    const Eigen::Vector4d c = m * p.homogeneous();
    return {int((c.x() / c.w() * 0.5 + 0.5) * kWidth), int((0.5 - c.y() / c.w() * 0.5) * kHeight)};
}

/// The centre of the point mass at angle a (its front face, where the camera sees it).
Eigen::Vector3d massAt(double length, double a) {
    return Eigen::Vector3d(0.04, length * std::sin(a),
                           kPendulumAxisHeight_m - length * std::cos(a));
}

const std::uint8_t* pixel(const std::vector<std::uint8_t>& rgba, QPoint p) {
    return &rgba[(static_cast<std::size_t>(p.y()) * kWidth + p.x()) * 4];
}

} // namespace

Q_DECLARE_METATYPE(Backend)

class TestPendulumScene : public QObject {
    Q_OBJECT
private slots:
    void golden_data() {
        QTest::addColumn<Backend>("backend");
        QTest::newRow("osmesa") << Backend::OSMesa;
        QTest::newRow("egl") << Backend::EGL;
    }
    void golden() {
        QFETCH(Backend, backend);
        std::string error;
        if (!HeadlessContext::create(backend, 1, 1, &error))
            QSKIP(qPrintable(QString("backend %1 cannot be created here: %2")
                                 .arg(backendName(backend), QString::fromStdString(error))));
        const Scene scene = pendulumScene(testPose());
        Image actual{kWidth, kHeight, renderToImage(scene, kWidth, kHeight, backend, &error)};
        QVERIFY2(!actual.rgba.empty(), error.c_str());
        // the arm follows the angle: the mass's pixel is the mass's grey, not the background
        const std::uint8_t* m = pixel(actual.rgba, project(scene.camera, massAt(0.15, 0.7)));
        QVERIFY2(m[0] < 140 && std::abs(m[0] - m[2]) < 40,
                 qPrintable(QString("mass pixel %1 %2 %3").arg(m[0]).arg(m[1]).arg(m[2])));
        // the measured ghost: bluish where the measured angle puts the mass
        const std::uint8_t* g = pixel(actual.rgba, project(scene.camera, massAt(0.15, -0.3)));
        QVERIFY2(g[2] > g[0] + 30,
                 qPrintable(QString("ghost pixel %1 %2 %3").arg(g[0]).arg(g[1]).arg(g[2])));
        const std::string path = std::string(GS_SOURCE_DIR) + "/tests/render/golden/pendulum_" +
                                 backendName(backend) + ".png";
        if (qEnvironmentVariableIsSet("GS_UPDATE_GOLDEN")) {
            QVERIFY2(writePng(path, actual, &error), error.c_str());
            return;
        }
        Image expected;
        QVERIFY2(readPng(path, &expected, &error),
                 (error + " (GS_UPDATE_GOLDEN=1 regenerates it)").c_str());
        Image diffImage;
        const ImageDiff diff = compareImages(actual, expected, kChannelTolerance, &diffImage);
        if (!diff.within(kMaxFractionOver)) {
            std::filesystem::create_directories(GS_RENDER_OUTPUT_DIR);
            const std::string stem =
                std::string(GS_RENDER_OUTPUT_DIR) + "/pendulum_" + backendName(backend);
            writePng(stem + ".actual.png", actual, &error);
            if (!diff.sizeMismatch)
                writePng(stem + ".diff.png", diffImage, &error);
            qWarning("golden mismatch: see %s.actual.png", stem.c_str());
        }
        QVERIFY2(!diff.sizeMismatch, "image size differs from the golden");
        QVERIFY2(diff.within(kMaxFractionOver),
                 qPrintable(QString("%1 % of pixels differ by more than %2")
                                .arg(diff.fractionOver * 100.0, 0, 'f', 3)
                                .arg(kChannelTolerance)));
    }

    void angleMovesTheMass() {
        std::string error;
        if (!HeadlessContext::create(Backend::OSMesa, 1, 1, &error))
            QSKIP("no OSMesa here");
        PendulumPose a;
        a.length_m = 0.1;
        PendulumPose b = a;
        b.angle_rad = 1.2;
        QVERIFY(renderToImage(pendulumScene(a), kWidth, kHeight, Backend::OSMesa, &error) !=
                renderToImage(pendulumScene(b), kWidth, kHeight, Backend::OSMesa, &error));
    }
};

QTEST_GUILESS_MAIN(TestPendulumScene)
#include "test_pendulum_scene.moc"
