#pragma once
// The safety check of a gait before it goes to the robot: its references against the joint
// ranges and the servo speed, then a walk in the simulator (floor setup, settled neutral pose)
// judged by sim::runSchedule's feasibility (falls, torque saturation, self-collision,
// support) plus the static stability margin over the run.
#include "gait/gait.h"
#include "safety/reference_checks.h"
#include "safety/safety_report.h"
#include "sim/model.h"
#include "sim/run.h"

namespace gs::safety {

struct SafetyOptions {
    /// Simulated time; 0: the gait's cycle time Ts, at least two periods (so the jump from
    /// the last column back to the first is played too).
    double duration_s = 0;
    double samplePeriod_s = 0.01; // stability margin and torque peaks are sampled this often
    double maxLagSteps = 2.0;     // see ReferenceLimits
    /// The static stability margin may be negative this long at a stretch (feet touching down
    /// and lifting off) before it is an error; any negative margin is at least a warning.
    double unstableGrace_s = 0.1;
    sim::FeasibilityLimits limits;
    /// Called every sample (sim::RunOptions::progress: done/total simulation steps); false
    /// cancels (report.cancelled).
    ProgressCallback progress;
};

/// Simulated time the check uses for `gait` with `options`.
double checkDuration(const gait::Gait& gait, const SafetyOptions& options);

SafetyReport checkGait(const gait::Gait& gait, const sim::SimModel& model,
                       const SafetyOptions& options = {});

} // namespace gs::safety
