// The live recorder: rows written as they arrive, a dropped link keeps what arrived, a crash
// leaves a loadable data set, a bad experiment spec is refused.
#include "common/atomic_file.h"
#include "dataset_test_support.h"
#include "ident/dataset_recorder.h"

using namespace gs::ident;
using namespace gs::dataset_test;

class TestDatasetRecorder : public QObject {
    Q_OBJECT

private slots:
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

QTEST_APPLESS_MAIN(TestDatasetRecorder)
#include "test_dataset_recorder.moc"
