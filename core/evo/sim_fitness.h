#pragma once
// The simulator-based fitness of the paper: walk the gait for Ts on the floor and take
// F = y(Ts)/Ts (evaluation::FitnessMode says what an infeasible gait gets).
#include "evaluation/gait_evaluator.h"
#include "evo/fitness.h"

#include <memory>

namespace gs::evo {

using evaluation::FitnessMode;

class SimFitness : public FitnessFunction {
public:
    SimFitness(sim::SimModel model, double duration_s, FitnessMode mode);
    FitnessResult evaluate(const gait::Gait& phenotype) override;

private:
    sim::SimModel model_;
    double duration_s_;
    FitnessMode mode_;
    // Built on first use, on the worker thread that simulates (ODE's per-thread data).
    std::unique_ptr<evaluation::GaitEvaluator> evaluator_;
};

FitnessFactory simFitnessFactory(const sim::SimModel& model, double duration_s,
                                 FitnessMode mode = FitnessMode::Feasible);

/// The cache and checkpoint key of a fitness: the model, the simulated time and (for the
/// paper's fitness) the mode. The feasibility-penalised key is the one of earlier versions, so
/// that their checkpoints resume with --fitness feasible.
std::string fitnessKey(const sim::SimModel& model, double duration_s,
                       FitnessMode mode = FitnessMode::Feasible);

/// The EA's compact copy of a judged run.
FitnessResult toFitnessResult(const sim::RunResult& run);

} // namespace gs::evo
