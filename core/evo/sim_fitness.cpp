#include "evo/sim_fitness.h"

#include <sstream>

namespace gs::evo {

SimFitness::SimFitness(sim::SimModel model, double duration_s, FitnessMode mode)
    : model_(std::move(model)), duration_s_(duration_s), mode_(mode) {}

FitnessResult toFitnessResult(const sim::RunResult& run) {
    FitnessResult r;
    r.fitness = run.fitness;
    r.speed_mps = run.speed_mps;
    r.distance_m = run.distance_m;
    r.feasible = run.feasible;
    r.fell = run.fell;
    r.minSupportLegs = run.minSupportLegs;
    r.maxTorque_nm = run.maxTorque_nm;
    for (size_t i = 0; i < run.reasons.size(); ++i)
        r.reason += (i ? "; " : "") + run.reasons[i];
    return r;
}

FitnessResult SimFitness::evaluate(const gait::Gait& phenotype) {
    if (!evaluator_)
        evaluator_ = std::make_unique<evaluation::GaitEvaluator>(model_, mode_);
    return toFitnessResult(evaluator_->evaluate(phenotype, duration_s_));
}

FitnessFactory simFitnessFactory(const sim::SimModel& model, double duration_s, FitnessMode mode) {
    return
        [model, duration_s, mode] { return std::make_unique<SimFitness>(model, duration_s, mode); };
}

std::string fitnessKey(const sim::SimModel& model, double duration_s, FitnessMode mode) {
    std::ostringstream s;
    s << sim::modelKey(model) << "/Ts=" << duration_s;
    if (mode == FitnessMode::Paper)
        s << "/F=paper";
    return s.str();
}

} // namespace gs::evo
