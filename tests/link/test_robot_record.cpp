// `gaitstudio-cli robot record` end to end against gaitstudio-robotd: exp1 (stand) and exp5
// (floor) recorded into a data set that gs::ident::loadDataset reads, with the columns of the
// shared example; a link lost during an experiment keeps the rows and marks it incomplete.
#include "ident/dataset.h"
#include "link_test_util.h"
#include "robotd_process.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace linktest;

namespace {

struct CliRun {
    int exitCode = -1;
    QString out, err;
};

CliRun runCli(const QStringList& args, int timeout_ms = 60000) {
    QProcess p;
    p.start(RobotdProcess::cliPath(), args);
    CliRun r;
    if (!p.waitForStarted(5000))
        return r;
    (void)waitFor([&] { return p.state() == QProcess::NotRunning; }, timeout_ms);
    if (p.state() != QProcess::NotRunning) {
        p.kill();
        p.waitForFinished(2000);
    }
    r.exitCode = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

/// `robot record` of the paper's exp1 (stand) and exp5 (floor) from the robot into `out`.
CliRun recordExp1AndExp5(const RobotdProcess& robotd, const QString& out) {
    return runCli({"robot", "record", "--experiments", "paper", "--only", "exp1,exp5", "--out", out,
                   "--robot", robotd.tcpUrl(), "--json"});
}

const gs::ident::Experiment* exampleExperiment(const std::string& id) {
    static const gs::ident::Dataset example =
        gs::ident::loadDataset(GS_SHARED_DIR "/data/baseline-example");
    return example.find(id);
}

} // namespace

class TestRobotRecord : public QObject {
    Q_OBJECT

private slots:
    void recordsExp1AndExp5() {
        RobotdProcess robotd;
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        QTemporaryDir tmp;
        const QString out = tmp.filePath("recorded");
        const CliRun r = recordExp1AndExp5(robotd, out);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        const QJsonObject result = QJsonDocument::fromJson(r.out.toUtf8()).object();
        qInfo("record: %s",
              qPrintable(QString::fromUtf8(
                  QJsonDocument(result.value("link").toObject()).toJson(QJsonDocument::Compact))));

        const gs::ident::Dataset ds = gs::ident::loadDataset(out.toStdString());
        QCOMPARE(ds.experiments.size(), size_t(2));
        QCOMPARE(ds.robot, std::string("ragno-v1"));
        for (const gs::ident::Experiment& e : ds.experiments) {
            const gs::ident::Experiment* ref = exampleExperiment(e.id);
            QVERIFY(ref);
            QVERIFY(!e.incomplete);
            QCOMPARE(e.title, ref->title);
            QVERIFY(e.setup == ref->setup && e.score == ref->score && e.channels == ref->channels);
            QVERIFY2(e.table.columns == ref->table.columns, e.id.c_str()); // the same columns
            QCOMPARE(e.table.rows(), ref->table.rows());                   // 10 ms rows, 0..T
            QCOMPARE(e.table.t_s.front(), 0.0);
            QVERIFY(std::abs(e.table.t_s.back() - ref->table.t_s.back()) < 1e-9);
            // The references change on the 0.1 s grid (within one 10 ms row) to the same values.
            int late = 0;
            for (size_t row = 0; row < e.table.rows(); ++row) {
                const double t = e.table.t_s[row];
                const int k =
                    std::min(int(std::floor(t * 10 + 1e-6)), int(ref->table.rows() - 1) / 10);
                bool same = true;
                for (int j = 0; j < 18; ++j)
                    same = same && std::abs(e.table.refs_deg[row][j] -
                                            ref->table.refs_deg[size_t(k) * 10][j]) < 0.006;
                if (!same)
                    ++late;
            }
            qInfo(
                "%s: %zu rows, %d rows whose reference differs from the 0.1 s grid (arrived late)",
                e.id.c_str(), e.table.rows(), late);
            QVERIFY(late <= int(e.table.rows() / 10) + 1);
            for (const std::string& c : e.channels)
                for (double v : e.table.column(c))
                    QVERIFY(std::isfinite(v)); // MOCAP arrived with every FEEDBACK
        }
        // exp1 on the stand: the same model as the example, so the foot follows the same path.
        const gs::ident::Experiment* exp1 = ds.find("exp1");
        const gs::ident::Experiment* ref1 = exampleExperiment("exp1");
        double sum = 0;
        for (size_t row = 0; row < exp1->table.rows(); ++row) {
            double d2 = 0;
            for (const char* c : {"foot1_x", "foot1_y", "foot1_z"})
                d2 += std::pow(exp1->table.column(c)[row] - ref1->table.column(c)[row], 2);
            sum += d2;
        }
        const double rms_mm = std::sqrt(sum / double(exp1->table.rows())) * 1000;
        // exp5 on the floor: walks forward like the example.
        const gs::ident::Experiment* exp5 = ds.find("exp5");
        const double y = exp5->table.column("trunk_y").back();
        const double yRef = exampleExperiment("exp5")->table.column("trunk_y").back();
        qInfo("exp1 foot 1 RMS distance to the shared example %.2f mm; exp5 end trunk_y %.4f m "
              "(example %.4f m)",
              rms_mm, y, yRef);
        QVERIFY(rms_mm < 5.0);
        QVERIFY(std::abs(y - yRef) < 0.05);
    }

    // What the virtual robot records is what its engine simulates: compared with the model on
    // the engine the robot runs (GS_TEST_ENGINE, default ODE) the error is small, on the other
    // engine it is the engine gap, several times larger.
    void recordingMatchesItsEngine() {
        const QString engine = qEnvironmentVariable("GS_TEST_ENGINE", "ode");
        const QString other = engine == "ode" ? "mujoco" : "ode";
        RobotdProcess robotd;
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        QTemporaryDir tmp;
        const QString out = tmp.filePath("recorded");
        const CliRun r = recordExp1AndExp5(robotd, out);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        auto total = [&](const QString& e, CliRun& run) {
            run = runCli({"compare", out, "--engine", e, "--json"});
            return QJsonDocument::fromJson(run.out.toUtf8())
                .object()
                .value("total_error")
                .toDouble();
        };
        CliRun own, gap;
        const double ownError = total(engine, own);
        QVERIFY2(own.exitCode == 0, qPrintable(own.err));
        const double gapError = total(other, gap);
        if (gap.exitCode == 2 && gap.err.contains("libmujoco-dev"))
            QSKIP("built without MuJoCo: no other engine to compare with");
        QVERIFY2(gap.exitCode == 0, qPrintable(gap.err));
        qInfo("recorded on %s: compare error %.4f on %s, %.4f on %s", qPrintable(engine), ownError,
              qPrintable(engine), gapError, qPrintable(other));
        QVERIFY(ownError > 0); // the sensors' noise
        // measured: own 0.04…0.18 (the link's timing varies), the gap 0.76…0.88
        QVERIFY2(gapError > 2 * ownError, "the recording must follow the robot's own engine");
    }

    void linkDropKeepsRowsMarksIncomplete() {
        RobotdProcess robotd;
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        QTemporaryDir tmp;
        const QString out = tmp.filePath("dropped");
        QProcess cli;
        cli.start(RobotdProcess::cliPath(),
                  {"robot", "record", "--experiments", "paper", "--only", "exp5,exp6", "--out", out,
                   "--robot", robotd.tcpUrl()});
        QVERIFY(cli.waitForStarted(5000));
        // Pull the plug once exp5 is half written.
        const QString csv = out + "/exp5.csv";
        QVERIFY(waitFor(
            [&] {
                QFile f(csv);
                return f.open(QIODevice::ReadOnly) && f.readAll().count('\n') > 160;
            },
            30000));
        robotd.kill();
        QVERIFY(waitFor([&] { return cli.state() == QProcess::NotRunning; }, 10000));
        const QString err = QString::fromUtf8(cli.readAllStandardError());
        qInfo("CLI after the link dropped (exit %d): %s", cli.exitCode(),
              qPrintable(err.trimmed().right(300)));
        QCOMPARE(cli.exitCode(), 1);
        QVERIFY2(err.contains("incomplete"), qPrintable(err));

        const gs::ident::Dataset ds = gs::ident::loadDataset(out.toStdString());
        QCOMPARE(ds.experiments.size(), size_t(1)); // exp6 never started
        const gs::ident::Experiment& e = ds.experiments.front();
        QCOMPARE(e.id, std::string("exp5"));
        QVERIFY(e.incomplete);
        qInfo("exp5 kept %zu rows up to t = %.2f s, marked incomplete", e.table.rows(),
              e.table.t_s.back());
        QVERIFY(e.table.rows() > 150 && e.table.rows() < 321);
    }
};

QTEST_GUILESS_MAIN(TestRobotRecord)
#include "test_robot_record.moc"
