#include "evo/sim_fitness.h"

#include <sstream>

namespace gs::evo {

SimFitness::SimFitness(sim::SimModel model, double duration_s)
    : model_(std::move(model)), duration_s_(duration_s) {}

FitnessResult toFitnessResult(const evaluation::GaitEvaluation& e) {
    FitnessResult r;
    r.fitness = e.fitness;
    r.speed_mps = e.run.speed_mps;
    r.distance_m = e.run.distance_m;
    r.feasible = e.feasible;
    r.fell = e.run.fell;
    r.minSupportLegs = e.run.minSupportLegs;
    r.maxTorque_nm = e.run.maxTorque_nm;
    for (size_t i = 0; i < e.reasons.size(); ++i)
        r.reason += (i ? "; " : "") + e.reasons[i];
    return r;
}

FitnessResult SimFitness::evaluate(const gait::Gait& phenotype) {
    if (!evaluator_)
        evaluator_ = std::make_unique<evaluation::GaitEvaluator>(model_);
    return toFitnessResult(evaluator_->evaluate(phenotype, duration_s_));
}

FitnessFactory simFitnessFactory(const sim::SimModel& model, double duration_s) {
    return [model, duration_s] { return std::make_unique<SimFitness>(model, duration_s); };
}

std::string fitnessKey(const sim::SimModel& model, double duration_s) {
    std::ostringstream s;
    s << sim::modelKey(model) << "/Ts=" << duration_s;
    return s.str();
}

} // namespace gs::evo
