#include "widgets/evolution/experiment_plan.h"

#include <sstream>

namespace gs::widgets {

std::vector<uint64_t> ExperimentPlan::seeds() const {
    std::vector<uint64_t> out;
    for (int i = 0; i < runs; ++i)
        out.push_back(firstSeed + uint64_t(i));
    return out;
}

sim::SimModel ExperimentPlan::runModel() const {
    sim::SimModel m = model;
    if (evolveOnMujoco)
        m.engine = sim::Engine::Mujoco;
    return m;
}

std::vector<evo::EvolutionConfig> configsFor(const ExperimentPlan& plan) {
    const sim::SimModel model = plan.runModel();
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
        out.push_back(evo::stageRunConfig(s, model));
    }
    return out;
}

std::string fitnessModelKey(const ExperimentPlan& plan) {
    return evo::fitnessKey(plan.runModel(), plan.cycleTime_s, plan.fitness);
}

std::string cliCommand(const ExperimentPlan& plan) {
    const sim::SimModel model = plan.runModel();
    std::ostringstream s;
    s << "gaitstudio-cli evolve --stage " << plan.stage;
    if (plan.runs > 1)
        s << " --seeds " << plan.firstSeed << "-" << plan.firstSeed + uint64_t(plan.runs) - 1;
    else
        s << " --seed " << plan.firstSeed;
    s << " --max-population " << plan.maxPopulation << " --max-evaluations " << plan.maxEvaluations
      << " --patience " << plan.patience << " --time " << plan.cycleTime_s << " --fitness "
      << evaluation::fitnessModeName(plan.fitness) << " --engine " << sim::engineName(model.engine);
    sim::SimModel onOde = model; // --engine says the engine; is the rest the bundled model?
    onOde.engine = sim::Engine::Ode;
    if (sim::modelKey(onOde) != sim::modelKey(sim::defaultModel()))
        s << " --model MODEL.json";
    if (!plan.seedGaits.empty())
        s << " --seed-from GAIT.json";
    s << " --json";
    return s.str();
}

} // namespace gs::widgets
