// Replay and scoring. Against the shared baseline data (a separate simulator, the spec's
// defaults, no hidden effect; run as test_replay_shared where ../shared exists): frames,
// signs, leg numbering, leg-state IK and the replay itself must reproduce it to within the
// measurement noise. The rest runs on synthesized data as test_replay.
#include "../common/engine_under_test.h"
#include "ident/compare.h"
#include "ident/standard_experiments.h"
#include "ident/synthesize.h"

#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace gs;

class TestReplay : public QObject {
    Q_OBJECT
    sim::SimModel model;

    static const ident::Dataset& sharedBaseline() {
        static const ident::Dataset data =
            ident::loadDataset(GS_SHARED_DIR "/data/baseline-example");
        return data;
    }

private slots:
    void initTestCase() { model = test::modelUnderTest(); }

    void standardExperimentsMatchTheSharedData() {
        const ident::Dataset& baseline = sharedBaseline();
        const auto plans = ident::standardExperiments(model.robot);
        QCOMPARE(plans.size(), baseline.experiments.size());
        for (size_t i = 0; i < plans.size(); ++i) {
            const ident::Experiment& mine = plans[i].experiment;
            const ident::Experiment& theirs = baseline.experiments[i];
            QCOMPARE(QString::fromStdString(mine.id), QString::fromStdString(theirs.id));
            QCOMPARE(QString::fromStdString(mine.title), QString::fromStdString(theirs.title));
            QCOMPARE(mine.setup, theirs.setup);
            QCOMPARE(mine.score, theirs.score);
            QCOMPARE(mine.weight, theirs.weight);
            QCOMPARE(mine.channels, theirs.channels);
            QCOMPARE(mine.table.rows(), theirs.table.rows());
            for (size_t r = 0; r < mine.table.rows(); ++r) {
                QVERIFY(std::abs(mine.table.t_s[r] - theirs.table.t_s[r]) < 1e-9);
                for (int j = 0; j < 18; ++j)
                    QVERIFY2(std::abs(mine.table.refs_deg[r][j] - theirs.table.refs_deg[r][j]) <
                                 0.0011,
                             qPrintable(QString("%1 row %2 ref %3: %4 vs %5")
                                            .arg(mine.id.c_str())
                                            .arg(r)
                                            .arg(j)
                                            .arg(mine.table.refs_deg[r][j])
                                            .arg(theirs.table.refs_deg[r][j])));
            }
            QCOMPARE(plans[i].measuredColumns.size() + 19, theirs.table.columns.size());
        }
    }

    void baselineReplaysWithinNoise() {
        const ident::Dataset& baseline = sharedBaseline();
        const ident::ComparisonResult c = ident::compareModel(model, baseline);
        QCOMPARE(c.experiments.size(), size_t(25));
        for (const auto& s : c.experiments) {
            if (s.score == ident::Score::Trajectory) {
                // 0.5 mm noise per axis: the 3-D distance has an RMS of 0.87 mm
                QVERIFY2(s.rmsDistance < 0.0015,
                         qPrintable(QString("%1: %2 m").arg(s.id.c_str()).arg(s.rmsDistance)));
            } else {
                QVERIFY2(s.error < 0.010,
                         qPrintable(QString("%1: end %2 m").arg(s.id.c_str()).arg(s.error)));
            }
            for (const auto& ch : s.channels)
                if (ch.channel[0] == 'q')
                    QVERIFY2(ch.rms < 0.6, qPrintable(QString("%1 %2: %3 deg")
                                                          .arg(s.id.c_str(), ch.channel.c_str())
                                                          .arg(ch.rms)));
        }
        QVERIFY(!c.worstWindows.empty());
        QVERIFY(!c.residualTests.empty());
        // nothing left to explain: most scored residuals on the stand look white
        int white = 0, stand = 0;
        for (const auto& t : c.residualTests)
            if (t.experiment.rfind("leg", 0) == 0 || t.experiment == "exp1") {
                ++stand;
                white += t.white;
            }
        QVERIFY2(white * 10 >= stand * 7,
                 qPrintable(QString("%1 of %2 white").arg(white).arg(stand)));
    }

    void synthesizedDataReplaysExactly() {
        ident::SynthesizeOptions o;
        o.noise = ident::NoiseLevels::none();
        o.only = {"exp1", "exp5", "leg4_j2"};
        const ident::Dataset d = ident::synthesizeDataset(model, o);
        QTemporaryDir dir;
        ident::saveDataset(d, dir.path().toStdString());
        const ident::Dataset back = ident::loadDataset(dir.path().toStdString());
        ident::CompareOptions co;
        std::vector<Progress> reports;
        co.progress = [&reports](const Progress& p) {
            reports.push_back(p);
            return true;
        };
        const ident::ComparisonResult c = ident::compareModel(model, back, co);
        // one report per replayed experiment, counted up to the total
        QCOMPARE(reports.size(), back.experiments.size());
        for (size_t i = 0; i < reports.size(); ++i) {
            QCOMPARE(reports[i].done, int64_t(i + 1));
            QCOMPARE(reports[i].total, int64_t(back.experiments.size()));
        }
        QCOMPARE(reports.back().fraction, 1.0);
        for (const auto& s : c.experiments)
            QVERIFY2(s.rmsDistance < 1e-5,
                     qPrintable(QString("%1 %2").arg(s.id.c_str()).arg(s.rmsDistance)));
    }

    void noiseIsSeededAndSized() {
        ident::SynthesizeOptions o;
        o.only = {"exp1"};
        o.seed = 7;
        const ident::Dataset a = ident::synthesizeDataset(model, o);
        const ident::Dataset b = ident::synthesizeDataset(model, o);
        o.noise = ident::NoiseLevels::none();
        const ident::Dataset clean = ident::synthesizeDataset(model, o);
        const auto& qa = a.experiments[0].table.column("q1_2");
        QCOMPARE(qa, b.experiments[0].table.column("q1_2"));
        double ss = 0;
        const auto& qc = clean.experiments[0].table.column("q1_2");
        for (size_t i = 0; i < qa.size(); ++i)
            ss += (qa[i] - qc[i]) * (qa[i] - qc[i]);
        const double sd = std::sqrt(ss / qa.size());
        QVERIFY2(sd > 0.15 && sd < 0.25, qPrintable(QString::number(sd)));
    }
};

QTEST_APPLESS_MAIN(TestReplay)
#include "test_replay.moc"
