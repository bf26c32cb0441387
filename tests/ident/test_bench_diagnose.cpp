// The diagnosis loop on bench data (ident/bench_diagnose.h): data synthesized by a servo with
// a known hidden friction term (load-dependent friction) beside the bundled model's; the loop
// started from the bundled model (Coulomb + viscous, bam's M1) names that term first, finds
// its parameter, lowers the held-out error, cites a window of a held-out experiment, and
// stops at `none`.
#include "common/error.h"
#include "ident/bench_diagnose.h"
#include "ident/bench_log.h"

#include <QTest>
#include <algorithm>
#include <cmath>
#include <sstream>

using namespace gs;
using namespace gs::ident;

namespace {

constexpr double kHiddenMu = 0.15;
// Each step fits at least this many candidates (the loop's progress reports one call a fit).
constexpr size_t first_ranking_floor = 6;

/// Short logs on the heavy arm: a chirp and steps at kp 8, 16 and 32 (kp 32 held out).
Dataset synthesized(const sim::BenchModel& truth) {
    Dataset d;
    d.folder = "synthetic-bench";
    int n = 0;
    for (double kp : {8.0, 16.0, 32.0})
        for (int shape = 0; shape < 2; ++shape) {
            BenchLog log;
            log.file = "s.json";
            log.mass_kg = 1.1682;
            log.length_m = 0.15;
            log.kp = kp;
            log.vin_v = 15;
            for (int i = 0; i < 400; ++i) {
                const double t = 0.005 * i;
                const double goal =
                    shape == 0 ? 1.2 * std::sin(1.5 * t * t) : (i % 200 < 100 ? 1.0 : -0.6);
                log.entries.push_back({t, 0.0, goal, true, 0, 0, 12, 37});
            }
            Experiment e = benchExperiment(log, "s" + std::to_string(n++));
            e.table.measured["q1_1"] = replayBench(truth, e).simulated_deg;
            d.experiments.push_back(e);
        }
    return d;
}

} // namespace

class TestBenchDiagnose : public QObject {
    Q_OBJECT
private slots:
    void loopNamesTheHiddenFrictionTerm() {
        sim::BenchModel truth = sim::loadDefaultBenchModel();
        sim::EffectSettings& load = sim::benchEffectSettings(truth, "load_friction");
        load.enabled = true;
        load.values[0] = kHiddenMu;
        const Dataset data = synthesized(truth);
        BenchDiagnoseOptions o;
        o.threads = 2;
        o.candidateEvaluations = 100; // the defaults: a friction law is fitted in six dimensions
        o.refitEvaluations = 400;
        o.maxSteps = 3;
        std::vector<Progress> seen;
        o.progress = [&](const Progress& p) {
            seen.push_back(p);
            return true;
        };
        const BenchDiagnoseResult r = diagnoseBench(sim::loadDefaultBenchModel(), data, o);
        for (const auto& s : r.steps) {
            qInfo("step: %s, held-out %.6f -> %.6f rad", s.added.c_str(), s.heldOutBefore_rad,
                  s.heldOutAfter_rad);
            for (const auto& c : s.ranking)
                qInfo("  %s %.6f rad (fit %.6f)%s", c.name.c_str(), c.heldOut_rad, c.fit_rad,
                      c.significant ? ", significant" : "");
        }
        QVERIFY(!r.cancelled);
        QCOMPARE(r.heldOutIds.size(), size_t(2));
        QVERIFY(seen.size() >= 2 * first_ranking_floor);
        for (size_t i = 1; i < seen.size(); ++i) {
            QCOMPARE(seen[i].done, seen[i - 1].done + 1);
            QVERIFY(seen[i].fraction >= seen[i - 1].fraction && seen[i].fraction < 1);
        }
        QVERIFY(std::count_if(seen.begin(), seen.end(), [](const Progress& p) {
                    return p.stage == "candidate load_friction";
                }) >= 1);
        QVERIFY(r.steps.size() >= 2);
        const BenchDiagnoseStep& first = r.steps.front();
        qInfo("%s", first.explanation.c_str());
        QCOMPARE(first.added, std::string("load_friction"));
        QVERIFY2(first.heldOutAfter_rad < 0.5 * first.heldOutBefore_rad,
                 std::to_string(first.heldOutAfter_rad).c_str());
        double mu = -1;
        for (const auto& p : first.parameters)
            if (p.name == "load_friction.load_friction_base")
                mu = p.value;
        QVERIFY2(std::abs(mu / kHiddenMu - 1) < 0.2, std::to_string(mu).c_str());
        QCOMPARE(first.window.experiment.substr(0, 1), std::string("s"));
        QVERIFY(first.window.after_rad < first.window.before_rad);
        QVERIFY(first.explanation.find(first.window.experiment) != std::string::npos);
        std::ostringstream quoted; // the value the model keeps, not the candidate fit's
        quoted.precision(4);
        quoted << "load_friction.load_friction_base = " << mu << " ";
        QVERIFY2(first.explanation.find(quoted.str()) != std::string::npos,
                 first.explanation.c_str());
        QCOMPARE(r.steps.back().added, std::string("none"));
        for (const auto& s : r.steps)
            QVERIFY(s.heldOutAfter_rad <= s.heldOutBefore_rad);
        // every candidate is ranked in the one measure, best first
        // (the front may be a simpler law within 5 % of the best: bench_diagnose.h)
        for (size_t i = 2; i < first.ranking.size(); ++i)
            QVERIFY(first.ranking[i - 1].heldOut_rad <= first.ranking[i].heldOut_rad);
        const auto& [front, next] = std::pair(first.ranking[0], first.ranking[1]);
        QVERIFY(front.heldOut_rad <= next.heldOut_rad ||
                (front.heldOut_rad <= 1.05 * next.heldOut_rad &&
                 front.parameters.size() < next.parameters.size()));
        QVERIFY(first.ranking.size() >= 6);
    }

    /// A Stribeck curve (three parameters beside the servo law's and the Coulomb and viscous
    /// friction's) is not fitted in the first round's 100 evaluations; the second round fits
    /// the best candidates on, and the curve is named with its size.
    void aStribeckCurveIsNamedAfterTheSecondRound() {
        sim::BenchModel truth = sim::loadDefaultBenchModel();
        sim::EffectSettings& curve = sim::benchEffectSettings(truth, "stribeck");
        curve.enabled = true;
        curve.values = {0.25, 0.075, 1.3};
        const Dataset data = synthesized(truth);
        BenchDiagnoseOptions o;
        o.threads = 2;
        o.maxSteps = 1;
        // These logs are short and noise-free: the curve moves the angle by under the encoder's
        // step, which the loop's absolute significance is about.
        o.minGain_rad = 1e-4;
        std::vector<std::string> stages;
        o.progress = [&](const Progress& p) {
            stages.push_back(p.stage);
            return true;
        };
        const BenchDiagnoseResult refined = diagnoseBench(sim::loadDefaultBenchModel(), data, o);
        o.refineEvaluations = 0;
        const BenchDiagnoseResult first = diagnoseBench(sim::loadDefaultBenchModel(), data, o);
        const auto heldOutOf = [](const BenchDiagnoseStep& s, const std::string& name) {
            for (const auto& c : s.ranking)
                if (c.name == name)
                    return c.heldOut_rad;
            return std::nan("");
        };
        const BenchDiagnoseStep& step = refined.steps.front();
        const double once = heldOutOf(first.steps.front(), "stribeck");
        const double twice = heldOutOf(step, "stribeck");
        qInfo("stribeck candidate held out: %.6f rad after the first round, %.6f after the "
              "second; named %s (start %.6f rad)",
              once, twice, step.added.c_str(), step.heldOutBefore_rad);
        QVERIFY(std::find(stages.begin(), stages.end(), "refining stribeck") != stages.end());
        for (const auto& c : step.ranking) // the refined candidate keeps its start-grid point
            if (c.name == "stribeck") {
                const double start = c.parameters.front().start;
                QVERIFY2(start == 0.05 || start == 0.02 || start == 0.1 || start == 0.3,
                         std::to_string(start).c_str());
            }
        QVERIFY2(twice < once, std::to_string(twice).c_str());
        QCOMPARE(step.added, std::string("stribeck"));
        const auto fs =
            std::find_if(step.parameters.begin(), step.parameters.end(),
                         [](const auto& p) { return p.name == "stribeck.friction_stribeck"; });
        QVERIFY(fs != step.parameters.end());
        qInfo("friction at rest %.4f N m (truth 0.25)", fs->value);
        QVERIFY2(std::abs(fs->value / 0.25 - 1) < 0.25, std::to_string(fs->value).c_str());
    }

    void progressCancelsBetweenFits() {
        sim::BenchModel truth = sim::loadDefaultBenchModel();
        const Dataset data = synthesized(truth);
        BenchDiagnoseOptions o;
        o.threads = 2;
        o.candidateEvaluations = 20;
        o.refitEvaluations = 20;
        int calls = 0;
        o.progress = [&](const Progress&) { return ++calls < 2; }; // stop at the first candidate
        const BenchDiagnoseResult r = diagnoseBench(sim::loadDefaultBenchModel(), data, o);
        QVERIFY(r.cancelled);
        QCOMPARE(calls, 2);
        QCOMPARE(r.model.name, r.start.name);
        QVERIFY(r.steps.empty());
        QVERIFY(r.startFit.heldOutAfter_rad > 0);
    }

    void unknownCandidateIsNamed() {
        BenchDiagnoseOptions o;
        o.candidates = {"backlash_x"};
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 diagnoseBench(sim::loadDefaultBenchModel(), Dataset{}, o));
    }
};

QTEST_APPLESS_MAIN(TestBenchDiagnose)
#include "test_bench_diagnose.moc"
