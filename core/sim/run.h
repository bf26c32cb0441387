#pragma once
// Runs the simulator through a schedule of references held for one control period each, and
// judges the run the way the paper's learner needs: distance, speed and feasibility.
// RunResult is the one result type of a gait run (the simulator, the gait evaluator, the
// studio); the EA keeps a compact copy of it per phenotype (evo::FitnessResult).
#include "common/progress.h"
#include "sim/recorder.h"

#include <functional>
#include <string>
#include <vector>

namespace gs::sim {

/// The 18 references (degrees relative to neutral) for control step `index`.
using ReferenceSchedule = std::function<robot::JointArray(int index)>;

struct FeasibilityLimits {
    double maxTilt_deg = 35.0;              // trunk roll or pitch beyond this is a fall
    double torqueSaturationFraction = 0.98; // |τ| above this share of the limit is "at the limit"
    double maxSaturation_s = 0.25;          // ... for longer than this, continuously
    int minSupportLegs = 3;
    // A leg supports in a control step if its foot is within groundClearance_m of the floor
    // for at least this share of the step. (Contact alone flickers: a hexapod on a rigid
    // floor rocks between subsets of its feet.)
    double groundClearance_m = 0.003;
    double supportShare = 0.5;
};

/// The fall test (runSchedule, the safety check): the trunk touches the floor or its roll or
/// pitch exceeds limits.maxTilt_deg.
bool hasFallen(const SensorFrame& sensors, const FeasibilityLimits& limits);

enum class SupportSource {
    Ground,   // feet measured on the ground in a simulation
    GaitGrid, // legs in a support state in the gait's grid (discrete gaits)
};
/// The message for a run or gait grid with fewer than limits.minSupportLegs legs in support
/// in some control step; empty when `legs` is enough (or unknown, < 0).
std::string supportShortfall(int legs, const FeasibilityLimits& limits, SupportSource source);

struct RunOptions {
    double duration_s = 1.6;     // Ts
    double samplePeriod_s = 0.0; // > 0: record a trace at this period
    FeasibilityLimits limits;
    /// The fewest legs in support over the gait grid's control steps (discrete gaits), judged
    /// with the run; -1: no grid (continuous gaits, raw schedules).
    int gridMinSupportLegs = -1;
    /// Called after every sample (or every control step without a trace): done/total are
    /// simulation steps, fraction the share of duration_s simulated; false cancels.
    ProgressCallback progress;
};

struct RunResult {
    double distance_m = 0; // forward (+y) displacement of the trunk at the end
    double lateral_m = 0;
    double speed_mps = 0; // distance / duration (paper: F = y(Ts)/Ts)
    double yaw_deg = 0;
    bool fell = false;
    double fellAt_s = -1;      // when the trunk first touched the floor or tilted too far
    double trunkContact_s = 0; // how long the trunk touched the floor in all
    bool blewUp = false;
    bool selfCollision = false;
    bool torqueSaturatedLong = false;
    int saturatedJoint = -1; // the joint that stayed at its torque limit longest
    double longestSaturation_s = 0;
    int minSupportLegs = 6;      // fewest legs on the ground over the control steps
    int gridMinSupportLegs = -1; // RunOptions::gridMinSupportLegs
    double maxTorque_nm = 0;
    /// Decided here only (judged once for every user: the EA, the studio, the safety check):
    /// no reason below and not cancelled.
    bool feasible = true;
    bool cancelled = false;
    std::vector<std::string> reasons; // why it is not feasible, one line each
    /// What a user should know that does not make the run infeasible: the run's timing was
    /// rounded, or a limit was nearly reached (tilt, torque saturation), or the robot turned.
    std::vector<std::string> warnings;
    double maxTilt_deg = 0; // largest trunk roll/pitch magnitude (tilt of its z axis)
    /// What selection sees (evaluation::fitnessOf); set by the gait evaluator, 0 otherwise.
    double fitness = 0;
    std::vector<TraceSample> trace; // when samplePeriod_s > 0
    long steps = 0;
};

/// Resets the simulator to its settled state and runs `schedule` for options.duration_s.
/// Every control step is judged for support, the last one included. Throws gs::InputError
/// (key "duration") when options.duration_s is not a positive number.
RunResult runSchedule(Simulator& sim, const ReferenceSchedule& schedule, const RunOptions& options);

/// Why a run that fell is infeasible, with when and how: trunk contact (for how long in all) or
/// a tilt past limits.maxTilt_deg.
std::string fallReason(const RunResult& run, const FeasibilityLimits& limits);

} // namespace gs::sim
