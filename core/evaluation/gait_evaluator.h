#pragma once
// Walks a gait in the simulator (floor setup, settled neutral pose at t = 0) and judges it:
// distance, speed (paper: F = y(Ts)/Ts) and the feasibility checks the paper's learner relies
// on, both static (legs in support per the gait grid) and dynamic (falls, torque, collisions).
#include "gait/gait.h"
#include "sim/run.h"

#include <memory>

namespace gs::evaluation {

struct GaitEvaluation {
    sim::RunResult run;
    int gridMinSupportLegs = -1; // from the gait grid (-1: continuous)
    bool feasible = false;
    /// speed_mps when feasible; speed_mps - kInfeasiblePenalty_mps otherwise, so that any
    /// feasible gait beats any infeasible one while infeasible ones still rank by speed.
    double fitness = 0;
    std::vector<std::string> reasons;
};

constexpr double kInfeasiblePenalty_mps = 1.0;

/// One simulator, reused (reset to the settled state) for every gait; one per thread.
class GaitEvaluator {
public:
    explicit GaitEvaluator(const sim::SimModel& model);
    GaitEvaluation evaluate(const gait::Gait& gait, double duration_s = 1.6,
                            double samplePeriod_s = 0.0);
    sim::Simulator& simulator() { return *sim_; }
    const robot::LegStateTable& legStates() const { return table_; }

private:
    sim::SimModel model_;
    robot::LegStateTable table_;
    std::unique_ptr<sim::Simulator> sim_;
};

/// The references a gait sends at each control step.
sim::ReferenceSchedule scheduleFor(const gait::Gait& gait, const robot::LegStateTable& table);

} // namespace gs::evaluation
