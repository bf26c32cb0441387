#pragma once
// One staged run against a simulation model, as the CLI (`evolve --stage`) and the studio's
// staged wizard both build it, and the coach (paper, section 4.3: each stage starts from what
// the previous one learned) that hands a run's best gaits to the next stage.
#include "evo/config.h"
#include "evo/result.h"
#include "sim/model.h"

#include <string>
#include <vector>

namespace gs::evo {

struct StageRunSettings {
    std::string stage = "6"; // evo::stagePresets() name
    uint64_t seed = 1;
    int maxPopulation = 200;
    int64_t maxIterations = 0;
    int64_t maxEvaluations = 10000; // safety cap of new evaluations
    int64_t patience = 1000;        // the paper's stop: no better best for this many iterations
    double cycleTime_s = 1.6;       // Ts
    int threads = 1;
    std::vector<gait::Gait> seedGaits; // --seed-from, the coach's pick; those that fit are used
};

/// Iterations without improvement of the best after which a staged run stops (the paper ran
/// "until the best stopped improving"; see docs/paper-fidelity.md).
constexpr int64_t kPaperPatience = 1000;
/// How many of a stage's best gaits the coach hands to the next stage.
constexpr int kCoachGaits = 5;

/// The configuration of one staged run on `model`: the stage preset, the model's control
/// period and joint ranges (the bounds of continuous genes), the limits, and the seed gaits
/// whose encoding and steps fit the stage (the others are skipped, with a line in `skipped`).
EvolutionConfig stageRunConfig(const StageRunSettings& settings, const sim::SimModel& model,
                               std::vector<std::string>* skipped = nullptr);

/// The coach's pick: up to `count` gaits of a finished run, best first, distinct phenotypes,
/// from its final population (the best ever first when it is no longer in it).
std::vector<gait::Gait> coachPick(const EvolutionResult& result, int count = kCoachGaits);

/// The share (0..1) of a run's final population that is feasible.
double feasibleShare(const EvolutionResult& result);

} // namespace gs::evo
