// Real robots carry more than one effect: does the diagnosis loop name two hidden effects one
// after the other and then stop at `none`? For each pair and seed, data are synthesized from a
// randomised model with both effects at plain sizes (hidden_effects.h), measured with the
// standard noise, and the loop runs from the default model. Prints the pairs table: what was
// named in which order, whether the loop ended at `none`, each named parameter against the truth.
//
// Environment: GS_PAIRS (comma list of first+second, default the twelve below), GS_PAIRS_SEEDS
// (default 2), GS_PAIRS_FIRST_SEED (default 1), GS_PAIRS_CANDIDATES (comma list; default every
// candidate), GS_PAIRS_MAX_STEPS (default 4), GS_PAIRS_MIN_CORRECT (share of the cases with both
// named and the loop at `none`, default 0.7).
#include "../common/env_options.h"
#include "hidden_effects.h"
#include "ident/compare.h"
#include "ident/diagnose_loop.h"
#include "ident/synthesize.h"

#include <QtTest>

#include <algorithm>
#include <sstream>

using namespace gs;
using test::envDouble;
using test::envInt;
using test::splitList;

namespace {

// Stand effects with floor effects, two stand effects, two floor effects: what a real robot
// carries (a servo bus delay and a battery pack, a softer floor than the model's and a payload).
const char* const kDefaultPairs = "latency+payload,soft_floor+payload,backlash+payload,"
                                  "latency+sensor_offset,backlash+weak_servo,"
                                  "joint_friction+payload,deadband+payload,latency+foot_friction,"
                                  "sensor_offset+weak_servo,backlash+sensor_offset,"
                                  "latency+weak_servo,deadband+foot_friction";

std::pair<std::string, std::string> splitPair(const std::string& text) {
    const size_t plus = text.find('+');
    if (plus == std::string::npos)
        return {text, ""};
    return {text.substr(0, plus), text.substr(plus + 1)};
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
}

/// What each hidden effect leaves in the data: the eq. 8 error (fit experiments) and the
/// held-out error of the truth without it, against the truth's own (the noise). An effect whose
/// absence hardly moves them is one no diagnosis can name.
std::string footprints(const sim::SimModel& truth, const ident::Dataset& data,
                       const std::vector<std::string>& effects) {
    ident::CompareOptions o;
    o.worstWindows = 0;
    auto errors = [&](const sim::SimModel& m) {
        const ident::ComparisonResult c = ident::compareModel(m, data, o);
        std::ostringstream s;
        s << c.totalError << " / " << c.heldOutError;
        return s.str();
    };
    std::string text = "\n  footprint (eq. 8 / held out): truth " + errors(truth);
    for (const std::string& e : effects) {
        sim::SimModel without = truth;
        sim::setEffectEnabled(without, e, false);
        text += "; without " + e + " " + errors(without);
    }
    return text;
}

} // namespace

class TestDiagnosePairs : public QObject {
    Q_OBJECT
private slots:
    void pairsTable() {
        std::vector<std::string> pairs = splitList(std::getenv("GS_PAIRS"));
        if (pairs.empty())
            pairs = splitList(kDefaultPairs);
        const int seeds = envInt("GS_PAIRS_SEEDS", 2);
        const int firstSeed = envInt("GS_PAIRS_FIRST_SEED", 1);
        ident::DiagnoseLoopOptions lo;
        lo.diagnose.candidates = splitList(std::getenv("GS_PAIRS_CANDIDATES"));
        lo.maxSteps = envInt("GS_PAIRS_MAX_STEPS", 4);

        std::ostringstream table;
        table << "\n| pair | seed | named, in order | at none | both | wall [s] |\n"
                 "|---|---|---|---|---|---|";
        int total = 0, both = 0, inOrder = 0, atNone = 0, correct = 0;
        std::vector<double> paramErrors;
        std::vector<test::OnGridEstimate> onGrid;
        // Seeds outside, pairs inside: a table cut short still covers every pair once.
        for (int seed = firstSeed; seed < firstSeed + seeds; ++seed) {
            for (const std::string& pair : pairs) {
                const auto [first, second] = splitPair(pair);
                QVERIFY2(
                    sim::effectNamed(first) && sim::effectNamed(second),
                    qPrintable("GS_PAIRS: not a pair of effects: " + QString::fromStdString(pair)));
                const sim::SimModel truth =
                    test::truthWithPair(first, second, static_cast<uint64_t>(seed));
                QVERIFY2(sim::jointDrivenTwice(truth) < 0,
                         qPrintable(QString::fromStdString(pair) + ": cannot act together"));
                ident::SynthesizeOptions so;
                so.seed = static_cast<uint64_t>(seed) + 100;
                const ident::Dataset data = ident::synthesizeDataset(truth, so);
                std::string lastStep;
                lo.progress = [&](const Progress& p) {
                    const std::string step = p.stage.substr(0, p.stage.find(':'));
                    if (step != lastStep)
                        qInfo("%s seed %d: %s", pair.c_str(), seed, (lastStep = step).c_str());
                    return true;
                };
                const ident::DiagnoseLoopResult r =
                    ident::diagnoseLoop(sim::defaultModel(), data, lo);

                const bool gotBoth = contains(r.named, first) && contains(r.named, second);
                const bool ordered =
                    r.named.size() >= 2 && r.named[0] == first && r.named[1] == second;
                ++total;
                both += gotBoth;
                inOrder += gotBoth && ordered;
                atNone += r.endedAtNone;
                correct += gotBoth && r.endedAtNone && r.named.size() == 2;

                const std::map<std::string, double> final_ = sim::freeParameterValues(r.model);
                std::string estimates;
                for (const std::string& e : {first, second})
                    if (contains(r.named, e))
                        estimates +=
                            test::parameterErrors(truth, final_, e, paramErrors, onGrid, r.profile);
                std::ostringstream profiles; // the final model's searched parameters
                for (const ident::ParameterProfile& p : r.profile) {
                    profiles << "\n  profile " << p.name << " = " << p.value << " ("
                             << (p.determined ? "determined" : "UNDETERMINED") << ", " << p.lo
                             << " … " << p.hi << " within 1 % of " << p.fitError << "):";
                    for (const auto& q : p.probes)
                        profiles << " " << q.at << " → " << q.error;
                    for (const auto& other : p.tradesWith)
                        profiles << "; trades off with " << other;
                }
                estimates += profiles.str() + footprints(truth, data, {first, second});
                std::string named;
                for (const auto& n : r.named)
                    named += (named.empty() ? "" : " → ") + n;
                std::ostringstream steps;
                for (const auto& s : r.steps)
                    steps << "\n  step: " << s.added << (s.joint.empty() ? "" : " on " + s.joint)
                          << ", held-out " << s.heldoutBefore << " -> " << s.heldoutAfter << " ("
                          << ident::errorMeasureName(s.measure) << ", " << s.diagnosis.wall_s
                          << " s); its ranking:" // why it named that, or none
                          << test::rankingText(s.diagnosis.ranking, false);
                qInfo("%s seed %d (truth:%s) -> %s%s (%.0f s)%s\n  estimates (final model):%s",
                      pair.c_str(), seed, test::hiddenText(truth).c_str(),
                      named.empty() ? "nothing" : named.c_str(),
                      r.endedAtNone ? " → none" : " (no none)", r.wall_s, steps.str().c_str(),
                      estimates.c_str());
                table << "\n| " << pair << " | " << seed << " | " << (named.empty() ? "—" : named)
                      << " | " << (r.endedAtNone ? "yes" : "no") << " | "
                      << (gotBoth ? "yes" : "no") << " | " << static_cast<int>(r.wall_s) << " |";
            }
        }
        std::ostringstream s;
        s << table.str() << "\n"
          << both << " of " << total << " cases named both hidden effects (" << inOrder
          << " in the listed order); the loop ended at none in " << atNone << "; both and "
          << "exactly both, then none: " << correct << " of " << total
          << "\nparameter errors of the named hidden effects (final model): "
          << test::parameterSummary(paramErrors, onGrid);
        qInfo("%s", s.str().c_str());
        const double need = envDouble("GS_PAIRS_MIN_CORRECT", 0.7);
        QVERIFY2(correct >= need * total - 1e-9, s.str().c_str());
    }
};

QTEST_APPLESS_MAIN(TestDiagnosePairs)
#include "test_diagnose_pairs.moc"
