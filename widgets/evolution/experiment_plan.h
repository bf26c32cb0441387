#pragma once
// The plan an ExperimentWizard builds and an EvolutionRunner carries out: one stage preset,
// its settings and a set of seeds (one run per seed), against one simulation model, and the
// `gaitstudio-cli evolve` command that repeats it.
#include "evo/config.h"
#include "evo/sim_fitness.h"
#include "evo/stage_run.h"
#include "sim/model.h"

#include <string>
#include <vector>

namespace gs::widgets {

struct ExperimentPlan {
    std::string stage = "6";                // evo::stagePresets() name
    int maxPopulation = 30;                 // Mp
    double cycleTime_s = 1.6;               // Ts
    int64_t maxEvaluations = 400;           // per run: new evaluations (a safety cap)
    int64_t patience = evo::kPaperPatience; // the paper's stop (iterations without a better best)
    evo::FitnessMode fitness = evo::FitnessMode::Paper; // eq. 5 as the paper ran the stages
    /// The coach (paper, section 4.3): the next stage starts from the best gaits of this
    /// stage's runs (evo::coachPick), not only from the gait the person picked.
    bool coach = true;
    uint64_t firstSeed = 1;
    int runs = 3;    // seeds firstSeed .. firstSeed + runs - 1
    int threads = 1; // evaluation threads per run
    /// "Evolve on MuJoCo, confirm on ODE": the runs evolve on the MuJoCo engine whatever
    /// model.engine says; every run's best gait is walked again on ODE (evaluation/cross_engine).
    bool evolveOnMujoco = false;
    sim::SimModel model;
    std::vector<gait::Gait> seedGaits; // e.g. the coach's pick of the previous stage

    std::vector<uint64_t> seeds() const;
    /// The model the runs evolve on: `model`, on the MuJoCo engine with evolveOnMujoco.
    sim::SimModel runModel() const;
};

/// One evolution configuration per seed (evo::stageRunConfig, as `evolve --stage` builds it:
/// the model's control period and joint ranges; validated by evo::validateConfig when run).
std::vector<evo::EvolutionConfig> configsFor(const ExperimentPlan& plan);

/// The cache key of the simulator fitness: the run model and the simulated time.
std::string fitnessModelKey(const ExperimentPlan& plan);

/// The `gaitstudio-cli evolve` command that runs the plan's evolutions (engine included; its
/// --json reports the cross-engine check). A model other than the default and seed gaits are
/// files there: the command names them as --model MODEL.json and --seed-from GAIT.json.
std::string cliCommand(const ExperimentPlan& plan);

} // namespace gs::widgets
