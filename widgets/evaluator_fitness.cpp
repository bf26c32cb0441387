#include "evaluator_fitness.h"

namespace gs::widgets {

evo::FitnessResult EvaluatorFitness::evaluate(const gait::Gait& phenotype) {
    const evaluation::GaitEvaluation e = evaluator_.evaluate(phenotype, duration_s_);
    evo::FitnessResult r;
    r.fitness = e.fitness;
    r.speed_mps = e.run.speed_mps;
    r.distance_m = e.run.distance_m;
    r.feasible = e.feasible;
    r.fell = e.run.fell;
    r.minSupportLegs = e.run.minSupportLegs;
    r.maxTorque_nm = e.run.maxTorque_nm;
    for (const std::string& reason : e.reasons)
        r.reason += (r.reason.empty() ? "" : "; ") + reason;
    return r;
}

evo::FitnessFactory evaluatorFitnessFactory(const sim::SimModel& model, double duration_s) {
    return [model, duration_s] { return std::make_unique<EvaluatorFitness>(model, duration_s); };
}

} // namespace gs::widgets
