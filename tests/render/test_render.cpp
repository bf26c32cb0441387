// Scene renderer tests on OSMesa and EGL surfaceless. Golden images live in
// tests/render/golden/scene_<backend>.png, one per backend (lighting and rasterisation may
// differ between them). To regenerate them after an intended change of the renderer or of
// test_scene.cpp:   GS_UPDATE_GOLDEN=1 ./test_render   then look at the PNGs before committing.
// A backend whose context cannot be created skips its tests with the reason.
#include "render/geometry.h"
#include "render/headless.h"
#include "render/png.h"
#include "render/renderer.h"
#include "test_scene.h"

#include <QtTest>

#include <cstdlib>
#include <filesystem>

using namespace gs::render;

namespace {

constexpr int kWidth = 320, kHeight = 240;
// Golden tolerance: a pixel counts as different if a channel differs by more than 8 / 255;
// at most 0.5 % of the pixels may.
constexpr int kChannelTolerance = 8;
constexpr double kMaxFractionOver = 0.005;

std::string goldenPath(Backend b) {
    return std::string(GS_SOURCE_DIR) + "/tests/render/golden/scene_" + backendName(b) + ".png";
}

std::string outputPath(const std::string& name) {
    std::filesystem::create_directories(GS_RENDER_OUTPUT_DIR);
    return std::string(GS_RENDER_OUTPUT_DIR) + "/" + name;
}

void addBackendRows() {
    QTest::addColumn<Backend>("backend");
    QTest::newRow("osmesa") << Backend::OSMesa;
    QTest::newRow("egl") << Backend::EGL;
}

/// Pixel (x, y) counted from the top-left of a top-down RGBA image.
const std::uint8_t* pixel(const Image& image, int x, int y) {
    return &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
}

/// Where a world point lands in the image (top-left origin).
QPoint project(const Camera& camera, const Eigen::Vector3d& p) {
    const Eigen::Matrix4d m = projectionMatrix(camera, double(kWidth) / kHeight) *
                              lookAt(camera.eye_m, camera.target_m, camera.up);
    const Eigen::Vector4d c = m * p.homogeneous();
    const double x = (c.x() / c.w() * 0.5 + 0.5) * kWidth;
    const double y = (0.5 - c.y() / c.w() * 0.5) * kHeight;
    return {int(x), int(y)};
}

} // namespace

Q_DECLARE_METATYPE(Backend)

class TestRender : public QObject {
    Q_OBJECT

    /// Renders the test scene, or QSKIPs (from the calling test) if the backend is missing.
    static bool renderScene(Backend backend, Image* image, Profile profile = Profile::Core) {
        std::string error;
        auto context = HeadlessContext::create(backend, kWidth, kHeight, &error, profile);
        if (!context) {
            qWarning("%s backend unavailable: %s", backendName(backend), error.c_str());
            return false;
        }
        SceneRenderer renderer;
        if (!renderer.initialize(context->getProcAddress())) {
            qWarning("initialize failed: %s", renderer.lastError().c_str());
            return false;
        }
        renderer.resize(kWidth, kHeight);
        const bool ok = renderer.render(test::makeTestScene().scene);
        if (!ok)
            qWarning("render failed: %s", renderer.lastError().c_str());
        image->width = kWidth;
        image->height = kHeight;
        image->rgba = renderer.readPixelsRGBA(kWidth, kHeight);
        renderer.release();
        return ok && image->rgba.size() == std::size_t(kWidth) * kHeight * 4;
    }

#define GS_RENDER_OR_SKIP(backend, image, ...)                                                     \
    do {                                                                                           \
        std::string why;                                                                           \
        if (!HeadlessContext::create(backend, 1, 1, &why __VA_OPT__(, ) __VA_ARGS__))              \
            QSKIP(qPrintable(QString("backend %1 cannot be created here: %2")                      \
                                 .arg(backendName(backend), QString::fromStdString(why))));        \
        QVERIFY(renderScene(backend, &(image)__VA_OPT__(, ) __VA_ARGS__));                         \
    } while (false)

private slots:
    void golden_data() {
        addBackendRows();
    }
    void golden() {
        QFETCH(Backend, backend);
        Image actual;
        GS_RENDER_OR_SKIP(backend, actual);
        const std::string path = goldenPath(backend);
        std::string error;
        if (qEnvironmentVariableIsSet("GS_UPDATE_GOLDEN")) {
            QVERIFY2(writePng(path, actual, &error), error.c_str());
            qInfo("golden written: %s", path.c_str());
            return;
        }
        Image expected;
        QVERIFY2(readPng(path, &expected, &error),
                 (error + " (GS_UPDATE_GOLDEN=1 regenerates it)").c_str());
        Image diffImage;
        const ImageDiff diff = compareImages(actual, expected, kChannelTolerance, &diffImage);
        if (!diff.within(kMaxFractionOver)) {
            const std::string stem = std::string("scene_") + backendName(backend);
            const std::string actualPath = outputPath(stem + ".actual.png");
            const std::string diffPath = outputPath(stem + ".diff.png");
            writePng(actualPath, actual, &error);
            if (!diff.sizeMismatch)
                writePng(diffPath, diffImage, &error);
            qWarning("golden mismatch: actual %s, diff %s, golden %s", actualPath.c_str(),
                     diffPath.c_str(), path.c_str());
        }
        QVERIFY2(!diff.sizeMismatch, "image size differs from the golden");
        QVERIFY2(diff.within(kMaxFractionOver),
                 qPrintable(QString("%1 % of pixels differ by more than %2 (max %3, allowed "
                                    "%4 %)")
                                .arg(diff.fractionOver * 100.0, 0, 'f', 3)
                                .arg(kChannelTolerance)
                                .arg(diff.maxChannelDiff)
                                .arg(kMaxFractionOver * 100.0)));
    }

    void pixelProbes_data() {
        addBackendRows();
    }
    void pixelProbes() {
        QFETCH(Backend, backend);
        Image image;
        GS_RENDER_OR_SKIP(backend, image);
        const test::TestScene t = test::makeTestScene();
        // An opaque background stays opaque under shadows, markers and ghosts.
        for (std::size_t i = 3; i < image.rgba.size(); i += 4)
            QCOMPARE(int(image.rgba[i]), 255);
        const Rgba bg = t.scene.background;
        for (QPoint corner : {QPoint(1, 1), QPoint(kWidth - 2, 1)}) {
            const std::uint8_t* p = pixel(image, corner.x(), corner.y());
            QVERIFY(std::abs(p[0] - bg.r * 255.f) <= 1.0f);
            QVERIFY(std::abs(p[1] - bg.g * 255.f) <= 1.0f);
            QVERIFY(std::abs(p[2] - bg.b * 255.f) <= 1.0f);
        }
        // The right-front leg's femur: the leg's colour times one shading factor.
        const QPoint femur = project(t.scene.camera, t.femurMid[0]);
        const std::uint8_t* p = pixel(image, femur.x(), femur.y());
        const Rgba c = t.legColours[0];
        const float k = p[0] / (255.f * c.r);
        QVERIFY2(k > 0.3f && k < 1.2f, qPrintable(QString("shade %1").arg(k)));
        QVERIFY2(std::abs(p[1] - k * 255.f * c.g) < 12.f && std::abs(p[2] - k * 255.f * c.b) < 12.f,
                 qPrintable(QString("femur pixel %1 %2 %3").arg(p[0]).arg(p[1]).arg(p[2])));
        // The on-top centre-of-mass marker shows through the trunk.
        const QPoint com = project(t.scene.camera, t.centreOfMass);
        const std::uint8_t* m = pixel(image, com.x(), com.y());
        QVERIFY2(m[0] > 230 && m[1] > 190 && m[2] < 40,
                 qPrintable(QString("marker pixel %1 %2 %3").arg(m[0]).arg(m[1]).arg(m[2])));
    }

    void deterministic_data() {
        addBackendRows();
    }
    void deterministic() {
        QFETCH(Backend, backend);
        Image a, b;
        GS_RENDER_OR_SKIP(backend, a);
        QVERIFY(renderScene(backend, &b));
        QVERIFY(a.rgba == b.rgba);
        std::string error;
        QVERIFY(renderToImage(test::makeTestScene().scene, kWidth, kHeight, backend, &error) ==
                a.rgba);
    }

    void ghostBoxesAreTranslucent_data() {
        addBackendRows();
    }
    void ghostBoxesAreTranslucent() {
        QFETCH(Backend, backend);
        Scene s;
        s.floor.visible = false;
        s.background = {0.8f, 0.85f, 0.9f, 1.0f};
        s.camera = Camera::orbit(Eigen::Vector3d::Zero(), 0.5, 0.4, 1.0);
        Box ghost;
        ghost.size_m = {0.2, 0.2, 0.2};
        ghost.colour = {1.0f, 0.0f, 0.0f, 1.0f};
        ghost.ghost = true;
        s.boxes.push_back(ghost);
        std::string error;
        const std::vector<std::uint8_t> rgba = renderToImage(s, kWidth, kHeight, backend, &error);
        if (rgba.empty())
            QSKIP(qPrintable(QString::fromStdString(error)));
        const Image image{kWidth, kHeight, rgba};
        // One front face blended over the background with alpha kGhostAlpha.
        const std::uint8_t* p = pixel(image, kWidth / 2, kHeight / 2);
        const float keep = 1.0f - kGhostAlpha;
        QVERIFY2(
            std::abs(p[1] - keep * 255.f * s.background.g) <= 2.f &&
                std::abs(p[2] - keep * 255.f * s.background.b) <= 2.f &&
                p[0] > keep * 255.f * s.background.r + 30.f && p[3] == 255,
            qPrintable(QString("ghost pixel %1 %2 %3 %4").arg(p[0]).arg(p[1]).arg(p[2]).arg(p[3])));
    }

    void compatibilityProfileMatchesCore_data() {
        addBackendRows();
    }
    void compatibilityProfileMatchesCore() {
        QFETCH(Backend, backend);
        Image core, compat;
        GS_RENDER_OR_SKIP(backend, core);
        GS_RENDER_OR_SKIP(backend, compat, Profile::Compatibility);
        const ImageDiff diff = compareImages(compat, core, kChannelTolerance);
        QVERIFY(diff.within(kMaxFractionOver));
    }

    void benchmarkRuns_data() {
        addBackendRows();
    }
    void benchmarkRuns() {
        QFETCH(Backend, backend);
        std::string error;
        if (!HeadlessContext::create(backend, 1, 1, &error))
            QSKIP(qPrintable(QString::fromStdString(error)));
        const double fps = benchmarkFramesPerSecond(test::makeTestScene().scene, kWidth, kHeight,
                                                    backend, 5, &error);
        QVERIFY2(fps > 0.0, error.c_str());
        qInfo("%s: %.0f fps at %dx%d", backendName(backend), fps, kWidth, kHeight);
    }

    void failuresAreReported() {
        std::string error;
        QVERIFY(!HeadlessContext::create(Backend::OSMesa, 0, 10, &error));
        QVERIFY(error.find("bad size") != std::string::npos);
        SceneRenderer renderer;
        QVERIFY(!renderer.initialize([](const char*) -> void* { return nullptr; }));
        QVERIFY(renderer.lastError().find("glGetError") != std::string::npos);
        QVERIFY(!renderer.render(Scene{}));
        QVERIFY(!renderer.lastError().empty());
    }

    void geometry() {
        // A point at height h moves to the floor along toLight.
        const Eigen::Vector3d toLight(0.5, -0.25, 1.0);
        const Eigen::Vector4d p = planarShadowMatrix(toLight) * Eigen::Vector4d(0.1, 0.2, 0.4, 1);
        const Eigen::Vector3d q = p.head<3>() / p.w();
        QVERIFY((q - Eigen::Vector3d(0.1 - 0.2, 0.2 + 0.1, 0.0)).norm() < 1e-12);
        // The camera looks down its -z axis at the target.
        const Camera cam = Camera::orbit({0.1, 0.2, 0.0}, 0.3, 0.4, 2.0);
        const Eigen::Vector4d t =
            lookAt(cam.eye_m, cam.target_m, cam.up) * cam.target_m.homogeneous();
        QVERIFY((t.head<3>() - Eigen::Vector3d(0, 0, -2.0)).norm() < 1e-9);
        // Cube faces wind counter-clockwise seen from outside.
        const std::vector<float> v = cubeVertices();
        const std::vector<std::uint16_t> idx = cubeIndices();
        QCOMPARE(idx.size(), std::size_t(36));
        for (std::size_t i = 0; i < idx.size(); i += 3) {
            const auto at = [&](int k) { return Eigen::Vector3f(&v[idx[i + k] * 6]); };
            const Eigen::Vector3f n(&v[idx[i] * 6 + 3]);
            QVERIFY((at(1) - at(0)).cross(at(2) - at(0)).dot(n) > 0.0f);
        }
    }

    void pngRoundTripAndDiff() {
        Image a;
        a.width = 7;
        a.height = 5;
        for (int i = 0; i < a.width * a.height * 4; ++i)
            a.rgba.push_back(static_cast<std::uint8_t>(i * 37));
        std::string error;
        const std::string path = outputPath("roundtrip.png");
        QVERIFY2(writePng(path, a, &error), error.c_str());
        Image b;
        QVERIFY2(readPng(path, &b, &error), error.c_str());
        QCOMPARE(b.width, a.width);
        QVERIFY(b.rgba == a.rgba);
        b.rgba[4 * 3 + 1] = static_cast<std::uint8_t>(b.rgba[4 * 3 + 1] + 20);
        Image diffImage;
        const ImageDiff d = compareImages(b, a, 8, &diffImage);
        QCOMPARE(d.pixelsOver, 1LL);
        QCOMPARE(d.maxChannelDiff, 20);
        QCOMPARE(int(diffImage.rgba[4 * 3]), 255);
        QVERIFY(!readPng(outputPath("missing.png"), &b, &error));
        QVERIFY(error.find("missing.png") != std::string::npos);
    }
};

QTEST_APPLESS_MAIN(TestRender)
#include "test_render.moc"
