// The whole reality-gap loop through the robot link (issue 5): gaitstudio-robotd runs a model
// with a hidden effect, `gaitstudio-cli robot record` records the 25 standard experiments from
// it into a data set, and `gaitstudio-cli diagnose` on that recording names the hidden effect.
// GS_DIAGNOSE_CANDIDATES (a comma list, as --candidates takes it) narrows the candidates: CI
// runs the rivals of a command delay, `ctest -L long -R robot_diagnose_all` every effect.
#include "robotd_process.h"
#include "sim/model.h"
#include "sim/parameters.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct CliRun {
    int exitCode = -1;
    QString out, err;
};

CliRun runCli(const QStringList& args, int timeout_ms) {
    QProcess p;
    p.start(RobotdProcess::cliPath(), args);
    CliRun r;
    if (!p.waitForStarted(5000) || !p.waitForFinished(timeout_ms)) {
        p.kill();
        p.waitForFinished(2000);
        r.err = "did not finish: " + args.join(' ');
        return r;
    }
    r.exitCode = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err += QString::fromUtf8(p.readAllStandardError());
    return r;
}

} // namespace

class TestRobotDiagnose : public QObject {
    Q_OBJECT

private slots:
    void recordedHiddenLatencyIsNamed() {
        QTemporaryDir tmp;
        gs::sim::SimModel hidden = gs::sim::defaultModel();
        hidden.name = "hidden latency 40 ms";
        gs::sim::setEffectEnabled(hidden, "latency", true);
        gs::sim::setParameter(hidden, "latency.delay_ms", 40);
        const QString modelPath = tmp.filePath("hidden.json");
        gs::sim::saveModel(hidden, modelPath.toStdString());

        RobotdProcess robotd({"--model", modelPath});
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        const QString recorded = tmp.filePath("recorded");
        const CliRun rec = runCli({"robot", "record", "--experiments", "paper", "--out", recorded,
                                   "--robot", robotd.tcpUrl(), "--json"},
                                  15 * 60 * 1000);
        QVERIFY2(rec.exitCode == 0, qPrintable(rec.err + rec.out));

        QStringList args = {"diagnose", recorded, "--json"};
        const QString candidates = qEnvironmentVariable("GS_DIAGNOSE_CANDIDATES");
        if (!candidates.isEmpty())
            args << "--candidates" << candidates;
        const CliRun diag = runCli(args, 30 * 60 * 1000);
        QVERIFY2(diag.exitCode == 0, qPrintable(diag.err + diag.out));
        const QJsonObject d = QJsonDocument::fromJson(diag.out.toUtf8()).object();
        qInfo("verdict %s in %.0f s: %s", qPrintable(d.value("verdict").toString()),
              d.value("wall_s").toDouble(), qPrintable(d.value("explanation").toString()));
        QCOMPARE(d.value("verdict").toString(), QString("latency"));
        if (!candidates.isEmpty())
            QCOMPARE(d.value("ranking").toArray().size(), candidates.split(',').size());
        const QJsonObject best = d.value("ranking").toArray().first().toObject();
        const double delay =
            best.value("parameters").toObject().value("latency.delay_ms").toDouble();
        qInfo("identified delay %.1f ms (hidden: 40 ms)", delay);
        // The link adds its own transport delay to the robot's: within 15 ms of the hidden one.
        QVERIFY2(std::abs(delay - 40) < 15, qPrintable(QString::number(delay)));
    }
};

QTEST_GUILESS_MAIN(TestRobotDiagnose)
#include "test_robot_diagnose.moc"
