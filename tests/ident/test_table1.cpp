// The paper's Table 1 (section 6.2): per gait experiment the measured forward speed, the
// simulated speed before and after identification, the relative errors, averaged over
// repetitions (identification runs with their own seeds) with the standard deviation.
#include "../common/engine_under_test.h"
#include "ident/objective.h"
#include "ident/paper_search.h"
#include "ident/synthesize.h"
#include "ident/table1.h"
#include "sim/model.h"
#include "sim/parameters.h"

#include <QtTest>

#include <cmath>

using namespace gs;

namespace {

/// Repetitions cheap but real: the EA's random points differ by seed, one refinement step each.
ident::IdentifyOptions cheapRepetitions() {
    ident::IdentifyOptions o;
    o.optimizer = ident::Optimizer::EA;
    o.parameters = {"k"};
    o.maxEvaluations = 3;
    o.refineIterations = 1;
    o.seed = 7;
    return o;
}

} // namespace

class TestTable1 : public QObject {
    Q_OBJECT

private slots:
    void forwardSpeedIsTheTrunksProgressAlongY() {
        const std::vector<double> t = {0.0, 1.0, 2.0, 4.0};
        std::map<std::string, std::vector<double>> c;
        c["trunk_y"] = {NAN, 0.1, 0.2, 0.5};
        c["trunk_x"] = {0, 3, 3, 3}; // sideways drift is not forward speed
        QCOMPARE(ident::forwardSpeed(t, c), 0.4 / 3.0);
        QVERIFY(std::isnan(ident::forwardSpeed(t, {})));
    }

    // identify --method paper: three EA runs over the whole box, then the box narrowed around
    // the best (strongly for k and omega_max, slightly for the masses) and a fourth run.
    void paperMethodNarrowsTheSearchSpace() {
        sim::SimModel truth = test::modelUnderTest();
        truth.base.servoGain_per_s = 12;
        ident::SynthesizeOptions so;
        so.only = {"exp1"};
        const ident::Dataset data = ident::synthesizeDataset(truth, so);
        ident::Objective f(test::modelUnderTest(), data, {"k", "omega_max", "trunk_mass"},
                           ident::fitExperiments(data), 1);
        const double before = f.error(f.normalisedStart());
        int calls = 0;
        const ident::SearchResult r =
            ident::paperSearch(f, f.normalisedStart(), 12, 3, [&calls](const auto&) {
                ++calls;
                return true;
            });
        QVERIFY(r.bestError <= before);
        QVERIFY(calls > 0 && !r.history.empty());
        const sim::ParameterInfo& k = sim::parameterInfo("k");
        const sim::ParameterInfo& m = sim::parameterInfo("trunk_mass");
        const auto width = [&f](size_t i) { return f.bounds()[i].hi - f.bounds()[i].lo; };
        QVERIFY(width(0) <= 2 * ident::kPaperNarrowStrong * (k.max - k.min) + 1e-12);
        QVERIFY(width(2) <= 2 * ident::kPaperNarrowSlight * (m.max - m.min) + 1e-12);
        QVERIFY(width(2) > 2 * ident::kPaperNarrowStrong * (m.max - m.min)); // only slightly
        // the best lies in the narrowed box and is the error reported
        QCOMPARE(f.error(r.best), r.bestError);
    }

    void tableOverRepetitions() {
        sim::SimModel truth = test::modelUnderTest();
        truth.base.servoGain_per_s = 12;
        truth.base.omegaMax_rad_s = 5;
        ident::SynthesizeOptions so;
        so.only = {"exp5", "ver1"};
        const ident::Dataset data = ident::synthesizeDataset(truth, so);
        const ident::IdentifyOptions o = cheapRepetitions();
        std::vector<uint64_t> seeds;
        const auto runs = ident::identifyRepeated(test::modelUnderTest(), data, o, 2, &seeds);
        QCOMPARE(runs.size(), size_t(2));
        QCOMPARE(seeds, (std::vector<uint64_t>{7, 8}));
        const ident::Table1 t = ident::paperTable1(runs, seeds);
        QCOMPARE(t.repetitions, 2);
        QCOMPARE(t.rows.size(), size_t(2)); // the gaits only: exp5 and the verification ver1
        QCOMPARE(t.rows[0].id, std::string("exp5"));
        QVERIFY(!t.rows[0].heldOut);
        QCOMPARE(t.rows[1].id, std::string("ver1"));
        QVERIFY(t.rows[1].heldOut);
        const ident::Experiment& e5 = *data.find("exp5");
        QCOMPARE(t.rows[0].measured_mps, ident::forwardSpeed(e5.table.t_s, e5.table.measured));
        for (const ident::Table1Row& r : t.rows) {
            QVERIFY(r.measured_mps > 0.05); // the faster servo walks
            QVERIFY(r.before_mps > 0.0);
            QCOMPARE(r.errorBefore_pct,
                     100 * std::abs(r.before_mps - r.measured_mps) / r.measured_mps);
            // the two runs' after-speeds: their mean and sample sd
            double a = NAN, b = NAN;
            for (const auto& row : runs[0].table)
                if (row.id == r.id)
                    a = row.speedAfter_mps;
            for (const auto& row : runs[1].table)
                if (row.id == r.id)
                    b = row.speedAfter_mps;
            QVERIFY(std::abs(r.afterMean_mps - 0.5 * (a + b)) < 1e-12);
            QVERIFY(std::abs(r.afterSd_mps - std::abs(a - b) / std::sqrt(2.0)) < 1e-12);
            // the identification brings the simulated speed closer to the measured one
            QVERIFY2(r.errorAfterMean_pct < r.errorBefore_pct,
                     qPrintable(QString("%1: %2 -> %3 %")
                                    .arg(QString::fromStdString(r.id))
                                    .arg(r.errorBefore_pct)
                                    .arg(r.errorAfterMean_pct)));
        }
        const Json j = ident::table1ToJson(t);
        QCOMPARE(j.at("rows").size(), size_t(2));
        QCOMPARE(j.at("repetitions").get<int>(), 2);
        const std::string text = ident::table1Text(t);
        QVERIFY(text.find("ver1*") != std::string::npos);
    }

    // A repetition stopped by the user is left out of the table; the completed ones stay.
    void aRepetitionCutShortIsLeftOut() {
        sim::SimModel truth = test::modelUnderTest();
        truth.base.servoGain_per_s = 12;
        ident::SynthesizeOptions so;
        so.only = {"exp5"};
        const ident::Dataset data = ident::synthesizeDataset(truth, so);
        ident::IdentifyOptions o = cheapRepetitions();
        int lastDone = -1;
        bool secondRunStarted = false;
        o.progress = [&](const Progress& p) {
            if (p.done < lastDone)
                secondRunStarted = true; // the evaluation count starts again
            lastDone = p.done;
            return !secondRunStarted;
        };
        std::vector<uint64_t> seeds;
        const auto runs = ident::identifyRepeated(test::modelUnderTest(), data, o, 3, &seeds);
        QVERIFY(secondRunStarted);
        QCOMPARE(runs.size(), size_t(1));
        QCOMPARE(seeds, (std::vector<uint64_t>{7}));
        QVERIFY(!runs[0].cancelled);
        QCOMPARE(ident::paperTable1(runs, seeds).repetitions, 1);
    }
};

QTEST_MAIN(TestTable1)
#include "test_table1.moc"
