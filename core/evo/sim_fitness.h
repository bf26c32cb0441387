#pragma once
// The simulator-based fitness of the paper: walk the gait for Ts on the floor and take
// F = y(Ts)/Ts when it is feasible (see evaluation/gait_evaluator.h for the penalty).
#include "evaluation/gait_evaluator.h"
#include "evo/fitness.h"

#include <memory>

namespace gs::evo {

class SimFitness : public FitnessFunction {
public:
    SimFitness(sim::SimModel model, double duration_s);
    FitnessResult evaluate(const gait::Gait& phenotype) override;

private:
    sim::SimModel model_;
    double duration_s_;
    // Built on first use, on the worker thread that simulates (ODE's per-thread data).
    std::unique_ptr<evaluation::GaitEvaluator> evaluator_;
};

FitnessFactory simFitnessFactory(const sim::SimModel& model, double duration_s);

/// The cache and checkpoint key of a fitness: the model and the simulated time.
std::string fitnessKey(const sim::SimModel& model, double duration_s);

/// Converts a gait evaluation into the EA's result value.
FitnessResult toFitnessResult(const evaluation::GaitEvaluation& e);

} // namespace gs::evo
