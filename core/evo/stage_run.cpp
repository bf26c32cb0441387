#include "evo/stage_run.h"

#include "evo/stages.h"
#include "gait/phenotype_key.h"

#include <set>

namespace gs::evo {

EvolutionConfig stageRunConfig(const StageRunSettings& s, const sim::SimModel& model,
                               std::vector<std::string>* skipped) {
    EvolutionConfig c = configForStage(s.stage);
    c.seed = s.seed;
    c.maxPopulation = s.maxPopulation;
    c.maxIterations = s.maxIterations;
    c.maxEvaluations = s.maxEvaluations;
    c.patience = s.patience;
    c.cycleTime_s = s.cycleTime_s;
    c.controlPeriod_s = model.robot.controlPeriod_s;
    c.jointRanges_deg = model.robot.range_deg;
    c.threads = s.threads;
    for (const gait::Gait& g : s.seedGaits) {
        if (g.encoding == c.encoding && g.steps == c.steps()) {
            c.seedGaits.push_back(g);
        } else if (skipped) {
            skipped->push_back("seed gait \"" + g.name + "\" (" + gait::encodingName(g.encoding) +
                               ", " + std::to_string(g.steps) + " steps) does not fit stage " +
                               s.stage + " (" + gait::encodingName(c.encoding) + ", " +
                               std::to_string(c.steps()) + " steps): not used");
        }
    }
    return c;
}

std::vector<gait::Gait> coachPick(const EvolutionResult& result, int count) {
    std::vector<gait::Gait> out;
    std::set<std::string> seen;
    auto add = [&](const gait::Gait& g) {
        if (static_cast<int>(out.size()) < count && seen.insert(gait::phenotypeKey(g)).second)
            out.push_back(g);
    };
    if (result.finalPopulation.empty())
        return out; // not run
    add(result.best);
    for (const ScoredGait& s : result.finalPopulation)
        add(s.gait);
    return out;
}

double feasibleShare(const EvolutionResult& result) {
    if (result.finalPopulation.empty())
        return 0.0;
    int feasible = 0;
    for (const ScoredGait& s : result.finalPopulation)
        feasible += s.fitness.feasible ? 1 : 0;
    return static_cast<double>(feasible) / static_cast<double>(result.finalPopulation.size());
}

} // namespace gs::evo
