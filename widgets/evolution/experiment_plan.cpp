#include "widgets/evolution/experiment_plan.h"

namespace gs::widgets {

std::vector<uint64_t> ExperimentPlan::seeds() const {
    std::vector<uint64_t> out;
    for (int i = 0; i < runs; ++i)
        out.push_back(firstSeed + uint64_t(i));
    return out;
}

std::vector<evo::EvolutionConfig> configsFor(const ExperimentPlan& plan) {
    std::vector<evo::EvolutionConfig> out;
    for (uint64_t seed : plan.seeds()) {
        evo::StageRunSettings s;
        s.stage = plan.stage;
        s.seed = seed;
        s.maxPopulation = plan.maxPopulation;
        s.maxIterations = 0;
        s.maxEvaluations = plan.maxEvaluations;
        s.patience = plan.patience;
        s.cycleTime_s = plan.cycleTime_s;
        s.threads = plan.threads;
        s.seedGaits = plan.seedGaits;
        out.push_back(evo::stageRunConfig(s, plan.model));
    }
    return out;
}

std::string fitnessModelKey(const ExperimentPlan& plan) {
    return evo::fitnessKey(plan.model, plan.cycleTime_s, plan.fitness);
}

} // namespace gs::widgets
