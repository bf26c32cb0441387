// Every malformed dataset.json case of shared/spec/measurement-format.md: each message must
// name the file and the JSON key, and the value.
#include "common/json_util.h"
#include "dataset_test_support.h"
#include "ident/dataset_json.h"

using namespace gs::ident;
using namespace gs::dataset_test;

class TestDatasetManifest : public QObject {
    Q_OBJECT

private slots:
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

    // fuzz_dataset_manifest: a number beyond double (1e400) escaped as nlohmann's
    // out_of_range 406 instead of an InputError naming the file.
    void numberBeyondDoubleNamesTheFile() {
        Scratch s;
        s.good();
        s.json("{\"format\": \"gait-measurements\", \"version\": 1e400, \"experiments\": []}");
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "not valid JSON", "1e400");
        QVERIFY_THROWS_EXCEPTION(gs::InputError,
                                 detail::parseDatasetDocument("{\"version\": 1e400}", "d.json"));
    }

    void missingFolderOrJson() {
        Scratch s;
        EXPECT_LOAD_ERROR(s.folder(), s.path("dataset.json"), "missing");
        EXPECT_LOAD_ERROR(s.path("nowhere"), s.path("nowhere"), "no such");
    }
};

QTEST_APPLESS_MAIN(TestDatasetManifest)
#include "test_dataset_manifest.moc"
