#include "sim/run.h"
#include "sim/effects/registry.h"

#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gs::sim {

bool hasFallen(const SensorFrame& s, const FeasibilityLimits& limits) {
    return s.trunkTouchesFloor || s.trunkRot(2, 2) < std::cos(limits.maxTilt_deg * M_PI / 180.0);
}

std::string supportShortfall(int legs, const FeasibilityLimits& limits, SupportSource source) {
    if (legs < 0 || legs >= limits.minSupportLegs)
        return {};
    const std::string need = " (at least " + std::to_string(limits.minSupportLegs) + " needed)";
    if (source == SupportSource::GaitGrid)
        return "the gait grid has a control step with only " + std::to_string(legs) +
               " legs in support" + need;
    return "only " + std::to_string(legs) + " legs on the ground in some control step" + need;
}

namespace {

robot::JointArray torqueLimits(const SimModel& model) {
    robot::JointArray torqueLimit;
    for (int j = 0; j < robot::kJoints; ++j)
        torqueLimit[j] = servoTorqueLimit_nm(model, j);
    return torqueLimit;
}

/// What runSchedule watches step by step: falls, torque saturation and the legs in support
/// of each control step.
class RunMonitor {
public:
    RunMonitor(const SimModel& model, const FeasibilityLimits& limits, double h, bool floor)
        : limits_(limits), h_(h), floor_(floor), torqueLimit_(torqueLimits(model)) {}

    void afterStep(const SensorFrame& s, RunResult& r) {
        ++stepsInControl_;
        for (int leg = 0; leg < robot::kLegs; ++leg)
            contactSteps_[leg] += s.foot_world_m[leg].z() < limits_.groundClearance_m;
        if (floor_ && s.trunkTouchesFloor)
            r.trunkContact_s += h_;
        if (floor_ && !r.fell && hasFallen(s, limits_)) {
            r.fell = true;
            r.fellAt_s = static_cast<double>(r.steps) * h_;
        }
        minUpright_ = std::min(minUpright_, s.trunkRot(2, 2));
        for (int j = 0; j < robot::kJoints; ++j) {
            const double tau = std::abs(s.torque_nm[j]);
            r.maxTorque_nm = std::max(r.maxTorque_nm, tau);
            if (tau >= limits_.torqueSaturationFraction * torqueLimit_[j]) {
                saturatedFor_[j] += h_;
                if (saturatedFor_[j] > r.longestSaturation_s) {
                    r.longestSaturation_s = saturatedFor_[j];
                    r.saturatedJoint = j;
                }
            } else {
                saturatedFor_[j] = 0;
            }
        }
    }

    /// Counts the legs that supported the control step just played (also the last one, and
    /// a last step cut short by the duration: the share is of the steps it had).
    void closeControlStep(RunResult& r) {
        if (floor_ && stepsInControl_ > 0) {
            int support = 0;
            for (int c : contactSteps_)
                support += c >= limits_.supportShare * static_cast<double>(stepsInControl_);
            r.minSupportLegs = std::min(r.minSupportLegs, support);
        }
        contactSteps_.fill(0);
        stepsInControl_ = 0;
    }

    double maxTilt_deg() const {
        return std::acos(std::clamp(minUpright_, -1.0, 1.0)) * 180.0 / M_PI;
    }

private:
    const FeasibilityLimits& limits_;
    double h_;
    bool floor_;
    robot::JointArray torqueLimit_;
    robot::JointArray saturatedFor_{};
    std::array<int, robot::kLegs> contactSteps_{};
    long stepsInControl_ = 0;
    double minUpright_ = 1.0; // smallest z component of the trunk's z axis
};

// Warnings past these shares of a limit: close enough that a slightly different robot may
// cross it.
constexpr double kNearLimitShare = 0.8;
constexpr double kTurnWarning_deg = 15.0;

std::string formatted(double v, int precision = 3) {
    std::ostringstream s;
    s.precision(precision);
    s << v;
    return s.str();
}

/// The run's timing as asked against as simulated (whole steps and control periods).
void timingWarnings(const RunOptions& opt, double h, double controlPeriod_s, RunResult& r) {
    const long steps = std::max(1L, std::lround(opt.duration_s / h));
    if (std::abs(static_cast<double>(steps) * h - opt.duration_s) > 1e-9)
        r.warnings.push_back("the simulated time " + formatted(opt.duration_s) +
                             " s is not a whole number of " + formatted(h) + " s steps: " +
                             formatted(static_cast<double>(steps) * h) + " s were simulated");
    if (opt.samplePeriod_s > 0) {
        const long per = std::max(1L, std::lround(opt.samplePeriod_s / h));
        if (std::abs(static_cast<double>(per) * h - opt.samplePeriod_s) > 1e-9)
            r.warnings.push_back("the trace's sample period " + formatted(opt.samplePeriod_s) +
                                 " s was rounded to " + formatted(static_cast<double>(per) * h) +
                                 " s (a whole number of steps)");
    }
    const double periods = opt.duration_s / controlPeriod_s;
    if (std::abs(periods - std::round(periods)) > 1e-6)
        r.warnings.push_back("the run ends inside control step " +
                             std::to_string(static_cast<long>(periods) + 1) +
                             "; that step's support is judged on the share it had");
}

/// Limits nearly reached, and a robot that turned (its distance is measured along +y).
void marginWarnings(const RunOptions& opt, bool floor, RunResult& r) {
    const FeasibilityLimits& l = opt.limits;
    if (floor && !r.fell && r.maxTilt_deg > kNearLimitShare * l.maxTilt_deg)
        r.warnings.push_back("the trunk tilted by up to " + formatted(r.maxTilt_deg) +
                             " deg, near the fall limit of " + formatted(l.maxTilt_deg) + " deg");
    if (!r.torqueSaturatedLong && r.saturatedJoint >= 0 &&
        r.longestSaturation_s > kNearLimitShare * l.maxSaturation_s)
        r.warnings.push_back("joint " + std::to_string(r.saturatedJoint / 3 + 1) + "." +
                             std::to_string(r.saturatedJoint % 3 + 1) +
                             " stayed at its torque limit for " + formatted(r.longestSaturation_s) +
                             " s, near the " + formatted(l.maxSaturation_s) +
                             " s that make a run infeasible");
    if (floor && std::abs(r.yaw_deg) > kTurnWarning_deg)
        r.warnings.push_back("the robot turned by " + formatted(r.yaw_deg) +
                             " deg; distance and speed are measured along the start heading");
}

void judge(Simulator& sim, const RunOptions& opt, bool floor, RunResult& r) {
    if (!floor)
        r.minSupportLegs = 0;
    const SensorFrame& end = sim.sensors();
    r.distance_m = end.trunkPos_m.y();
    r.lateral_m = end.trunkPos_m.x();
    r.speed_mps = r.distance_m / opt.duration_s;
    r.yaw_deg = rollPitchYaw_deg(end.trunkRot).z();
    r.selfCollision = sim.selfCollision();
    r.torqueSaturatedLong = r.longestSaturation_s > opt.limits.maxSaturation_s;

    auto reason = [&](const std::string& s) { r.reasons.push_back(s); };
    if (r.blewUp)
        reason("the simulation became unstable (non-finite or absurd state)");
    if (r.fell)
        reason(fallReason(r, opt.limits));
    if (r.selfCollision)
        reason("legs collided with each other");
    if (r.torqueSaturatedLong) {
        std::ostringstream s;
        s << "joint " << r.saturatedJoint / 3 + 1 << "." << r.saturatedJoint % 3 + 1
          << " stayed at its torque limit for " << r.longestSaturation_s << " s";
        reason(s.str());
    }
    if (floor) {
        const std::string support =
            supportShortfall(r.minSupportLegs, opt.limits, SupportSource::Ground);
        if (!support.empty())
            reason(support);
    }
    r.gridMinSupportLegs = opt.gridMinSupportLegs;
    const std::string grid =
        supportShortfall(r.gridMinSupportLegs, opt.limits, SupportSource::GaitGrid);
    if (!grid.empty())
        reason(grid);
    r.feasible = r.reasons.empty() && !r.cancelled;
    marginWarnings(opt, floor, r);
}

Progress runProgress(long steps, long totalSteps) {
    Progress p;
    p.stage = "simulating";
    p.done = steps;
    p.total = totalSteps;
    p.fraction = fractionOf(steps, totalSteps);
    return p;
}

} // namespace

// A trunk that brushes the floor for a few milliseconds and one that lies on it are both a
// fall; the reason tells them apart.
std::string fallReason(const RunResult& r, const FeasibilityLimits& l) {
    const std::string tilt = std::to_string(static_cast<int>(l.maxTilt_deg)) + " deg";
    const std::string at = "the robot fell at " + formatted(r.fellAt_s) + " s: ";
    if (r.trunkContact_s <= 0)
        return at + "the trunk tilted past " + tilt;
    return at + "the trunk touched the floor (" + formatted(r.trunkContact_s) +
           " s of contact in all)" +
           (r.maxTilt_deg > l.maxTilt_deg ? " and tilted past " + tilt : std::string());
}

RunResult runSchedule(Simulator& sim, const ReferenceSchedule& schedule, const RunOptions& opt) {
    if (!std::isfinite(opt.duration_s) || opt.duration_s <= 0)
        throwInputError("", "duration", "the simulated time must be a positive number of seconds",
                        std::to_string(opt.duration_s));
    sim.reset();
    RunResult r;
    const double h = sim.step_s();
    const long totalSteps = std::max(1L, std::lround(opt.duration_s / h));
    const long stepsPerControl = std::max(1L, std::lround(sim.model().robot.controlPeriod_s / h));
    const long stepsPerSample =
        opt.samplePeriod_s > 0 ? std::max(1L, std::lround(opt.samplePeriod_s / h)) : 0;
    const bool floor = sim.setup() == Setup::Floor;

    TraceRecorder recorder(sim);
    robot::JointArray refs = schedule(0);
    sim.setReferences(refs);
    if (stepsPerSample > 0)
        r.trace.push_back(recorder.sample(refs));
    RunMonitor monitor(sim.model(), opt.limits, h, floor);

    for (long i = 0; i < totalSteps; ++i) {
        if (i > 0 && i % stepsPerControl == 0) {
            monitor.closeControlStep(r);
            refs = schedule(static_cast<int>(i / stepsPerControl));
            sim.setReferences(refs);
            if (!stepsPerSample && !reportProgress(opt.progress, runProgress(i, totalSteps))) {
                r.cancelled = true;
                break;
            }
        }
        sim.step();
        ++r.steps;
        if (sim.blewUp()) {
            r.blewUp = true;
            break;
        }
        if (stepsPerSample > 0) {
            recorder.afterStep();
            if ((i + 1) % stepsPerSample == 0) {
                r.trace.push_back(recorder.sample(refs));
                if (!reportProgress(opt.progress, runProgress(i + 1, totalSteps))) {
                    r.cancelled = true;
                    break;
                }
            }
        }
        monitor.afterStep(sim.sensors(), r);
    }
    if (!r.cancelled && !r.blewUp)
        monitor.closeControlStep(r); // the last control step is judged too
    r.maxTilt_deg = monitor.maxTilt_deg();
    timingWarnings(opt, h, sim.model().robot.controlPeriod_s, r);
    judge(sim, opt, floor, r);
    return r;
}

} // namespace gs::sim
