// The safety check on the command line: check-gait reports, and robot upload/play refuse a
// failing gait with the reasons (exit 2) before touching the robot unless --override-safety.
#include "../common/cli_run.h"
#include "common/resources.h"
#include "gait/gait_file.h"
#include "robotd_process.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

using clitest::Run;

Run cli(const QStringList& args) {
    return clitest::cli(args, 120000);
}

/// Leg 2 femur jumps 55 deg in one control step and back four steps later.
QString writeUnsafeGait(const QTemporaryDir& dir) {
    gs::gait::Gait g = gs::gait::Gait::makeContinuous(16);
    g.name = "femur jump";
    for (int k = 4; k < 8; ++k)
        g.refs_deg[k][gs::robot::jointIndex(1, 1)] = 55.0;
    const QString path = dir.filePath("unsafe.json");
    gs::gait::saveGait(g, path.toStdString());
    return path;
}

const QString kTripod = QString::fromStdString(gs::resourcePath("gaits/hand-tripod.json"));

} // namespace

class TestCheckGaitCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

private slots:
    void handTripodIsSafe() {
        const Run r = cli({"check-gait", kTripod, "--json"});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["passes"].toBool(), true);
        QCOMPARE(o["errors"].toInt(), 0);
        QVERIFY(o["min_stability_margin_m"].toDouble() > 0);
        for (const auto f : o["findings"].toArray())
            QVERIFY(f.toObject()["severity"].toString() != "error");
    }

    void unsafeGaitIsReported() {
        const Run r = cli({"check-gait", writeUnsafeGait(dir), "--json"});
        QCOMPARE(r.code, 1);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["passes"].toBool(), false);
        bool found = false;
        for (const auto v : o["findings"].toArray()) {
            const QJsonObject f = v.toObject();
            if (f["check"] == "joint_speed" && f["severity"] == "error") {
                found = true;
                QCOMPARE(f["leg"].toInt(), 2);
                QCOMPARE(f["joint"].toString(), QString("leg 2 femur"));
                QCOMPARE(f["step"].toInt(), 4);
                QCOMPARE(f["value"].toDouble(), 550.0);
                QVERIFY(f["limit"].toDouble() > 450 && f["limit"].toDouble() < 460);
                QVERIFY(!f["message"].toString().isEmpty());
            }
        }
        QVERIFY2(found, r.out.constData());
        const Run text = cli({"check-gait", writeUnsafeGait(dir)});
        QVERIFY2(text.out.contains("NOT safe") && text.out.contains("leg 2 femur"),
                 text.out.constData());
    }

    void badInputNamesTheFile() {
        const Run r = cli({"check-gait", dir.filePath("missing.json")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("missing.json"), r.err.constData());
    }

    void robotUploadRefusesUnsafeGait() {
        // Refused before connecting: nothing listens at this address.
        for (const char* command : {"upload", "play"}) {
            const Run r =
                cli({"robot", command, writeUnsafeGait(dir), "--robot", "tcp://127.0.0.1:9"});
            QVERIFY2(r.code == 2, qPrintable(QString::number(r.code) + ": " + r.err));
            QVERIFY2(r.err.contains("safety check") && r.err.contains("leg 2 femur") &&
                         r.err.contains("--override-safety"),
                     r.err.constData());
        }
    }

    void overrideSendsItAnyway() {
        RobotdProcess robotd;
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        const Run refused =
            cli({"robot", "upload", writeUnsafeGait(dir), "--robot", robotd.tcpUrl()});
        QCOMPARE(refused.code, 2);
        QVERIFY(!robotd.log().contains("commit"));
        const Run sent = cli({"robot", "upload", writeUnsafeGait(dir), "--robot", robotd.tcpUrl(),
                              "--override-safety", "--json"});
        QVERIFY2(sent.code == 0, sent.err.constData());
        QVERIFY2(sent.err.contains("failed the safety check"), sent.err.constData());
        QCOMPARE(QJsonDocument::fromJson(sent.out).object()["ok"].toBool(), true);
        const Run safe = cli({"robot", "upload", kTripod, "--robot", robotd.tcpUrl(), "--json"});
        QVERIFY2(safe.code == 0, safe.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestCheckGaitCli)
#include "test_check_gait_cli.moc"
