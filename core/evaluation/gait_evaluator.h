#pragma once
// Walks a gait in the simulator (floor setup, settled neutral pose at t = 0) and judges it:
// distance, speed (paper: F = y(Ts)/Ts) and the feasibility checks the paper's learner relies
// on, both static (legs in support per the gait grid) and dynamic (falls, torque, collisions),
// all decided by sim::runSchedule. The result is a sim::RunResult with its fitness set.
#include "gait/gait.h"
#include "sim/run.h"

#include <memory>
#include <string>

namespace gs::evaluation {

/// What selection sees.
enum class FitnessMode {
    /// The paper's eq. 5: F = y(Ts)/Ts, whether or not the gait is feasible (its simulations
    /// 1–3 kept gaits that fell or had too few legs down; the later rules made gaits feasible).
    /// Only a run the simulator could not finish (it blew up or was cancelled) is penalised.
    Paper,
    /// F = y(Ts)/Ts for a feasible gait, y(Ts)/Ts − kInfeasiblePenalty_mps otherwise: any
    /// feasible gait beats any infeasible one while infeasible ones still rank by speed.
    Feasible,
};
constexpr double kInfeasiblePenalty_mps = 1.0;

const char* fitnessModeName(FitnessMode mode); // "paper" / "feasible"
/// Throws gs::InputError naming `key` for anything but "paper" or "feasible".
FitnessMode fitnessModeFromName(const std::string& name, const std::string& key);
/// The fitness of a judged run under `mode`.
double fitnessOf(const sim::RunResult& run, FitnessMode mode);

/// One simulator, reused (reset to the settled state) for every gait; one per thread.
class GaitEvaluator {
public:
    explicit GaitEvaluator(const sim::SimModel& model, FitnessMode mode = FitnessMode::Feasible);
    sim::RunResult evaluate(const gait::Gait& gait, double duration_s = 1.6,
                            double samplePeriod_s = 0.0);
    sim::Simulator& simulator() { return *sim_; }
    const robot::LegStateTable& legStates() const { return table_; }

private:
    sim::SimModel model_;
    FitnessMode mode_;
    robot::LegStateTable table_;
    std::unique_ptr<sim::Simulator> sim_;
};

/// The run options that judge `gait` (its grid's legs in support included).
sim::RunOptions runOptionsFor(const gait::Gait& gait, double duration_s,
                              double samplePeriod_s = 0.0);

/// The references a gait sends at each control step.
sim::ReferenceSchedule scheduleFor(const gait::Gait& gait, const robot::LegStateTable& table);

} // namespace gs::evaluation
