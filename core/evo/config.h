#pragma once
// The configuration of one evolution run (a value; checked by validateConfig where it enters).
#include "gait/gait.h"
#include "gait/validation.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gs::evo {

struct EvolutionConfig {
    std::string stage; // the preset it came from ("1".."6", "6c"), or "" for custom
    gait::Encoding encoding = gait::Encoding::Discrete;
    gait::GaitRules rules;
    int maxPopulation = 200; // Mp: Pm = Cp/Mp, Pr = 1 − Cp/Mp; the population settles near 0.77 Mp

    // Stop conditions, checked after each batch (a batch is never cut short by them, so a run
    // stopped at a limit and resumed with a higher one matches an uninterrupted run).
    int64_t maxIterations = 1000000; // 0: no limit
    int64_t maxEvaluations = 20000;  // new evaluations (requests the cache could not answer);
                                     // also stops at 10× this many requests; 0: no limit
    int64_t patience = 0;            // stop when the best has not improved for this many
                                     // iterations (the paper's criterion); 0: never

    uint64_t seed = 1;
    int threads = 1;   // worker threads; 0: one per hardware thread. Results do not depend on it.
    int batchSize = 8; // iterations drawn together before their offspring are evaluated

    double cycleTime_s = 1.6;     // Ts
    double controlPeriod_s = 0.1; // Tp; steps n = ceil(Ts/Tp)

    /// Bounds of the continuous genes (degrees relative to neutral), per joint of a leg.
    gait::JointRanges jointRanges_deg = gait::defaultJointRanges();
    /// Continuous mutation: with this probability the gene is redrawn uniformly in its range,
    /// otherwise perturbed by a normal step of sigma × (range width), clamped to the range.
    double continuousRedrawProbability = 0.2;
    double continuousMutationSigma = 0.1;

    /// Gaits put into the initial population (e.g. the coach's pick of an earlier run). Each
    /// must have this run's encoding and steps; other rules are imposed (gait::withRules),
    /// with a warning when that changes what the gait plays.
    std::vector<gait::Gait> seedGaits;

    int steps() const { return gait::stepsFor(cycleTime_s, controlPeriod_s); }
};

/// Throws gs::InputError naming the field ("config: max_population: ...") and its value.
void validateConfig(const EvolutionConfig& config);

} // namespace gs::evo
