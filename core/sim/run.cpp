#include "sim/run.h"
#include "sim/effects/registry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gs::sim {

RunResult runSchedule(Simulator& sim, const ReferenceSchedule& schedule, const RunOptions& opt) {
    sim.reset();
    RunResult r;
    const SimModel& model = sim.model();
    const double h = sim.step_s();
    const double tp = model.robot.controlPeriod_s;
    const long totalSteps = std::lround(opt.duration_s / h);
    const long stepsPerControl = std::max(1L, std::lround(tp / h));
    const long stepsPerSample =
        opt.samplePeriod_s > 0 ? std::max(1L, std::lround(opt.samplePeriod_s / h)) : 0;
    const double cosTilt = std::cos(opt.limits.maxTilt_deg * M_PI / 180.0);

    TraceRecorder recorder(sim);
    robot::JointArray refs = schedule(0);
    sim.setReferences(refs);
    if (stepsPerSample > 0)
        r.trace.push_back(recorder.sample(refs));

    robot::JointArray saturatedFor{};
    robot::JointArray torqueLimit;
    for (int j = 0; j < robot::kJoints; ++j)
        torqueLimit[j] = servoTorqueLimit_nm(model, j);
    std::array<int, robot::kLegs> contactSteps{};
    const bool floor = sim.setup() == Setup::Floor;

    for (long i = 0; i < totalSteps; ++i) {
        if (i > 0 && i % stepsPerControl == 0) {
            if (floor) {
                int support = 0;
                for (int c : contactSteps)
                    support += c >= opt.limits.supportShare * stepsPerControl;
                r.minSupportLegs = std::min(r.minSupportLegs, support);
            }
            contactSteps.fill(0);
            refs = schedule(static_cast<int>(i / stepsPerControl));
            sim.setReferences(refs);
            if (!stepsPerSample && opt.progress && !opt.progress(sim.time_s())) {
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
        const SensorFrame& s = sim.sensors();
        if (stepsPerSample > 0) {
            recorder.afterStep();
            if ((i + 1) % stepsPerSample == 0) {
                r.trace.push_back(recorder.sample(refs));
                if (opt.progress && !opt.progress(sim.time_s())) {
                    r.cancelled = true;
                    break;
                }
            }
        }
        for (int leg = 0; leg < robot::kLegs; ++leg)
            contactSteps[leg] += s.foot_world_m[leg].z() < opt.limits.groundClearance_m;
        if (floor && (s.trunkTouchesFloor || s.trunkRot(2, 2) < cosTilt))
            r.fell = true;
        for (int j = 0; j < robot::kJoints; ++j) {
            const double tau = std::abs(s.torque_nm[j]);
            r.maxTorque_nm = std::max(r.maxTorque_nm, tau);
            if (tau >= opt.limits.torqueSaturationFraction * torqueLimit[j]) {
                saturatedFor[j] += h;
                if (saturatedFor[j] > r.longestSaturation_s) {
                    r.longestSaturation_s = saturatedFor[j];
                    r.saturatedJoint = j;
                }
            } else {
                saturatedFor[j] = 0;
            }
        }
    }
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
        reason("the robot fell (trunk touched the floor or tilted past " +
               std::to_string(static_cast<int>(opt.limits.maxTilt_deg)) + " deg)");
    if (r.selfCollision)
        reason("legs collided with each other");
    if (r.torqueSaturatedLong) {
        std::ostringstream s;
        s << "joint " << r.saturatedJoint / 3 + 1 << "." << r.saturatedJoint % 3 + 1
          << " stayed at its torque limit for " << r.longestSaturation_s << " s";
        reason(s.str());
    }
    if (floor && r.minSupportLegs < opt.limits.minSupportLegs)
        reason("only " + std::to_string(r.minSupportLegs) +
               " legs on the ground in some control step");
    r.feasible = r.reasons.empty() && !r.cancelled;
    return r;
}

} // namespace gs::sim
