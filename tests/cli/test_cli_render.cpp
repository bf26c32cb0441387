// gaitstudio-cli render: a PNG of the requested size with the robot in it, every camera
// preset, bad input answered with one line and exit code 2, and the benchmark's JSON keys.
#include "../common/cli_run.h"
#include "render/png.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cstdlib>

namespace {

using clitest::Run;

using clitest::cli;

QString tripod() {
    return QString(GS_SOURCE_DIR) + "/resources/gaits/hand-tripod.json";
}

/// Pixels whose colour differs from the top-left corner (the background) by more than 40 in
/// some channel.
long long pixelsUnlikeCorner(const gs::render::Image& image) {
    const std::uint8_t* bg = image.rgba.data();
    long long n = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        for (int c = 0; c < 3; ++c) {
            if (std::abs(int(image.rgba[i + c]) - int(bg[c])) > 40) {
                ++n;
                break;
            }
        }
    }
    return n;
}

/// Pixels coloured like a leg (strongly saturated: the floor and sky are grey-blue).
long long saturatedPixels(const gs::render::Image& image) {
    long long n = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        const int r = image.rgba[i], g = image.rgba[i + 1], b = image.rgba[i + 2];
        if (std::max({r, g, b}) - std::min({r, g, b}) > 90)
            ++n;
    }
    return n;
}

} // namespace

class TestCliRender : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

    void expectBadInput(const QStringList& args, const QStringList& mustName) {
        clitest::expectBadInput(args, mustName);
    }

private slots:
    void writesPngOfRequestedSizeWithTheRobot_data() {
        QTest::addColumn<QString>("camera");
        for (const char* c : {"default", "side", "top", "front", "follow"})
            QTest::newRow(c) << QString(c);
    }
    void writesPngOfRequestedSizeWithTheRobot() {
        QFETCH(QString, camera);
        const QString out = dir.filePath("shot-" + camera + ".png");
        const Run r = cli({"render", "--gait", tripod(), "--time", "0.8", "--out", out, "--size",
                           "320x200", "--camera", camera, "--json"});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["width"].toInt(), 320);
        QCOMPARE(o["camera"].toString(), camera);
        gs::render::Image image;
        std::string error;
        QVERIFY2(gs::render::readPng(out.toStdString(), &image, &error), error.c_str());
        QCOMPARE(image.width, 320);
        QCOMPARE(image.height, 200);
        const long long pixels = 320LL * 200;
        QVERIFY2(pixelsUnlikeCorner(image) > pixels / 100,
                 qPrintable(QString::number(pixelsUnlikeCorner(image))));
        QVERIFY2(saturatedPixels(image) > 50, qPrintable(QString::number(saturatedPixels(image))));
        QVERIFY(!QFileInfo::exists(out + ".tmp")); // written atomically, no leftovers
    }

    void laterTimeShowsTheRobotElsewhere() {
        const QString a = dir.filePath("t0.png"), b = dir.filePath("t2.png");
        for (const auto& [t, out] : {std::pair{"0", a}, std::pair{"2.0", b}}) {
            const Run r = cli({"render", "--gait", tripod(), "--time", t, "--out", out, "--size",
                               "200x150", "--camera", "top"});
            QVERIFY2(r.code == 0, r.err.constData());
        }
        gs::render::Image ia, ib;
        std::string error;
        QVERIFY(gs::render::readPng(a.toStdString(), &ia, &error));
        QVERIFY(gs::render::readPng(b.toStdString(), &ib, &error));
        QVERIFY(gs::render::compareImages(ia, ib, 12).pixelsOver > 100);
    }

    void badInputIsOneLineAndExitTwo() {
        const QString out = dir.filePath("bad.png");
        expectBadInput({"render", "--gait", tripod(), "--out", out, "--camera", "fisheye"},
                       {"--camera", "fisheye", "default"});
        expectBadInput({"render", "--gait", tripod(), "--out", out, "--size", "800by600"},
                       {"--size", "800by600"});
        expectBadInput({"render", "--gait", tripod(), "--out", out, "--size", "0x600"},
                       {"--size", "0x600"});
        expectBadInput({"render", "--gait", tripod(), "--out", out, "--time", "-1"},
                       {"--time", "-1"});
        expectBadInput({"render", "--gait", tripod()}, {"--out"});
        expectBadInput({"render", "--gait", dir.filePath("missing.json"), "--out", out},
                       {"missing.json"});
        expectBadInput({"render", "--bench", "--frames", "0"}, {"--frames", "0"});
        QVERIFY(!QFileInfo::exists(out));
    }

    void benchReportsFramesPerSecond() {
        const Run r = cli({"render", "--bench", "--frames", "5", "--json"});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        for (const char* key : {"fps", "frames", "width", "height", "backend", "gl_renderer"})
            QVERIFY2(o.contains(key), key);
        QCOMPARE(o["frames"].toInt(), 5);
        QCOMPARE(o["width"].toInt(), 1280);
        QCOMPARE(o["height"].toInt(), 720);
        QVERIFY(o["fps"].toDouble() > 0);
        QVERIFY(!o["gl_renderer"].toString().isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestCliRender)
#include "test_cli_render.moc"
