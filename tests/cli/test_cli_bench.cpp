// gaitstudio-cli import-bench: pendulum-bench logs to a bench data set (docs/bench-setup.md);
// bad logs answered with one line naming file, key (entry index) and value, exit code 2.
#include "../common/cli_run.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace {

using clitest::cli;
using clitest::Run;

/// A tiny synthetic bam-layout log: `n` samples at 200 Hz, a goal step, torque off at the end.
QByteArray syntheticLog(int n, const QString& entryOverride = {}, int overrideAt = -1,
                        const QString& trajectory = "step") {
    QJsonArray entries;
    for (int i = 0; i < n; ++i) {
        QJsonObject e{{"timestamp", 0.005 * i},
                      {"position", 0.0015339807878856412 * (i % 9)},
                      {"goal_position", i < 4 ? 0.0 : 0.5},
                      {"torque_enable", i < n - 3},
                      {"speed", 0.25 * i},
                      {"current", 133.5},
                      {"input_volts", 12.0},
                      {"temp", 37.0},
                      {"load", 0.0}};
        entries.append(e);
    }
    QJsonObject log{
        {"mass", 0.535},     {"length", 0.1}, {"kp", 16}, {"vin", 15.0}, {"trajectory", trajectory},
        {"entries", entries}};
    QByteArray text = QJsonDocument(log).toJson(QJsonDocument::Compact);
    if (overrideAt >= 0) {
        // Replace entries[overrideAt] by the given JSON text (for malformed cases).
        QJsonDocument doc = QJsonDocument::fromJson(text);
        QJsonObject o = doc.object();
        QJsonArray a = o["entries"].toArray();
        a[overrideAt] = QJsonObject{{"__marker__", 1}};
        o["entries"] = a;
        text = QJsonDocument(o).toJson(QJsonDocument::Compact);
        text.replace("{\"__marker__\":1}", entryOverride.toUtf8());
    }
    return text;
}

} // namespace

class TestCliBench : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

    QString write(const QString& name, const QByteArray& text) {
        const QString path = dir.filePath(name);
        QFile f(path);
        f.open(QIODevice::WriteOnly);
        f.write(text);
        return path;
    }

private slots:
    void importsAndTheDataSetOpens() {
        const QString a = write("step_a.json", syntheticLog(12));
        const QString b = write("step_b.json", syntheticLog(20));
        const QString out = dir.filePath("bench-ds");
        const Run r = cli({"import-bench", a, b, "--out", out, "--json"});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["setup"].toString(), QString("bench"));
        QCOMPARE(o["logs"].toInt(), 2);
        QCOMPARE(o["rows"].toInt(), 32);
        QCOMPARE(o["experiments"].toArray()[1].toObject()["id"].toString(), QString("step_b"));
        QVERIFY(QFile::exists(out + "/dataset.json"));
        QVERIFY(QFile::exists(out + "/step_a.csv"));

        // compare replays it in the bundled bench model: angle error in rad, total and per
        // experiment.
        const Run c = cli({"compare", out, "--json"});
        QVERIFY2(c.code == 0, c.err.constData());
        const QJsonObject co = QJsonDocument::fromJson(c.out).object();
        QCOMPARE(co["setup"].toString(), QString("bench"));
        QVERIFY(co["angle_mae_rad"].toDouble() > 0);
        const QJsonArray per = co["experiments"].toArray();
        QCOMPARE(per.size(), 2);
        QCOMPARE(per[0].toObject()["samples"].toInt(), 12);
        QVERIFY(per[1].toObject()["angle_mae_rad"].toDouble() > 0);
        const double total = (per[0].toObject()["angle_mae_rad"].toDouble() * 12 +
                              per[1].toObject()["angle_mae_rad"].toDouble() * 20) /
                             32;
        QVERIFY(std::abs(total - co["angle_mae_rad"].toDouble()) < 1e-12);

        // identify fits the bench model (a few evaluations here); diagnose runs on bench data
        // and needs held-out experiments (these two logs are both kp 16, none has weight 0).
        const Run id = cli({"identify", out, "--max-evaluations", "12", "--json", "--out",
                            dir.filePath("fitted.json")});
        QVERIFY2(id.code == 0, id.err.constData());
        const QJsonObject io = QJsonDocument::fromJson(id.out).object();
        QVERIFY(io["fit_angle_mae_rad_after"].toDouble() <=
                io["fit_angle_mae_rad_before"].toDouble());
        QVERIFY(QFile::exists(dir.filePath("fitted.json")));
        QVERIFY(cli({"compare", out, "--model", dir.filePath("fitted.json")}).code == 0);
        clitest::expectBadInput(
            {"diagnose", out, "--loop", "--candidate-evaluations", "3", "--refit-evaluations", "3"},
            {"held-out experiments"});
    }

    void holdOutChoosesTheSplit() {
        const QString a = write("hold_a.json", syntheticLog(12));
        const QString b = write("hold_b.json", syntheticLog(20, {}, -1, "lift"));
        const QString out = dir.filePath("hold-ds");
        QVERIFY(cli({"import-bench", a, b, "--out", out}).code == 0);
        // by trajectory: the `lift` log is held out, whatever its gain
        const Run t = cli(
            {"identify", out, "--max-evaluations", "6", "--hold-out", "trajectory=lift", "--json"});
        QVERIFY2(t.code == 0, t.err.constData());
        const QJsonObject to = QJsonDocument::fromJson(t.out).object();
        QCOMPARE(to["hold_out"].toString(), QString("trajectory=lift"));
        QCOMPARE(to["fit_experiments"].toArray().size(), 1);
        QCOMPARE(to["heldout_experiments"].toArray()[0].toString(), QString("hold_b"));
        QVERIFY(to["heldout_angle_mae_rad_after"].toDouble() > 0);
        // by gain: kp 16 is both logs' gain, nothing is left to fit on
        clitest::expectBadInput({"identify", out, "--hold-out", "kp=16"}, {"no experiment left"});
        clitest::expectBadInput({"diagnose", out, "--hold-out", "trajectory=step,lift",
                                 "--candidate-evaluations", "3", "--refit-evaluations", "3"},
                                {"fit and held-out", "trajectory=step,lift"});
        clitest::expectBadInput({"identify", out, "--hold-out", "speed"}, {"--hold-out", "speed"});
        clitest::expectBadInput({"identify", out, "--hold-out", "kp=12,x"}, {"--hold-out", "x"});
    }

    void malformedLogs_data() {
        QTest::addColumn<QByteArray>("log");
        QTest::addColumn<QStringList>("mustName");
        QByteArray noKp = syntheticLog(6);
        noKp.replace("\"kp\":16,", "");
        QTest::newRow("missing key") << noKp << QStringList{"kp", "missing required key"};
        QTest::newRow("missing entry key")
            << syntheticLog(6,
                            R"({"timestamp":0.01,"position":0,"torque_enable":true,"speed":0,)"
                            R"("current":0,"input_volts":12,"temp":37})",
                            2)
            << QStringList{"entries[2].goal_position", "missing required key"};
        QTest::newRow("time backwards")
            << syntheticLog(
                   6,
                   R"({"timestamp":0.001,"position":0,"goal_position":0,)"
                   R"("torque_enable":true,"speed":0,"current":0,"input_volts":12,"temp":37})",
                   3)
            << QStringList{"entries[3].timestamp", "strictly increasing", "0.001"};
        QTest::newRow("NaN")
            << syntheticLog(
                   6,
                   R"({"timestamp":0.015,"position":NaN,"goal_position":0,)"
                   R"("torque_enable":true,"speed":0,"current":0,"input_volts":12,"temp":37})",
                   3)
            << QStringList{"entries[3].position", "not a finite number", "NaN"};
        QTest::newRow("wrong type")
            << syntheticLog(
                   6,
                   R"({"timestamp":0.015,"position":0,"goal_position":0,)"
                   R"("torque_enable":"yes","speed":0,"current":0,"input_volts":12,"temp":37})",
                   3)
            << QStringList{"entries[3].torque_enable", "true or false", "\"yes\""};
    }
    void malformedLogs() {
        QFETCH(QByteArray, log);
        QFETCH(QStringList, mustName);
        const QString good = write("good.json", syntheticLog(6));
        const QString bad =
            write(QString("bad_%1.json").arg(QTest::currentDataTag()).replace(' ', '_'), log);
        const QString out = dir.filePath(QString("never_%1").arg(QTest::currentDataTag()));
        mustName.prepend(QFileInfo(bad).fileName());
        clitest::expectBadInput({"import-bench", good, bad, "--out", out}, mustName);
        QVERIFY2(!QDir(out).exists(), "a refused import must not leave a data set behind");
    }

    void missingFile() {
        clitest::expectBadInput(
            {"import-bench", dir.filePath("nope.json"), "--out", dir.filePath("x")},
            {"nope.json", "no such bench log file"});
    }
};

QTEST_GUILESS_MAIN(TestCliBench)
#include "test_cli_bench.moc"
