// gaitstudio-cli evolve|diagnose --mpi under mpirun: the same results as the threaded run,
// several runs with a summary over seeds, and a rank that dies or stops answering.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Run {
    int code = -1;
    QByteArray out, err;
    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

Run start(const QString& program, const QStringList& args, const QStringList& env = {}) {
    QProcess p;
    QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
    e.insert("OMPI_ALLOW_RUN_AS_ROOT", "1");
    e.insert("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1");
    e.insert("OMPI_MCA_mpi_yield_when_idle", "1");
    for (const QString& kv : env)
        e.insert(kv.section('=', 0, 0), kv.section('=', 1));
    p.setProcessEnvironment(e);
    p.start(program, args);
    p.waitForFinished(600000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

// The engine under test (test_mpi_mujoco: GS_TEST_ENGINE=mujoco) for every CLI call.
QStringList withEngine(const QStringList& args) {
    const QString engine = qEnvironmentVariable("GS_TEST_ENGINE");
    return engine.isEmpty() ? args : args + QStringList{"--engine", engine};
}

Run cli(const QStringList& args) {
    return start(GS_CLI_PATH, withEngine(args));
}

Run mpirun(int ranks, const QStringList& args, const QStringList& env = {},
           const QStringList& mpirunOptions = {}) {
    return start("mpirun",
                 mpirunOptions +
                     QStringList{"--oversubscribe", "-n", QString::number(ranks), GS_CLI_PATH} +
                     withEngine(args),
                 env);
}

// A short run: Mp 20, Ts 0.4 s, 60 evaluations.
const QStringList kEvolve = {"evolve", "--stage",           "6",  "--seed",
                             "3",      "--max-evaluations", "60", "--time",
                             "0.4",    "--max-population",  "20", "--json"};

void compareRuns(const QJsonObject& a, const QJsonObject& b) {
    QCOMPARE(a.value("best_speed_mps").toDouble(), b.value("best_speed_mps").toDouble());
    QCOMPARE(a.value("best_fitness").toDouble(), b.value("best_fitness").toDouble());
    QCOMPARE(a.value("evaluations").toInteger(), b.value("evaluations").toInteger());
    QCOMPARE(a.value("simulations").toInteger(), b.value("simulations").toInteger());
    QCOMPARE(a.value("iterations").toInteger(), b.value("iterations").toInteger());
    QCOMPARE(a.value("population_final").toInteger(), b.value("population_final").toInteger());
    QCOMPARE(a.value("gait").toObject(), b.value("gait").toObject());
}

} // namespace

class TestMpi : public QObject {
    Q_OBJECT
    QTemporaryDir dir;
    QJsonObject threaded; // kEvolve with --threads 2

private slots:
    void initTestCase() {
        if (QStandardPaths::findExecutable("mpirun").isEmpty())
            QSKIP("mpirun not found");
        const Run t = cli(kEvolve + QStringList{"--threads", "2"});
        QCOMPARE(t.code, 0);
        threaded = t.json();
        QVERIFY(threaded.value("evaluations").toInteger() >= 60);
    }

    void evolveOverRanksMatchesThreads() {
        const Run m = mpirun(3, kEvolve + QStringList{"--mpi"});
        QVERIFY2(m.code == 0, m.err.constData());
        compareRuns(m.json(), threaded);
        // one rank: rank 0 evaluates everything itself
        const Run one = mpirun(1, kEvolve + QStringList{"--mpi"});
        QVERIFY2(one.code == 0, one.err.constData());
        compareRuns(one.json(), threaded);
    }

    void severalSeedsAndStagesWithSummary() {
        const QString csv = dir.filePath("summary.csv");
        const QStringList args = {"evolve", "--seeds",           "1,3", "--stages",
                                  "5-6",    "--max-evaluations", "30",  "--time",
                                  "0.4",    "--max-population",  "8",   "--summary",
                                  csv,      "--summary-step",    "10",  "--json"};
        const Run m = mpirun(3, args + QStringList{"--mpi"});
        QVERIFY2(m.code == 0, m.err.constData());
        const QJsonArray runs = m.json().value("runs").toArray();
        QCOMPARE(runs.size(), 4);
        QStringList order;
        qint64 last = 0;
        for (const auto& r : runs) {
            const QJsonObject o = r.toObject();
            order << o.value("stage").toString() + "/" +
                         QString::number(o.value("seed").toInteger());
            // the summary's x: new evaluations (the cache's answers are no work)
            last = std::max<qint64>(last, o.value("evaluations_used").toInteger());
        }
        QCOMPARE(order, (QStringList{"5/1", "5/3", "6/1", "6/3"}));
        // the same runs on threads, one after the other
        const Run t = cli(args + QStringList{"--threads", "2"});
        QCOMPARE(t.code, 0);
        const QJsonArray truns = t.json().value("runs").toArray();
        QCOMPARE(truns.size(), 4);
        for (int i = 0; i < 4; ++i)
            compareRuns(runs[i].toObject(), truns[i].toObject());

        // Summary: per stage one row per 10 evaluations up to the first at or past the last
        // run's end (an initial population of Mp 8 is below 10: every run counts from row 1).
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(f.readAll()).trimmed().split('\n');
        QCOMPARE(lines[0], QString("stage,evaluations,runs,mean_best_fitness,sd_best_fitness,"
                                   "min_best_fitness,max_best_fitness,mean_best_speed_mps"));
        const qint64 perStage = (last + 9) / 10;
        QCOMPARE(lines.size(), 1 + 2 * perStage);
        for (int s = 0; s < 2; ++s) {
            for (qint64 i = 0; i < perStage; ++i) {
                const QStringList c = lines[static_cast<int>(1 + s * perStage + i)].split(',');
                QCOMPARE(c.size(), 8);
                QCOMPARE(c[0], QString(s == 0 ? "5" : "6"));
                QCOMPARE(c[1].toLongLong(), 10 * (i + 1));
                QCOMPARE(c[2], QString("2"));
                QVERIFY(c[5].toDouble() <= c[3].toDouble() + 1e-12);
                QVERIFY(c[3].toDouble() <= c[6].toDouble() + 1e-12);
            }
            // the last row holds each run's final best
            const QStringList c = lines[static_cast<int>((s + 1) * perStage)].split(',');
            const double a = runs[2 * s].toObject().value("best_fitness").toDouble();
            const double b = runs[2 * s + 1].toObject().value("best_fitness").toDouble();
            QVERIFY(qAbs(c[3].toDouble() - (a + b) / 2) < 1e-6 * (1 + qAbs(a)));
            QVERIFY(qAbs(c[5].toDouble() - std::min(a, b)) < 1e-6 * (1 + qAbs(a)));
        }
    }

    void diagnoseOverRanksMatchesThreads() {
        // A small data set: the synthesized standard set cut to one stand experiment, one
        // gait and one verification gait; a stand candidate and a floor candidate judged on
        // every channel, so that both measures travel to the ranks and back.
        const QString data = dir.filePath("small-set");
        const QString truth = dir.filePath("truth.json");
        QFile t(truth);
        QVERIFY(t.open(QIODevice::WriteOnly));
        t.write(R"({"format":"gaitstudio-model","version":1,)"
                R"("effects":{"payload":{"mass_kg":0.4,"y_m":0.05}}})");
        t.close();
        const Run synth = cli({"synthesize", "--model", truth, "--out", data, "--seed", "3"});
        QVERIFY2(synth.code == 0, synth.err.constData());
        QFile manifest(data + "/dataset.json");
        QVERIFY(manifest.open(QIODevice::ReadOnly));
        QJsonObject doc = QJsonDocument::fromJson(manifest.readAll()).object();
        manifest.close();
        QJsonArray kept;
        for (const auto& e : doc.value("experiments").toArray())
            if (QStringList{"exp1", "exp5", "ver1"}.contains(e.toObject().value("id").toString()))
                kept.append(e);
        doc.insert("experiments", kept);
        QVERIFY(manifest.open(QIODevice::WriteOnly | QIODevice::Truncate));
        manifest.write(QJsonDocument(doc).toJson());
        manifest.close();

        const QStringList args = {"diagnose",   data,  "--candidates", "latency,payload",
                                  "--channels", "all", "--json"};
        const Run threads = cli(args + QStringList{"--threads", "2"});
        QVERIFY2(threads.code == 0, threads.err.constData());
        const Run ranks = mpirun(3, args + QStringList{"--mpi"});
        QVERIFY2(ranks.code == 0, ranks.err.constData());
        QJsonObject a = threads.json(), b = ranks.json();
        QCOMPARE(a.value("verdict").toString(), b.value("verdict").toString());
        const QJsonArray ra = a.value("ranking").toArray(), rb = b.value("ranking").toArray();
        QCOMPARE(ra.size(), 2);
        QCOMPARE(rb.size(), 2);
        for (int i = 0; i < 2; ++i) {
            QJsonObject x = ra[i].toObject(), y = rb[i].toObject();
            x.remove("wall_s");
            y.remove("wall_s");
            QCOMPARE(x, y);
        }
        QStringList measures;
        for (const auto& c : ra)
            measures << c.toObject().value("effect").toString() + ":" +
                            c.toObject().value("measure").toString();
        measures.sort();
        QCOMPARE(measures, (QStringList{"latency:scored", "payload:all_channels"}));
    }

    void silentRankIsReplaced() {
        // rank 2 answers 3 evaluations, then none: rank 0 notices, re-issues, finishes
        const Run m = mpirun(
            3, kEvolve + QStringList{"--mpi", "--mpi-timeout", "3"},
            {"GS_MPI_TEST_KILL_RANK=2", "GS_MPI_TEST_KILL_AFTER=3", "GS_MPI_TEST_KILL_MODE=hang"});
        QVERIFY2(m.code == 0, m.err.constData());
        QVERIFY2(m.err.contains("rank 2 stopped answering"), m.err.constData());
        QVERIFY2(m.err.contains("re-issued"), m.err.constData());
        compareRuns(m.json(), threaded);
    }

    void killedRankWithRecovery() {
        // mpirun --enable-recovery keeps the job alive when rank 2 dies
        const Run m =
            mpirun(3, kEvolve + QStringList{"--mpi", "--mpi-timeout", "3"},
                   {"GS_MPI_TEST_KILL_RANK=2", "GS_MPI_TEST_KILL_AFTER=3"}, {"--enable-recovery"});
        QVERIFY2(m.code == 0, m.err.constData());
        QVERIFY2(m.err.contains("rank 2 stopped answering"), m.err.constData());
        QVERIFY2(m.err.contains("its 1 evaluation re-issued"), m.err.constData());
        compareRuns(m.json(), threaded);
    }

    void killedRankWithoutRecoveryCheckpoints() {
        // plain mpirun aborts the job when rank 2 dies: rank 0 writes the checkpoint of the
        // last complete batch, and resuming it (here on threads) ends where the threaded run does
        const QString ckpt = dir.filePath("killed.ckpt");
        const Run m = mpirun(3, kEvolve + QStringList{"--mpi", "--checkpoint", ckpt},
                             {"GS_MPI_TEST_KILL_RANK=2", "GS_MPI_TEST_KILL_AFTER=5"});
        QVERIFY(m.code != 0);
        QVERIFY2(m.err.contains("checkpoint of the last complete batch written to"),
                 m.err.constData());
        QVERIFY(QFile::exists(ckpt));
        const Run resumed = cli(kEvolve + QStringList{"--threads", "2", "--checkpoint", ckpt});
        QVERIFY2(resumed.code == 0, resumed.err.constData());
        compareRuns(resumed.json(), threaded);
    }
};

QTEST_GUILESS_MAIN(TestMpi)
#include "test_mpi.moc"
