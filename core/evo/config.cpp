#include "evo/config.h"
#include "common/error.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace gs::evo {

namespace {

[[noreturn]] void bad(const std::string& key, const std::string& message, const std::string& v) {
    throwInputError("evolution config", key, message, v);
}

std::string num(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

} // namespace

void validateConfig(const EvolutionConfig& c) {
    if (c.maxPopulation < 3 || c.maxPopulation > 1000000)
        bad("max_population", "must be 3..1000000", std::to_string(c.maxPopulation));
    if (c.maxIterations < 0)
        bad("max_iterations", "must be >= 0 (0: no limit)", std::to_string(c.maxIterations));
    if (c.maxEvaluations < 0)
        bad("max_evaluations", "must be >= 0 (0: no limit)", std::to_string(c.maxEvaluations));
    if (c.patience < 0)
        bad("patience", "must be >= 0 (0: off)", std::to_string(c.patience));
    if (c.threads < 0 || c.threads > 1024)
        bad("threads", "must be 0..1024 (0: all hardware threads)", std::to_string(c.threads));
    if (c.batchSize < 1 || c.batchSize > 100000)
        bad("batch_size", "must be 1..100000", std::to_string(c.batchSize));
    if (!std::isfinite(c.controlPeriod_s) || !(c.controlPeriod_s > 0))
        bad("control_period_s", "must be a positive number of seconds", num(c.controlPeriod_s));
    if (!std::isfinite(c.cycleTime_s) || !(c.cycleTime_s >= c.controlPeriod_s))
        bad("cycle_time_s", "must be at least one control period", num(c.cycleTime_s));
    const int n = c.steps();
    if (n > 100000)
        bad("cycle_time_s", "gives more than 100000 control steps", std::to_string(n));
    if (c.rules.periodic && n < 2)
        bad("rules.periodic", "a periodic gait needs at least 2 control steps", std::to_string(n));
    for (size_t j = 0; j < c.jointRanges_deg.size(); ++j) {
        const auto& r = c.jointRanges_deg[j];
        if (!std::isfinite(r.min_deg) || !std::isfinite(r.max_deg) || !(r.min_deg <= r.max_deg))
            bad("joint_ranges_deg[" + std::to_string(j) + "]", "must be finite with min <= max",
                num(r.min_deg) + ".." + num(r.max_deg));
    }
    if (!(c.continuousRedrawProbability >= 0 && c.continuousRedrawProbability <= 1))
        bad("continuous_redraw_probability", "must be 0..1", num(c.continuousRedrawProbability));
    if (!(c.continuousMutationSigma > 0) || !std::isfinite(c.continuousMutationSigma))
        bad("continuous_mutation_sigma", "must be positive", num(c.continuousMutationSigma));
    for (size_t i = 0; i < c.seedGaits.size(); ++i) {
        const gait::Gait& g = c.seedGaits[i];
        const std::string key = "seed_gaits[" + std::to_string(i) + "]";
        if (g.encoding != c.encoding)
            bad(key + ".encoding", std::string("must be ") + gait::encodingName(c.encoding),
                gait::encodingName(g.encoding));
        if (g.steps != n)
            bad(key + ".steps", "must be the run's " + std::to_string(n) + " steps",
                std::to_string(g.steps));
        if (std::abs(g.controlPeriod_s - c.controlPeriod_s) > 1e-12)
            bad(key + ".control_period_s", "must be the run's Tp " + num(c.controlPeriod_s),
                num(g.controlPeriod_s));
        gait::validateGait(g, "evolution config: " + key + " (" + g.name + ")", c.jointRanges_deg);
    }
}

} // namespace gs::evo
