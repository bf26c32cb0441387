// Measurement data sets: the two shared examples, a save/load round trip, every malformed
// case of shared/spec/measurement-format.md (each message must name the file, the line and
// column or the JSON key, and the value), and the live recorder.
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_util.h"
#include "ident/dataset.h"
#include "ident/dataset_recorder.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

using namespace gs::ident;

namespace QTest {
template <> char* toString(const std::string& s) {
    return qstrdup(s.c_str());
}
} // namespace QTest

namespace {

const std::string kBaseline = GS_SHARED_DIR "/data/baseline-example";
const std::string kBacklash = GS_SHARED_DIR "/data/backlash-example";

std::string refHeader() {
    std::string s = "t";
    for (int j = 0; j < 18; ++j)
        s += "," + refColumnName(j);
    return s;
}

std::string zeros18() {
    std::string s;
    for (int j = 0; j < 18; ++j)
        s += ",0";
    return s;
}

/// Header t, ref1_1..ref6_3, foot1_x, foot1_y, foot1_z.
const std::string kHeader = refHeader() + ",foot1_x,foot1_y,foot1_z";

std::string row(const std::string& t, const std::string& foot = "0.17,0.09,-0.0456") {
    return t + zeros18() + "," + foot;
}

std::string lines(const std::vector<std::string>& ls) {
    std::string s;
    for (const auto& l : ls)
        s += l + "\n";
    return s;
}

std::string experimentJson(const std::string& body) {
    return "{" + body + "}";
}

const std::string kGoodExperiment =
    R"("id": "exp1", "title": "step", "file": "exp1.csv", "setup": "stand",
       "score": "trajectory", "channels": ["foot1_x", "foot1_y", "foot1_z"], "weight": 1)";

std::string
datasetJson(const std::string& experiments,
            const std::string& head = R"("format": "gait-measurements", "version": 1)") {
    return "{" + head + R"(, "robot": "ragno-v1", "experiments": [)" + experiments + "]}";
}

/// A scratch data set folder with dataset.json and exp1.csv, both replaceable per test.
class Scratch {
public:
    Scratch() { QVERIFY(dir_.isValid()); }
    std::string folder() const { return dir_.path().toStdString(); }
    std::string path(const std::string& name) const { return folder() + "/" + name; }
    void write(const std::string& name, const std::string& text) const {
        std::ofstream out(path(name), std::ios::binary);
        out << text;
    }
    /// A valid one-experiment set; the tests then break one thing.
    void good(const std::string& csv = lines({"# exp1", kHeader, row("0"), row("0.01"),
                                              row("0.02")})) const {
        write("dataset.json", datasetJson(experimentJson(kGoodExperiment)));
        write("exp1.csv", csv);
    }
    void json(const std::string& text) const { write("dataset.json", text); }
    void csv(const std::string& text) const { write("exp1.csv", text); }

private:
    QTemporaryDir dir_;
};

/// Loading must throw gs::InputError whose message contains every fragment.
bool failsWith(const std::string& folder, const std::vector<std::string>& fragments,
               std::string* messageOut = nullptr) {
    try {
        loadDataset(folder);
    } catch (const gs::InputError& e) {
        const std::string message = e.what();
        if (messageOut)
            *messageOut = message;
        for (const auto& f : fragments) {
            if (message.find(f) == std::string::npos) {
                qWarning("message \"%s\" lacks \"%s\"", message.c_str(), f.c_str());
                return false;
            }
        }
        return true;
    } catch (const std::exception& e) {
        qWarning("unexpected exception type: %s", e.what());
        return false;
    }
    qWarning("no error thrown");
    return false;
}

#define EXPECT_LOAD_ERROR(folder, ...)                                                             \
    QVERIFY2(failsWith((folder), {__VA_ARGS__}), "wrong or missing InputError")

std::string withoutComments(const std::string& text) {
    std::string out;
    size_t pos = 0;
    while (pos < text.size()) {
        size_t nl = text.find('\n', pos);
        const std::string line = text.substr(pos, nl == std::string::npos ? nl : nl - pos + 1);
        if (line.empty() || line[0] != '#')
            out += line;
        pos = nl == std::string::npos ? text.size() : nl + 1;
    }
    return out;
}

bool sameValue(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || a == b;
}

} // namespace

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
        const Dataset ds = loadDataset(kBaseline + "/dataset.json");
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
        QCOMPARE(knownMeasuredChannels().size(), size_t(18 + 18 + 11));
        QCOMPARE(knownMeasuredChannels().front(), std::string("q1_1"));
        QCOMPARE(knownMeasuredChannels().back(), std::string("gyro_z"));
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
    }

    // --- dataset.json errors ---------------------------------------------------------------
    void badFormat() {
        Scratch s;
        s.good();
        s.json(datasetJson(experimentJson(kGoodExperiment),
                           R"("format": "gait-measurement", "version": 1)"));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "format", "\"gait-measurement\"");
    }

    void wrongVersion() {
        Scratch s;
        s.good();
        s.json(datasetJson(experimentJson(kGoodExperiment),
                           R"("format": "gait-measurements", "version": 2)"));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "version", "unsupported",
                          "(value 2)");
        s.json(datasetJson(experimentJson(kGoodExperiment),
                           R"("format": "gait-measurements", "version": "1")"));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "version", "\"1\"");
        s.json(datasetJson(experimentJson(kGoodExperiment), R"("format": "gait-measurements")"));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "version", "missing");
    }

    void missingRequiredKey_data() {
        QTest::addColumn<QString>("key");
        for (const char* key : {"id", "file", "setup", "score", "channels", "weight"})
            QTest::newRow(key) << QString(key);
    }
    void missingRequiredKey() {
        QFETCH(QString, key);
        Scratch s;
        s.good();
        nlohmann::json e = nlohmann::json::parse(experimentJson(kGoodExperiment));
        e.erase(key.toStdString());
        s.json(datasetJson(e.dump()));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"),
                          "experiments[0]." + key.toStdString() + ": missing required key");
    }

    void missingExperimentsKey() {
        Scratch s;
        s.good();
        s.json(R"({"format": "gait-measurements", "version": 1})");
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "experiments: missing required key");
    }

    void titleIsOptionalAndUnknownKeysIgnored() {
        Scratch s;
        s.good();
        s.json(R"({"format": "gait-measurements", "version": 1, "robot": "ragno-v1",
                   "operator": "me", "experiments": [{"id": "exp1", "file": "exp1.csv",
                   "setup": "floor", "score": "end_position", "channels": [], "weight": 0.5,
                   "temperature_c": 21}]})");
        const Dataset ds = loadDataset(s.folder());
        QCOMPARE(ds.experiments.size(), size_t(1));
        QCOMPARE(ds.experiments[0].title, std::string());
        QCOMPARE(ds.experiments[0].weight, 0.5);
        QCOMPARE(ds.experiments[0].setup, Setup::Floor);
        // end_position without trunk_x/trunk_y channels is allowed but worth a warning
        QCOMPARE(ds.warnings.size(), size_t(1));
        QVERIFY(ds.warnings[0].find("experiments[0].channels") != std::string::npos);
    }

    void badSetup() {
        Scratch s;
        s.good();
        std::string e = kGoodExperiment;
        e.replace(e.find("\"stand\""), 7, "\"table\"");
        s.json(datasetJson(experimentJson(e)));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "experiments[0].setup",
                          "(value \"table\")");
    }

    void badScore() {
        Scratch s;
        s.good();
        std::string e = kGoodExperiment;
        e.replace(e.find("\"trajectory\""), 12, "\"endposition\"");
        s.json(datasetJson(experimentJson(e)));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "experiments[0].score",
                          "(value \"endposition\")");
    }

    void badWeight() {
        Scratch s;
        s.good();
        std::string e = kGoodExperiment;
        e.replace(e.find("\"weight\": 1"), 11, "\"weight\": -2");
        s.json(datasetJson(experimentJson(e)));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "experiments[0].weight",
                          "(value -2)");
        e.replace(e.find("\"weight\": -2"), 12, "\"weight\": \"1\"");
        s.json(datasetJson(experimentJson(e)));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "experiments[0].weight",
                          "expected a number");
    }

    void duplicateId() {
        Scratch s;
        s.good();
        s.json(
            datasetJson(experimentJson(kGoodExperiment) + "," + experimentJson(kGoodExperiment)));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "experiments[1].id", "duplicate",
                          "\"exp1\"");
    }

    void missingCsvFile() {
        Scratch s;
        s.good();
        std::string e = kGoodExperiment;
        e.replace(e.find("\"exp1.csv\""), 10, "\"exp9.csv\"");
        s.json(datasetJson(experimentJson(e)));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "experiments[0].file",
                          s.path("exp9.csv"), "(value \"exp9.csv\")");
    }

    void channelNotInCsv() {
        Scratch s;
        s.good();
        std::string e = kGoodExperiment;
        e.replace(e.find("\"foot1_z\""), 9, "\"trunk_z\"");
        s.json(datasetJson(experimentJson(e)));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "experiments[0].channels[2]",
                          s.path("exp1.csv"), "(value \"trunk_z\")");
    }

    void channelNotAMeasuredName() {
        Scratch s;
        s.good();
        std::string e = kGoodExperiment;
        e.replace(e.find("\"foot1_z\""), 9, "\"foot1_w\"");
        s.json(datasetJson(experimentJson(e)));
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "experiments[0].channels[2]",
                          "not a measured column", "(value \"foot1_w\")");
    }

    void jsonSyntaxError() {
        Scratch s;
        s.good();
        s.json("{\n  \"format\": \"gait-measurements\",\n  \"version\": 1,\n  \"experiments\": [\n"
               "    {\"id\": \"exp1\" \"file\": \"exp1.csv\"}\n  ]\n}\n");
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "not valid JSON", "line 5");
    }

    void missingFolderOrJson() {
        Scratch s;
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "missing");
        EXPECT_LOAD_ERROR(s.path("nowhere"), s.path("nowhere"), "no such");
    }

    // --- CSV errors --------------------------------------------------------------------------
    void valueDoesNotParse_data() {
        QTest::addColumn<QString>("cell");
        QTest::addColumn<QString>("shown");
        QTest::addColumn<QString>("reason");
        QTest::newRow("decimal comma, quoted") << "\"0,0931\""
                                               << "0,0931"
                                               << "not a number";
        QTest::newRow("thousands space") << "1 234.5"
                                         << "1 234.5"
                                         << "not a number";
        QTest::newRow("thousands apostrophe") << "1'234.5"
                                              << "1'234.5"
                                              << "not a number";
        QTest::newRow("dangling exponent") << "1e"
                                           << "1e"
                                           << "not a number";
        QTest::newRow("two points") << "1.2.3"
                                    << "1.2.3"
                                    << "not a number";
        QTest::newRow("hex") << "0x10"
                             << "0x10"
                             << "not a number";
        QTest::newRow("word") << "abc"
                              << "abc"
                              << "not a number";
        QTest::newRow("unit suffix") << "0.09m"
                                     << "0.09m"
                                     << "not a number";
        QTest::newRow("nan") << "nan"
                             << "nan"
                             << "not a finite number";
        QTest::newRow("NaN") << "NaN"
                             << "NaN"
                             << "not a finite number";
        QTest::newRow("inf") << "-inf"
                             << "-inf"
                             << "not a finite number";
        QTest::newRow("overflow") << "1e999"
                                  << "1e999"
                                  << "not a finite number";
    }
    void valueDoesNotParse() {
        QFETCH(QString, cell);
        QFETCH(QString, shown);
        QFETCH(QString, reason);
        Scratch s;
        s.good(lines(
            {"# c", kHeader, row("0"), row("0.01", "0.17," + cell.toStdString() + ",-0.0456")}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 4, column foot1_y: " + reason.toStdString(),
                          "(value " + shown.toStdString() + ")");
    }

    void valueDoesNotParseInRef() {
        Scratch s;
        std::string bad = "0.01";
        for (int j = 0; j < 18; ++j)
            bad += j == 4 ? ",1,5" : ",0";
        s.good(lines({kHeader, row("0"), bad + ",0.17,0.09,-0.0456"}));
        // An unquoted decimal comma makes one cell too many.
        EXPECT_LOAD_ERROR(s.folder(), s.path("exp1.csv") + ": line 3, column 23: extra cell",
                          "decimal comma", "(value -0.0456)");
    }

    void acceptedNumberForms() {
        Scratch s;
        s.good(lines({kHeader, row("0", "+0.17,  1.5e-2 ,-4.56E-2"), row(".5", "5.,-0,1e0")}));
        const Dataset ds = loadDataset(s.folder());
        const ExperimentTable& t = ds.experiments[0].table;
        QCOMPARE(t.column("foot1_x")[0], 0.17);
        QCOMPARE(t.column("foot1_y")[0], 0.015);
        QCOMPARE(t.column("foot1_z")[0], -0.0456);
        QCOMPARE(t.t_s[1], 0.5);
        QCOMPARE(t.column("foot1_x")[1], 5.0);
        QCOMPARE(t.column("foot1_z")[1], 1.0);
    }

    void nonIncreasingT() {
        Scratch s;
        s.good(lines({kHeader, row("0"), row("0.02"), row("0.01")}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 4, column t:", "strictly increasing",
                          "line 3", "(value 0.01)");
    }

    void equalT() {
        Scratch s;
        s.good(lines({kHeader, row("0"), row("0.01"), row("0.010")}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 4, column t:", "strictly increasing",
                          "(value 0.010)");
    }

    void tooFewCells() {
        Scratch s;
        s.good(lines({kHeader, row("0"), row("0.01", "0.17,0.09")}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 3, column foot1_z:", "missing cell",
                          "21 cells", "has 22");
    }

    void tooManyCells() {
        Scratch s;
        s.good(lines({kHeader, row("0"), row("0.01", "0.17,0.09,-0.0456,7")}));
        EXPECT_LOAD_ERROR(s.folder(), s.path("exp1.csv") + ": line 3, column 23:", "extra cell",
                          "(value 7)");
    }

    void missingRefColumn() {
        Scratch s;
        std::string header = kHeader;
        header.erase(header.find(",ref4_2"), 7);
        std::string r0 = row("0");
        r0.erase(r0.find(",0"), 2);
        s.good(lines({"# one comment", header, r0}));
        EXPECT_LOAD_ERROR(
            s.folder(), s.path("exp1.csv") + ": line 2, column ref4_2:", "required column missing");
    }

    void missingTColumn() {
        Scratch s;
        std::string header = kHeader.substr(2); // drop "t,"
        std::string r0 = row("0").substr(2);
        s.good(lines({header, r0}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 1, column t:", "required column missing");
    }

    void emptyTCell() {
        Scratch s;
        s.good(lines({kHeader, row("0"), row("")}));
        EXPECT_LOAD_ERROR(s.folder(), s.path("exp1.csv") + ": line 3, column t:", "empty cell");
    }

    void emptyRefCell() {
        Scratch s;
        std::string bad = "0.01";
        for (int j = 0; j < 18; ++j)
            bad += j == 17 ? "," : ",0";
        s.good(lines({kHeader, row("0"), bad + ",0.17,0.09,-0.0456"}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 3, column ref6_3:", "empty cell");
    }

    void duplicateColumn() {
        Scratch s;
        s.good(lines({kHeader + ",foot1_x", row("0") + ",1"}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 1, column foot1_x:", "duplicate column",
                          "column 20");
    }

    void semicolonSeparatedFile() {
        Scratch s;
        std::string header = kHeader, r0 = row("0");
        std::replace(header.begin(), header.end(), ',', ';');
        std::replace(r0.begin(), r0.end(), ',', ';');
        s.good(lines({header, r0}));
        EXPECT_LOAD_ERROR(s.folder(), s.path("exp1.csv") + ": line 1:", "';'", "(value t;ref1_1");
    }

    void emptyCsvFile() {
        Scratch s;
        s.good("# nothing but a comment\n\n");
        EXPECT_LOAD_ERROR(s.folder(), s.path("exp1.csv"), "no header line");
    }

    // --- CSV tolerance -------------------------------------------------------------------------
    void commentsAndBlankLinesInTheMiddle() {
        Scratch s;
        s.good(lines({"# header comment", "", kHeader, row("0"), "# a note in the middle", "",
                      "   ", "  # indented comment", row("0.01"), row("0.02")}));
        const Dataset ds = loadDataset(s.folder());
        QCOMPARE(ds.experiments[0].table.rows(), size_t(3));
        QCOMPARE(ds.experiments[0].table.t_s[2], 0.02);
        // Line numbers stay the file's own: the bad row is physical line 11.
        s.good(
            lines({"# header comment", "", kHeader, row("0"), "# a note in the middle", "", "   ",
                   "  # indented comment", row("0.01"), row("0.02"), row("0.03", "0.17,x,0")}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 11, column foot1_y:", "(value x)");
    }

    void columnsInAnyOrder() {
        Scratch s;
        // t last, the refs reversed, a measured column first: the header decides.
        std::string header = "foot1_z";
        std::string r0 = "-0.0456", r1 = "-0.0457";
        for (int j = 17; j >= 0; --j) {
            header += "," + refColumnName(j);
            r0 += "," + std::to_string(j);
            r1 += ",0";
        }
        header += ",foot1_y,foot1_x,t";
        s.good(lines({header, r0 + ",0.09,0.17,0", r1 + ",0.091,0.171,0.5"}));
        const Dataset ds = loadDataset(s.folder());
        const ExperimentTable& t = ds.experiments[0].table;
        QCOMPARE(t.columns.front(), std::string("foot1_z"));
        QCOMPARE(t.columns.back(), std::string("t"));
        QCOMPARE(t.t_s[1], 0.5);
        QCOMPARE(t.refs_deg[0][17], 17.0);
        QCOMPARE(t.refs_deg[0][3], 3.0);
        QCOMPARE(t.column("foot1_x")[1], 0.171);
    }

    void emptyMeasuredCellIsNaN() {
        Scratch s;
        s.good(lines({kHeader, row("0", "0.17,0.09,-0.0456"), row("0.01", ",0.09,"),
                      row("0.02", "0.171,  ,-0.0457")}));
        const Dataset ds = loadDataset(s.folder());
        const ExperimentTable& t = ds.experiments[0].table;
        QCOMPARE(t.rows(), size_t(3));
        QCOMPARE(t.column("foot1_x")[0], 0.17);
        QVERIFY(std::isnan(t.column("foot1_x")[1]));
        QVERIFY(std::isnan(t.column("foot1_z")[1]));
        QVERIFY(std::isnan(t.column("foot1_y")[2]));
        QCOMPARE(t.column("foot1_x")[2], 0.171);
    }

    void bomCrlfAndQuotedHeaderTolerated() {
        Scratch s;
        std::string header = kHeader;
        header.replace(0, 1, "\"t\"");
        s.good("\xEF\xBB\xBF# exported\r\n" + header + "\r\n" + row("0") + "\r\n" + row("0.01") +
               "\r\n" + row("0.02")); // no final newline either
        const Dataset ds = loadDataset(s.folder());
        QCOMPARE(ds.experiments[0].table.rows(), size_t(3));
        QCOMPARE(ds.experiments[0].table.column("foot1_z")[2], -0.0456);
    }

    void unknownColumnIsAWarning() {
        Scratch s;
        s.good(lines(
            {kHeader + ",temperature,Foot1_x", row("0") + ",21.5,oops", row("0.01") + ",21.6,"}));
        const Dataset ds = loadDataset(s.folder());
        const ExperimentTable& t = ds.experiments[0].table;
        QCOMPARE(t.rows(), size_t(2));
        QVERIFY(!t.has("temperature"));
        QCOMPARE(t.columns.size(), size_t(22));
        QCOMPARE(ds.warnings.size(), size_t(2));
        QVERIFY(ds.warnings[0].find(s.path("exp1.csv") + ": line 1, column temperature") == 0);
        QVERIFY(ds.warnings[1].find("column Foot1_x") != std::string::npos);
    }

    // --- recorder -------------------------------------------------------------------------------
    void recorderDropKeepsRows() {
        QTemporaryDir dir;
        const std::string folder = dir.path().toStdString() + "/session";
        RecordingSpec spec;
        spec.folder = folder;
        spec.experiment.id = "live1";
        spec.experiment.title = "leg 1 coxa step, live";
        spec.experiment.file = "live1.csv";
        spec.experiment.channels = {"foot1_x"};
        spec.measuredColumns = {"foot1_x", "q1_1"}; // written in canonical order q1_1, foot1_x
        {
            ExperimentRecorder rec(spec);
            // Already loadable (and marked incomplete) before any row arrives.
            const Dataset early = loadDataset(folder);
            QVERIFY(early.find("live1")->incomplete);
            QCOMPARE(early.find("live1")->table.rows(), size_t(0));

            gs::robot::JointArray refs{};
            rec.appendRow(0.0, refs, {0.17, 0.0});
            refs[0] = -45;
            rec.appendRow(0.01, refs, {0.169, std::numeric_limits<double>::quiet_NaN()});
            rec.appendRow(0.02, refs, {0.168, -1.5});
            QCOMPARE(rec.rows(), size_t(3));
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, rec.appendRow(0.02, refs, {1, 1}));
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, rec.appendRow(0.03, refs, {1}));
            // Rows are on disk while recording, before finish().
            QCOMPARE(loadDataset(folder).find("live1")->table.rows(), size_t(3));
            rec.finish(false); // the link dropped
            QVERIFY_THROWS_EXCEPTION(std::logic_error, rec.appendRow(0.05, refs, {1, 1}));
        }
        const Dataset ds = loadDataset(folder);
        const Experiment* x = ds.find("live1");
        QVERIFY(x);
        QVERIFY(x->incomplete);
        QCOMPARE(x->title, spec.experiment.title);
        QCOMPARE(x->table.rows(), size_t(3));
        QCOMPARE(x->table.columns.back(), std::string("foot1_x"));
        QCOMPARE(x->table.column("foot1_x")[2], 0.168);
        QVERIFY(std::isnan(x->table.column("q1_1")[1]));
        QCOMPARE(x->table.column("q1_1")[2], -1.5);
        QCOMPARE(x->table.refs_deg[1][0], -45.0);
        QVERIFY(gs::readWholeFile(folder + "/dataset.json").find("\"incomplete\": true") !=
                std::string::npos);
    }

    void recorderCompleteAddsToExistingDataset() {
        Scratch s;
        s.good();
        // An unknown key of the existing set survives the recorder's rewrite.
        s.json(R"({"format": "gait-measurements", "version": 1, "robot": "ragno-v1",
                   "lab": "B2", "experiments": [)" +
               experimentJson(kGoodExperiment) + "]}");
        RecordingSpec spec;
        spec.folder = s.folder();
        spec.experiment.id = "floor1";
        spec.experiment.file = "floor1.csv";
        spec.experiment.setup = Setup::Floor;
        spec.experiment.score = Score::EndPosition;
        spec.experiment.channels = {"trunk_x", "trunk_y"};
        spec.experiment.weight = 6;
        spec.measuredColumns = {"trunk_x", "trunk_y"};
        {
            ExperimentRecorder rec(spec);
            for (int i = 0; i < 5; ++i)
                rec.appendRow(0.1 * i, {}, {0.01 * i, 0.02 * i});
            rec.finish(true);
        }
        Dataset ds = loadDataset(s.folder());
        QCOMPARE(ds.experiments.size(), size_t(2));
        QCOMPARE(ds.experiments[0].id, std::string("exp1"));
        QVERIFY(!ds.find("floor1")->incomplete);
        QCOMPARE(ds.find("floor1")->weight, 6.0);
        QCOMPARE(ds.find("floor1")->table.column("trunk_y")[4], 0.02 * 4);
        QCOMPARE(ds.find("floor1")->table.t_s[3], 0.3);
        QVERIFY(gs::readWholeFile(s.path("dataset.json")).find("\"lab\": \"B2\"") !=
                std::string::npos);
        QVERIFY(gs::readWholeFile(s.path("dataset.json")).find("incomplete") == std::string::npos);

        // The same file again: refused without overwrite, replaced (same entry) with it.
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, ExperimentRecorder{spec});
        spec.overwrite = true;
        {
            ExperimentRecorder rec(spec);
            rec.appendRow(0, {}, {0, 0});
            rec.finish(true);
        }
        ds = loadDataset(s.folder());
        QCOMPARE(ds.experiments.size(), size_t(2));
        QCOMPARE(ds.find("floor1")->table.rows(), size_t(1));
        // Another experiment's file is never taken.
        spec.experiment.id = "other";
        spec.experiment.file = "exp1.csv";
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ExperimentRecorder{spec});
        QCOMPARE(loadDataset(s.folder()).find("exp1")->table.rows(), size_t(3));
    }

    void recorderCrashLeavesLoadableSet() {
        QTemporaryDir dir;
        const std::string folder = dir.path().toStdString();
        RecordingSpec spec;
        spec.folder = folder;
        spec.experiment.id = "crash";
        spec.experiment.file = "crash.csv";
        spec.experiment.channels = {"q1_1"};
        spec.measuredColumns = {"q1_1"};
        {
            ExperimentRecorder rec(spec);
            rec.appendRow(0, {}, {1});
            rec.appendRow(0.01, {}, {2});
            // destroyed without finish(): as if the process had died
        }
        // A power cut may also leave half a line at the end.
        {
            std::ofstream out(folder + "/crash.csv", std::ios::app | std::ios::binary);
            out << "0.02,0,0,0";
        }
        const Dataset ds = loadDataset(folder);
        QVERIFY(ds.find("crash")->incomplete);
        QCOMPARE(ds.find("crash")->table.rows(), size_t(2));
        bool warned = false;
        for (const auto& w : ds.warnings)
            warned = warned || w.find("incomplete last row") != std::string::npos;
        QVERIFY(warned);
    }

    void recorderRejectsBadSpec() {
        QTemporaryDir dir;
        RecordingSpec spec;
        spec.folder = dir.path().toStdString();
        spec.experiment.id = "x";
        spec.experiment.file = "x.csv";
        spec.experiment.channels = {"foot1_x"};
        spec.measuredColumns = {"q1_1"}; // the channel is not recorded
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ExperimentRecorder{spec});
        spec.measuredColumns = {"foot1_x", "bogus"};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ExperimentRecorder{spec});
        QVERIFY(!QFile::exists(dir.path() + "/x.csv"));
        QVERIFY(!QFile::exists(dir.path() + "/dataset.json"));
    }
};

QTEST_APPLESS_MAIN(TestDataset)
#include "test_dataset.moc"
