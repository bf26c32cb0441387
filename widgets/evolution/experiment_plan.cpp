#include "widgets/evolution/experiment_plan.h"
#include "evo/sim_fitness.h"

#include "evo/stages.h"

#include <cstdio>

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
        evo::EvolutionConfig c = evo::configForStage(plan.stage);
        c.maxPopulation = plan.maxPopulation;
        c.cycleTime_s = plan.cycleTime_s;
        c.controlPeriod_s = plan.model.robot.controlPeriod_s;
        c.maxEvaluations = plan.maxEvaluations;
        c.maxIterations = 0;
        c.seed = seed;
        c.threads = plan.threads;
        for (const gait::Gait& g : plan.seedGaits)
            if (g.encoding == c.encoding && g.steps == c.steps())
                c.seedGaits.push_back(g);
        out.push_back(std::move(c));
    }
    return out;
}

std::string fitnessModelKey(const ExperimentPlan& plan) {
    return evo::fitnessKey(plan.model, plan.cycleTime_s);
}

} // namespace gs::widgets
