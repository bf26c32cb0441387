#pragma once
// The simulator fitness for the EA: walks each gait with a GaitEvaluator (one per worker
// thread) for Ts and reports the paper's F = y(Ts)/Ts for feasible gaits.
#include "evaluation/gait_evaluator.h"
#include "evo/fitness.h"

namespace gs::widgets {

class EvaluatorFitness : public evo::FitnessFunction {
public:
    EvaluatorFitness(const sim::SimModel& model, double duration_s)
        : evaluator_(model), duration_s_(duration_s) {}
    evo::FitnessResult evaluate(const gait::Gait& phenotype) override;

private:
    evaluation::GaitEvaluator evaluator_;
    double duration_s_;
};

evo::FitnessFactory evaluatorFitnessFactory(const sim::SimModel& model, double duration_s);

} // namespace gs::widgets
