// Measurement data sets: the two examples, a save/load round trip and saving. The baseline
// example exists only in ../shared: its functions run as test_dataset_shared.
#include "common/atomic_file.h"
#include "common/json_util.h"
#include "dataset_test_support.h"

#include <algorithm>
#include <limits>

using namespace gs::ident;
using namespace gs::dataset_test;

class TestDataset : public QObject {
    Q_OBJECT

private slots:
    // --- the shared examples -------------------------------------------------------------
    void loadsBaselineExample() {
        const Dataset ds = loadDataset(kBaseline);
        QCOMPARE(ds.format, std::string("gait-measurements"));
        QCOMPARE(ds.version, 1);
        QCOMPARE(ds.robot, std::string("ragno-v1"));
        QCOMPARE(ds.experiments.size(), size_t(25));
        QVERIFY2(ds.warnings.empty(), ds.warnings.empty() ? "" : ds.warnings.front().c_str());

        const Experiment* exp1 = ds.find("exp1");
        QVERIFY(exp1);
        QCOMPARE(exp1->setup, Setup::Stand);
        QCOMPARE(exp1->score, Score::Trajectory);
        QCOMPARE(exp1->weight, 1.0);
        QCOMPARE(exp1->channels, (std::vector<std::string>{"foot1_x", "foot1_y", "foot1_z"}));
        QVERIFY(!exp1->incomplete);
        const ExperimentTable& t = exp1->table;
        QCOMPARE(t.rows(), size_t(201));
        QCOMPARE(t.columns.size(), size_t(1 + 18 + 18 + 3));
        QCOMPARE(t.columns.front(), std::string("t"));
        QCOMPARE(t.columns.back(), std::string("foot1_z"));
        QCOMPARE(t.column("foot1_x")[0], 0.17043);
        QCOMPARE(t.column("foot1_y")[0], 0.09034);
        QCOMPARE(t.column("foot1_z")[0], -0.04514);
        QCOMPARE(t.column("q1_1")[0], -0.026);
        QCOMPARE(t.t_s[0], 0.0);
        QCOMPARE(t.t_s[200], 2.0);
        QCOMPARE(t.refs_deg[49][0], 0.0);   // t = 0.49
        QCOMPARE(t.refs_deg[50][0], -45.0); // t = 0.50: the step, ref1_1 at index 0
        QVERIFY(t.has("q6_3"));
        QVERIFY(!t.has("trunk_x"));
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, t.column("trunk_x"));

        const Experiment* exp5 = ds.find("exp5");
        QVERIFY(exp5);
        QCOMPARE(exp5->setup, Setup::Floor);
        QCOMPARE(exp5->score, Score::EndPosition);
        QCOMPARE(exp5->weight, 6.0);
        QCOMPARE(exp5->table.rows(), size_t(321));
        QVERIFY(exp5->table.has("gyro_z"));
        QCOMPARE(ds.find("exp4")->setup, Setup::Floor);
        QCOMPARE(ds.find("exp4")->score, Score::Trajectory);
        QCOMPARE(ds.find("ver1")->weight, 0.0);
        QCOMPARE(ds.find("leg6_j3")->channels.front(), std::string("foot6_x"));
        QVERIFY(!ds.find("nope"));

        int stand = 0, floor = 0;
        double weights = 0;
        for (const auto& e : ds.experiments) {
            (e.setup == Setup::Stand ? stand : floor)++;
            weights += e.weight;
        }
        QCOMPARE(stand, 18);
        QCOMPARE(floor, 7);
        QCOMPARE(weights, 3 * 1 + 1 + 4 * 6 + 15 * 1.0);
    }

    void loadsBacklashExample() {
        const Dataset ds = loadDataset(kBacklash);
        QCOMPARE(ds.experiments.size(), size_t(25));
        QVERIFY(ds.warnings.empty());
        const ExperimentTable& t = ds.find("exp1")->table;
        QCOMPARE(t.column("foot1_x")[0], 0.16578);
        QCOMPARE(t.column("q1_2")[0], -1.967);
        QCOMPARE(ds.find("exp8")->weight, 6.0);
        QCOMPARE(ds.find("ver2")->table.rows(), size_t(401));
    }

    void acceptsPathToDatasetJson() {
        const Dataset ds = loadDataset(kBacklash + "/dataset.json");
        QCOMPARE(ds.experiments.size(), size_t(25));
        QCOMPARE(ds.find("exp3")->table.rows(), size_t(201));
    }

    void roundTripBaseline() {
        const Dataset a = loadDataset(kBaseline);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::string out = dir.path().toStdString() + "/copy";
        saveDataset(a, out);
        const Dataset b = loadDataset(out);
        QVERIFY(b.warnings.empty());
        QCOMPARE(b.robot, a.robot);
        QCOMPARE(b.description, a.description);
        QCOMPARE(b.experiments.size(), a.experiments.size());
        for (size_t i = 0; i < a.experiments.size(); ++i) {
            const Experiment& x = a.experiments[i];
            const Experiment& y = b.experiments[i];
            QCOMPARE(y.id, x.id);
            QCOMPARE(y.title, x.title);
            QCOMPARE(y.file, x.file);
            QCOMPARE(y.setup, x.setup);
            QCOMPARE(y.score, x.score);
            QCOMPARE(y.channels, x.channels);
            QCOMPARE(y.weight, x.weight);
            QCOMPARE(y.incomplete, x.incomplete);
            QCOMPARE(y.table.columns, x.table.columns); // the examples use canonical order
            QCOMPARE(y.table.t_s, x.table.t_s);
            QVERIFY(y.table.refs_deg == x.table.refs_deg);
            QCOMPARE(y.table.measured.size(), x.table.measured.size());
            for (const auto& [name, values] : x.table.measured) {
                const auto& other = y.table.column(name);
                QCOMPARE(other.size(), values.size());
                for (size_t r = 0; r < values.size(); ++r)
                    QVERIFY2(sameValue(other[r], values[r]), (x.id + " " + name).c_str());
            }
        }
        // The examples are already in canonical column order and shortest number form: the
        // saved files hold the same rows, byte for byte (only the comment lines differ).
        for (const char* file : {"exp1.csv", "exp5.csv", "ver2.csv"})
            QCOMPARE(withoutComments(gs::readWholeFile(out + "/" + file)),
                     withoutComments(gs::readWholeFile(kBaseline + "/" + file)));
        // Saving the copy again gives the same bytes (stable output).
        const std::string out2 = dir.path().toStdString() + "/copy2";
        saveDataset(b, out2);
        QCOMPARE(gs::readWholeFile(out + "/exp5.csv"), gs::readWholeFile(out2 + "/exp5.csv"));
        QCOMPARE(gs::readWholeFile(out + "/dataset.json"),
                 gs::readWholeFile(out2 + "/dataset.json"));
    }

    void savesNaNAsEmptyAndReadsBack() {
        Dataset ds;
        ds.robot = "ragno-v1";
        Experiment x;
        x.id = "e";
        x.file = "e.csv";
        x.channels = {"trunk_x"};
        x.table.t_s = {0, 0.1, 0.2};
        x.table.refs_deg.assign(3, gs::robot::JointArray{});
        x.table.refs_deg[1][17] = 12.5;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        x.table.measured["trunk_x"] = {0.001, nan, 0.1 + 0.2}; // 0.30000000000000004 exactly
        x.table.measured["q1_1"] = {1, 2, 3};
        ds.experiments.push_back(x);
        QTemporaryDir dir;
        saveDataset(ds, dir.path().toStdString());
        const std::string text = gs::readWholeFile(dir.path().toStdString() + "/e.csv");
        QVERIFY(text.find(refHeader() + ",q1_1,trunk_x\n") != std::string::npos); // canonical
        std::string expectedRow = "\n0.1";
        for (int j = 0; j < 17; ++j)
            expectedRow += ",0";
        expectedRow += ",12.5,2,\n"; // ref6_3 = 12.5, q1_1 = 2, trunk_x empty (NaN)
        QVERIFY2(text.find(expectedRow) != std::string::npos, text.c_str());
        const Dataset back = loadDataset(dir.path().toStdString());
        const auto& col = back.find("e")->table.column("trunk_x");
        QCOMPARE(col[0], 0.001);
        QVERIFY(std::isnan(col[1]));
        QCOMPARE(col[2], 0.1 + 0.2);
        QCOMPARE(back.find("e")->table.refs_deg[1][17], 12.5);
    }

    void saveRejectsInconsistentData() {
        QTemporaryDir dir;
        Dataset ds;
        Experiment x;
        x.id = "e";
        x.file = "e.csv";
        x.table.t_s = {0, 0.1};
        x.table.refs_deg.assign(1, gs::robot::JointArray{});
        ds.experiments.push_back(x);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, saveDataset(ds, dir.path().toStdString()));
        ds.experiments[0].table.refs_deg.assign(2, gs::robot::JointArray{});
        ds.experiments[0].table.t_s = {0.1, 0.1};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, saveDataset(ds, dir.path().toStdString()));
        ds.experiments[0].table.t_s = {0, 0.1};
        ds.experiments[0].channels = {"foot1_x"};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, saveDataset(ds, dir.path().toStdString()));
        ds.experiments[0].channels = {};
        ds.experiments[0].file = "../outside.csv";
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, saveDataset(ds, dir.path().toStdString()));
        QVERIFY(!QFile::exists(dir.path() + "/dataset.json"));
    }

    void knownChannels() {
        QCOMPARE(knownMeasuredChannels().size(), size_t(18 + 18 + 11 + 5));
        QCOMPARE(knownMeasuredChannels().front(), std::string("q1_1"));
        QCOMPARE(knownMeasuredChannels()[46], std::string("gyro_z"));
        QCOMPARE(knownMeasuredChannels().back(), std::string("servo_temp")); // bench setup
        for (const char* ok : {"q6_3", "foot4_z", "trunk_yaw", "acc_y", "gyro_x", "trunk_z"})
            QVERIFY2(isKnownMeasuredColumn(ok), ok);
        for (const char* no : {"t", "ref1_1", "q7_1", "q1_4", "foot1_w", "acc_z", "Foot1_x", ""})
            QVERIFY2(!isKnownMeasuredColumn(no), no);
        QCOMPARE(refColumnName(0), std::string("ref1_1"));
        QCOMPARE(refColumnName(5), std::string("ref2_3"));
        QCOMPARE(refColumnName(17), std::string("ref6_3"));
        QCOMPARE(setupName(Setup::Floor), std::string("floor"));
        QCOMPARE(scoreName(Score::EndPosition), std::string("end_position"));
        QVERIFY(!parseSetup("Stand"));
        QCOMPARE(setupName(Setup::Bench), std::string("bench"));
        QCOMPARE(parseSetup("bench"), std::optional<Setup>(Setup::Bench));
    }
};

QTEST_APPLESS_MAIN(TestDataset)
#include "test_dataset.moc"
