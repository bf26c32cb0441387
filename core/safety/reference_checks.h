#pragma once
// Checks of the references alone, before any simulation: every reference inside the robot's
// joint ranges, and the speed that consecutive references (one per control step Tp) ask of
// each servo against its ω_max. One finding per joint and check, at its worst step.
//
// A jump a little beyond ω_max·Tp is common in good gaits (the bundled tripod asks 252 deg/s
// of femurs that do 229): the servo then reaches the reference a few milliseconds into the
// next step. That is a warning. A jump the servo needs more than `maxLagSteps` control
// periods for means the joint falls behind the gait: an error.
#include "robot/robot.h"
#include "safety/safety_report.h"

#include <vector>

namespace gs::safety {

struct ReferenceLimits {
    double omegaMax_rad_s = 4.0;
    double controlPeriod_s = 0.1;
    /// Error when a jump needs more than this many control periods at ω_max (warning above 1).
    double maxLagSteps = 2.0;
};

struct ReferenceCheck {
    std::vector<Finding> findings;
    double maxJointSpeed_deg_s = 0;
};

/// `steps_deg[k]`: the references of control step k. `start_deg`: the pose the robot is in
/// before step 0 (its neutral pose: all zero), so the first jump is checked too.
ReferenceCheck checkReferences(const std::vector<robot::JointArray>& steps_deg,
                               const robot::RobotDescription& robot, const ReferenceLimits& limits,
                               const robot::JointArray& start_deg = {});

} // namespace gs::safety
