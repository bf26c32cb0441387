// gaitstudio-cli as a user runs it: JSON output, and bad input answered with a one-line
// message naming the file, key and value, exit code 2, never a crash.
#include "../common/cli_run.h"
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>

namespace {

using clitest::Run;

using clitest::cli;
using clitest::write;

const char* kHistoryHeader = "iteration,evaluations,best,mean,population,best_speed_mps\n";

QStringList csvLines(const QString& path) {
    QFile f(path);
    f.open(QIODevice::ReadOnly);
    return QString::fromUtf8(f.readAll()).trimmed().split('\n');
}

const char* kGoodGait = R"({"format":"gaitstudio-gait","version":1,"name":"t","encoding":"discrete",
 "control_period_s":0.1,"steps":16,"rules":{"periodic":true,"cycle_length":2,"contralateral":false,"ipsilateral":false},
 "legs":[[1,4],[4,1],[1,4],[4,1],[1,4],[4,1]]})";

} // namespace

class TestCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

    void expectBadInput(const QStringList& args, const QStringList& mustName) {
        clitest::expectBadInput(args, mustName);
    }

private slots:
    void simulateJson() {
        const Run r = cli({"simulate", write(dir, "good.json", kGoodGait), "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        for (const char* key :
             {"distance_m", "speed_mps", "fell", "min_support_legs", "max_torque_nm", "feasible"})
            QVERIFY2(o.contains(key), key);
        QVERIFY(o["speed_mps"].toDouble() > 0.05);
    }

    /// With --json a script reads the error as a JSON object on stderr, with the exit code.
    void jsonErrorsAreAnObjectOnStderr() {
        const Run r = cli({"simulate", dir.filePath("missing.json"), "--json"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.out.isEmpty(), r.out.constData());
        QJsonParseError parse;
        const QJsonObject o = QJsonDocument::fromJson(r.err, &parse).object();
        QVERIFY2(parse.error == QJsonParseError::NoError, r.err.constData());
        QVERIFY2(o["error"].toString().contains("missing.json"), r.err.constData());
        QVERIFY2(o["file"].toString().endsWith("missing.json"), r.err.constData());
        for (const char* key : {"key", "value"})
            QVERIFY2(o.contains(key), key);
        QCOMPARE(o["exit_code"].toInt(), 2);

        // A bad value names its key and value.
        QByteArray g = kGoodGait;
        g.replace("[4,1],[1,4],[4,1]]", "[4,1],[1,7],[4,1]]");
        const Run bad = cli({"simulate", write(dir, "state7j.json", g), "--json"});
        QCOMPARE(bad.code, 2);
        const QJsonObject b = QJsonDocument::fromJson(bad.err).object();
        QVERIFY2(b["key"].toString().contains("legs[4]"), bad.err.constData());
        QCOMPARE(b["value"].toString(), QString("7"));

        // An unknown option: still an object, exit code 2; without --json the usual line.
        const Run opt = cli({"simulate", "x.json", "--json", "--no-such-option"});
        QCOMPARE(opt.code, 2);
        QVERIFY2(QJsonDocument::fromJson(opt.err).object().contains("error"), opt.err.constData());
        const Run plain = cli({"simulate", dir.filePath("missing.json")});
        QCOMPARE(plain.code, 2);
        QVERIFY2(plain.err.startsWith("error: "), plain.err.constData());
    }

    /// The completion script and the subcommand list come from the CLI11 definition.
    void shellCompletionFromTheOptionList() {
        const Run list = cli({"--list-subcommands"});
        QCOMPARE(list.code, 0);
        QVERIFY2(list.out.contains("diagnose\t"), list.out.constData());
        QVERIFY2(list.out.contains("robot info\t"), list.out.constData());
        const Run bash = cli({"--bash-completion"});
        QCOMPARE(bash.code, 0);
        QVERIFY(bash.out.contains("complete -o filenames -F _gaitstudio_cli gaitstudio-cli"));
        QVERIFY(bash.out.contains("--channels"));
        QVERIFY(bash.out.contains("\"diagnose\")"));
    }

    void malformedGaitFile() {
        const QString f = write(dir, "broken.json", "{ \"format\": \"gaitstudio-gait\", ");
        expectBadInput({"simulate", f}, {"broken.json"});
    }

    void outOfRangeState() {
        QByteArray g = kGoodGait;
        g.replace("[4,1],[1,4],[4,1]]", "[4,1],[1,7],[4,1]]");
        const QString f = write(dir, "state7.json", g);
        expectBadInput({"simulate", f}, {"state7.json", "legs[4]", "7"});
    }

    void negativeTime() {
        expectBadInput({"simulate", write(dir, "good.json", kGoodGait), "--time", "-2"},
                       {"--time", "-2"});
    }

    void brokenRobotInModel() {
        const QString m = write(
            dir, "model.json",
            R"({"format":"gaitstudio-model","version":1,"robot":{"format":"gaitstudio-robot","version":1,"id":"x",
            "trunk":{"size_m":[0.12,0.22,0.05],"mass_kg":1.0},"legs":[]}})");
        expectBadInput({"simulate", write(dir, "good.json", kGoodGait), "--model", m},
                       {"model.json", "legs"});
    }

    void unreachableIkTarget() {
        // a robot whose leg states cannot be reached: a step length far beyond the leg
        QFile robot(GS_SOURCE_DIR "/resources/robots/ragno-v1.json");
        robot.open(QIODevice::ReadOnly);
        QByteArray text = robot.readAll();
        text.replace("\"step_length_m\": 0.050", "\"step_length_m\": 0.500");
        const QString r = write(dir, "far-robot.json", text);
        const QString m =
            write(dir, "far-model.json",
                  "{\"format\":\"gaitstudio-model\",\"version\":1,\"robot\":\"far-robot.json\"}");
        expectBadInput({"simulate", write(dir, "good.json", kGoodGait), "--model", m},
                       {"leg", "reach"});
    }

    void engineOption() {
        const QString g = write(dir, "good.json", kGoodGait);
        expectBadInput({"simulate", g, "--engine", "bullet"}, {"--engine", "bullet"});
        const QString truth =
            write(dir, "truth.json", R"({"format":"gaitstudio-model","version":1})");
        expectBadInput(
            {"synthesize", "--model", truth, "--out", dir.filePath("syn"), "--engine", "bullet"},
            {"--engine", "bullet"});
        const Run r = cli({"simulate", g, "--engine", "mujoco", "--json"});
        if (r.code == 0) { // built with MuJoCo: the output names the engine
            const QJsonObject o = QJsonDocument::fromJson(r.out).object();
            QCOMPARE(o["engine"].toString(), QString("mujoco"));
            QVERIFY(o["speed_mps"].isDouble());
            // a candidate the engine cannot express is refused before any fit, by name
            expectBadInput({"diagnose", GS_SOURCE_DIR "/resources/examples/backlash-example",
                            "--engine", "mujoco", "--candidates", "latency,backlash"},
                           {"candidates", "backlash", "mujoco"});
        } else { // without it: a clear message
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains("libmujoco-dev"), qPrintable(r.err));
        }
    }

    /// bench times each engine against its plain loop in one run; the figures are rates and
    /// ratios of the same run (what they must reach is measured idle, README).
    void benchPrintsBothEnginesAgainstTheirLoops() {
        const Run r = cli({"bench", "--evaluations", "2", "--threads", "2", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["evaluations"].toInt(), 2);
        QCOMPARE(o["threads"].toInt(), 2);
        for (const char* key : {"evaluations_per_s_1t", "evaluations_per_s_all",
                                "reference_evaluations_per_s", "cost_vs_reference"})
            QVERIFY2(o[key].toDouble() > 0, key);
        // the same robot, servo law and gait as the plain loop: the same walk
        QVERIFY(std::abs(o["reference_distance_m"].toDouble() -
                         o["speed_mps_exact"].toDouble() * 1.6) < 0.01);
        if (!o.contains("mujoco_evaluations_per_s_1t"))
            return; // built without MuJoCo
        QCOMPARE(o["mujoco_evaluations"].toInt(), 12);
        QVERIFY(o["mujoco_cost_vs_reference"].toDouble() > 0);
        QVERIFY(o["ode_cost_vs_mujoco"].toDouble() > 1); // MuJoCo is the cheaper engine
        const double ratio = o["speed_ratio_mujoco_vs_ode"].toDouble();
        QVERIFY2(ratio > 0.9 && ratio < 1.1, qPrintable(QString::number(ratio)));
    }

    void missingDataSet() { expectBadInput({"compare", dir.filePath("nope")}, {"nope"}); }

    void malformedMeasurement() {
        QDir(dir.path()).mkpath("ds");
        write(dir, "ds/dataset.json",
              R"({"format":"gait-measurements","version":1,"robot":"ragno-v1","experiments":[
                {"id":"e","file":"e.csv","setup":"stand","score":"trajectory","channels":["foot1_x"],"weight":1}]})");
        QByteArray csv = "t";
        for (int l = 1; l <= 6; ++l)
            for (int j = 1; j <= 3; ++j)
                csv += ",ref" + QByteArray::number(l) + "_" + QByteArray::number(j);
        csv += ",foot1_x\n0" + QByteArray(",0").repeated(18) + ",0.17\n0.01" +
               QByteArray(",0").repeated(18) + ",0.1x7\n";
        write(dir, "ds/e.csv", csv);
        expectBadInput({"compare", dir.filePath("ds")}, {"e.csv", "line 3", "foot1_x", "0.1x7"});
    }

    void diagnoseOutNeedsTheLoopOnRagnoData() {
        expectBadInput({"diagnose", GS_SOURCE_DIR "/resources/examples/backlash-example", "--out",
                        dir.filePath("final.json")},
                       {"--out", "--loop"});
        expectBadInput({"diagnose", GS_SOURCE_DIR "/resources/examples/backlash-example", "--loop",
                        "--max-steps", "0"},
                       {"--max-steps"});
        QVERIFY(!QFile::exists(dir.filePath("final.json")));
    }

    void unknownStage() { expectBadInput({"evolve", "--stage", "9"}, {"9"}); }

    void unknownFitness() {
        expectBadInput({"evolve", "--stage", "6", "--fitness", "fast"}, {"--fitness", "fast"});
    }

    void evolveOnAnIdentifiedModel() {
        // section 7: `evolve --stage 6 --model identified.json`
        const QString m = write(dir, "identified.json",
                                R"({"format":"gaitstudio-model","version":1,"name":"identified",
                                    "base":{"k":9.5,"omega_max":4.5}})");
        const Run r = cli({"evolve", "--stage", "6", "--model", m, "--max-population", "8",
                           "--max-evaluations", "12", "--time", "0.4", "--threads", "1", "--json"});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["model"].toString(), QString("identified"));
        QCOMPARE(o["fitness_mode"].toString(), QString("paper"));
        QCOMPARE(o["patience"].toInt(), 1000);
        QVERIFY(o["evaluations_used"].toInt() >= 12);
        QCOMPARE(o["evaluations_used"].toInt(),
                 o["evaluations"].toInt() - o["cache_answers"].toInt());
        const double share = o["feasible_share"].toDouble(-1);
        QVERIFY(share >= 0 && share <= 1);
    }

    void coachHandsTheBestGaitsOn() {
        const QStringList base = {"evolve", "--stages",
                                  "3-4",    "--seeds",
                                  "2",      "--max-population",
                                  "8",      "--max-evaluations",
                                  "10",     "--time",
                                  "0.4",    "--threads",
                                  "1",      "--json"};
        const Run on = cli(base);
        QVERIFY2(on.code == 0, on.err.constData());
        const QJsonArray runs = QJsonDocument::fromJson(on.out).object()["runs"].toArray();
        QCOMPARE(runs.size(), 2);
        QVERIFY(runs[0].toObject()["coach_from_stage"].isNull());
        QCOMPARE(runs[1].toObject()["coach_from_stage"].toString(), QString("3"));
        QVERIFY(runs[1].toObject()["seed_gaits"].toInt() >= 1);
        const Run off = cli(base + QStringList{"--no-coach"});
        QVERIFY2(off.code == 0, off.err.constData());
        const QJsonArray plain = QJsonDocument::fromJson(off.out).object()["runs"].toArray();
        QVERIFY(plain[1].toObject()["coach_from_stage"].isNull());
        QCOMPARE(plain[1].toObject()["seed_gaits"].toInt(), 0);
    }

    /// fig14 summarises history files written one CLI call per run, the stage from the name.
    void fig14SummaryFromHistoryFiles() {
        const QString a = write(dir, "h-stage2-seed1.csv",
                                QByteArray(kHistoryHeader) + "0,10,0.01,0,8,0.01\n"
                                                             "5,20,0.05,0.02,8,0.051\n"
                                                             "9,40,0.08,0.03,8,0.081\n");
        const QString b = write(dir, "h-stage2-seed2.csv",
                                QByteArray(kHistoryHeader) + "0,10,0.03,0,8,0.03\n"
                                                             "6,30,0.06,0.02,8,0.06\n");
        const QString c = write(dir, "h-stage4-seed1.csv",
                                QByteArray(kHistoryHeader) + "0,10,0.05,0,8,0.05\n"
                                                             "4,20,0.095,0.02,8,0.095\n");
        const QString out = dir.filePath("fig14.csv");
        // stage 4 first on the command line: the summary keeps the stages' order
        const Run r = cli({"fig14", c, a, b, "--out", out, "--step", "10", "--json"});
        QVERIFY2(r.code == 0, r.err.constData());
        const QStringList lines = csvLines(out);
        QCOMPARE(lines.value(0), QString("stage,evaluations,runs,mean_best_fitness,"
                                         "sd_best_fitness,min_best_fitness,max_best_fitness,"
                                         "mean_best_speed_mps"));
        QCOMPARE(
            lines.mid(1),
            (QStringList{"2,10,2,0.02,0.0141421356,0.01,0.03,0.02",
                         "2,20,2,0.04,0.0141421356,0.03,0.05,0.0405",
                         "2,30,2,0.055,0.00707106781,0.05,0.06,0.0555",
                         "2,40,2,0.07,0.0141421356,0.06,0.08,0.0705",
                         "4,10,1,0.05,0,0.05,0.05,0.05", "4,20,1,0.095,0,0.095,0.095,0.095",
                         "4,30,1,0.095,0,0.095,0.095,0.095", "4,40,1,0.095,0,0.095,0.095,0.095"}));
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["rows"].toInt(), 8);
        const QJsonArray stages = o["stages"].toArray();
        QCOMPARE(stages.size(), 2);
        const QJsonObject two = stages[0].toObject();
        QCOMPARE(two["stage"].toString(), QString("2"));
        QCOMPARE(two["runs"].toInt(), 2);
        QCOMPARE(two["final_best_mean"].toDouble(), 0.07);
        QVERIFY(std::abs(two["final_best_sd"].toDouble() - 0.0141421356) < 1e-9);
        QCOMPARE(two["evaluations_to_90pct_mean"].toDouble(), 35.0); // at 40 and at 30
        QCOMPARE(two["paper_speed_mps"].toDouble(), 0.073);
        QCOMPARE(stages[1].toObject()["evaluations_to_90pct_mean"].toDouble(), 20.0);
        // --by-iteration: rows per iteration
        const Run it = cli({"fig14", a, b, "--out", out, "--step", "5", "--by-iteration"});
        QVERIFY2(it.code == 0, it.err.constData());
        QVERIFY2(it.out.contains("stage 2: 2 runs"), it.out.constData());
        QCOMPARE(csvLines(out).value(1), QString("2,5,2,0.04,0.0141421356,0.03,0.05,0.0405"));
        QVERIFY(csvLines(out).value(0).startsWith("stage,iteration,runs"));
    }

    void fig14RefusesMalformedHistoryAndUnparsableName() {
        const QString out = dir.filePath("never.csv");
        const QString good =
            write(dir, "g-stage6-seed1.csv", QByteArray(kHistoryHeader) + "0,10,0.05,0,8,0.05\n");
        const QString bad = write(dir, "b-stage6-seed2.csv",
                                  QByteArray(kHistoryHeader) + "0,10,0.05,0,8,0.05\n"
                                                               "3,14,0.0x6,0,8,0.06\n");
        expectBadInput({"fig14", good, bad, "--out", out},
                       {"b-stage6-seed2.csv", "line 3", "best", "0.0x6"});
        const QString noStage =
            write(dir, "history-seed3.csv", QByteArray(kHistoryHeader) + "0,10,0.05,0,8,0.05\n");
        expectBadInput({"fig14", good, noStage, "--out", out},
                       {"history-seed3.csv", "stageS-seedN", "--stage"});
        const QString stage9 = write(dir, "h-stage9-seed1.csv", kHistoryHeader);
        expectBadInput({"fig14", stage9, "--out", out}, {"h-stage9-seed1.csv", "stage"});
        expectBadInput({"fig14", good, "--out", out, "--stage", "9"}, {"--stage", "9"});
        expectBadInput({"fig14", good, good, "--out", out}, {"g-stage6-seed1.csv", "twice"});
        QVERIFY(!QFile::exists(out));
        // --stage names the stage of files whose names do not
        const Run forced = cli({"fig14", noStage, "--out", out, "--stage", "6c", "--json"});
        QVERIFY2(forced.code == 0, forced.err.constData());
        QCOMPARE(csvLines(out).value(1).section(',', 0, 0), QString("6c"));
    }

    /// The runs of one evolve call, summarised again from their history files: the summary
    /// evolve --summary writes (to the 9 digits the history files keep).
    void fig14MatchesEvolveSummary() {
        const QString h = dir.filePath("campaign/h.csv"), s = dir.filePath("campaign/s.csv");
        QDir(dir.path()).mkpath("campaign");
        const Run e = cli({"evolve", "--stages", "3-4", "--seeds", "1-2", "--max-population", "8",
                           "--max-evaluations", "20", "--time", "0.4", "--threads", "1",
                           "--history", h, "--summary", s, "--summary-step", "5"});
        QVERIFY2(e.code == 0, e.err.constData());
        const QStringList files = QDir(dir.filePath("campaign")).entryList({"h-stage*"});
        QCOMPARE(files.size(), 4);
        QStringList args = {"fig14", "--out", dir.filePath("campaign/f.csv"), "--step", "5"};
        for (const QString& f : files)
            args << dir.filePath("campaign/" + f);
        const Run f = cli(args);
        QVERIFY2(f.code == 0, f.err.constData());
        const QStringList want = csvLines(s), got = csvLines(dir.filePath("campaign/f.csv"));
        QCOMPARE(got.size(), want.size());
        QCOMPARE(got[0], want[0]);
        for (int i = 1; i < want.size(); ++i) {
            const QStringList w = want[i].split(','), g = got[i].split(',');
            QCOMPARE(g.mid(0, 3), w.mid(0, 3)); // stage, evaluations, runs
            for (int c = 3; c < w.size(); ++c)
                QVERIFY2(std::abs(g[c].toDouble() - w[c].toDouble()) <=
                             1e-8 * std::max(1.0, std::abs(w[c].toDouble())),
                         qPrintable(got[i] + " vs " + want[i]));
        }
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
