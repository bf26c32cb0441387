// Honest intervals (issue 12): data sets synthesized from random known models (all six base
// parameters drawn), identified from the default model; for every parameter, the 95 %
// intervals of the runs that flag it identifiable must cover the truth in at least 85 % of
// the data sets (17 of 20), and the servo's k must be flagged identifiable in at least half
// (a fit that flags nothing would pass the coverage trivially).
// GS_COVERAGE_SETS data sets (CI: 2; `ctest -L long -R coverage` runs 20).
#include "../common/engine_under_test.h"
#include "common/rng.h"
#include "ident/identify.h"
#include "ident/synthesize.h"
#include "sim/model.h"
#include "sim/parameters.h"

#include <QtTest>

#include <cmath>
#include <cstdio>
#include <map>

using namespace gs;

namespace {

int envInt(const char* name, int fallback) {
    const char* v = std::getenv(name);
    return v && *v ? std::atoi(v) : fallback;
}

/// A random model: each base parameter uniform within ±30 % of its default (inside bounds).
sim::SimModel randomTruth(uint64_t seed) {
    Rng rng(seed);
    sim::SimModel m = test::modelUnderTest();
    for (const std::string& name : sim::baseParameterNames()) {
        const sim::ParameterInfo& info = sim::parameterInfo(name);
        const double d = info.defaultValue;
        sim::setParameter(m, name, std::clamp(rng.uniform(0.7 * d, 1.3 * d), info.min, info.max));
    }
    m.name = "truth " + std::to_string(seed);
    return m;
}

struct Tally {
    int flagged = 0, covered = 0;
};

} // namespace

class TestIntervalCoverage : public QObject {
    Q_OBJECT

private slots:
    void identifiableIntervalsCoverTheTruth() {
        const int sets = envInt("GS_COVERAGE_SETS", 2);
        std::map<std::string, Tally> tally;
        for (int s = 0; s < sets; ++s) {
            const sim::SimModel truth = randomTruth(1000 + static_cast<uint64_t>(s));
            ident::SynthesizeOptions so;
            so.seed = 500 + static_cast<uint64_t>(s);
            so.only = {"exp1", "exp2", "exp3"}; // a leg's three joints on the stand
            const ident::Dataset data = ident::synthesizeDataset(truth, so);
            ident::IdentifyOptions o;
            o.maxEvaluations = envInt("GS_COVERAGE_EVALUATIONS", 12);
            o.refineIterations = envInt("GS_COVERAGE_REFINE", 3);
            o.seed = 1 + static_cast<uint64_t>(s);
            const ident::IdentifyResult r = ident::identify(test::modelUnderTest(), data, o);
            QCOMPARE(r.parameters.size(), size_t(6)); // all six base parameters are fitted
            for (const ident::ParameterEstimate& p : r.parameters) {
                const double t = sim::getParameter(truth, p.name);
                const bool covers = p.ciLow <= t && t <= p.ciHigh;
                std::printf("set %d %-11s truth %.4g estimate %.4g [%.4g, %.4g] %s%s %s\n", s,
                            p.name.c_str(), t, p.value, p.ciLow, p.ciHigh,
                            p.identifiable ? "identifiable" : "flagged",
                            p.identifiable && !covers ? " MISSES" : "", p.problem.c_str());
                if (p.identifiable) {
                    ++tally[p.name].flagged;
                    tally[p.name].covered += covers;
                }
            }
        }
        const int allowedMisses = static_cast<int>(std::floor(0.15 * sets + 1e-9));
        for (const auto& [name, t] : tally) {
            std::printf("%-11s identifiable in %d of %d sets, interval covers the truth in %d\n",
                        name.c_str(), t.flagged, sets, t.covered);
            QVERIFY2(t.flagged - t.covered <= allowedMisses,
                     qPrintable(QString::fromStdString(name) + ": " +
                                QString::number(t.flagged - t.covered) +
                                " identifiable intervals miss the truth"));
        }
        QVERIFY2(2 * tally["k"].flagged >= sets, "k is flagged identifiable in under half");
    }
};

QTEST_MAIN(TestIntervalCoverage)
#include "test_interval_coverage.moc"
