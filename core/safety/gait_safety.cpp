#include "safety/gait_safety.h"

#include "common/text.h"
#include "gait/validation.h"
#include "robot/leg_states.h"
#include "safety/support_polygon.h"
#include "sim/simulator.h"

#include <cmath>

namespace gs::safety {

namespace {

/// What the simulation shows besides runSchedule's verdict, sampled as it runs.
struct RunWatch {
    double minMargin_m = std::numeric_limits<double>::infinity();
    double minMarginAt_s = 0;
    double longestUnstable_s = 0, longestUnstableEnd_s = 0;
    double unstableSince_s = -1;
    std::array<double, robot::kJoints> peakTorque_nm{};
    std::array<double, robot::kJoints> peakTorqueAt_s{};
    double collisionAt_s = -1;

    void sample(const sim::Simulator& sim, const sim::FeasibilityLimits& limits, double period) {
        const sim::SensorFrame& s = sim.sensors();
        const double t = s.t_s;
        const double margin = stabilityMarginNow(sim, limits.groundClearance_m);
        if (margin < minMargin_m) {
            minMargin_m = margin;
            minMarginAt_s = t;
        }
        if (margin < 0) {
            if (unstableSince_s < 0)
                unstableSince_s = t - period;
            if (t - unstableSince_s > longestUnstable_s) {
                longestUnstable_s = t - unstableSince_s;
                longestUnstableEnd_s = t;
            }
        } else {
            unstableSince_s = -1;
        }
        for (int j = 0; j < robot::kJoints; ++j)
            if (std::abs(s.torque_nm[j]) > peakTorque_nm[j]) {
                peakTorque_nm[j] = std::abs(s.torque_nm[j]);
                peakTorqueAt_s[j] = t;
            }
        if (collisionAt_s < 0 && sim.selfCollision())
            collisionAt_s = t;
    }
};

Finding robotFinding(Severity severity, const char* check, double t_s, double tp, double value,
                     double limit, const std::string& unit, const std::string& message) {
    Finding f;
    f.severity = severity;
    f.check = check;
    f.time_s = t_s;
    f.step = t_s >= 0 ? static_cast<int>(std::floor(t_s / tp + 1e-9)) : -1;
    f.value = value;
    f.limit = limit;
    f.unit = unit;
    f.message = message;
    return f;
}

void judgeRun(const sim::RunResult& run, const RunWatch& watch, const sim::SimModel& model,
              const SafetyOptions& o, double tp, SafetyReport& report) {
    auto& out = report.findings;
    const double torqueLimit = model.robot.servo.torque_limit_nm;
    if (run.blewUp)
        out.push_back(robotFinding(Severity::Error, checks::kSimulation, -1, tp, NAN, NAN, "",
                                   "the simulation became unstable (non-finite or absurd state): "
                                   "the gait cannot be judged"));
    if (run.fell)
        out.push_back(robotFinding(Severity::Error, checks::kFall, run.fellAt_s, tp, NAN,
                                   o.limits.maxTilt_deg, "deg", sim::fallReason(run, o.limits)));
    if (run.selfCollision)
        out.push_back(robotFinding(Severity::Error, checks::kSelfCollision, watch.collisionAt_s, tp,
                                   NAN, NAN, "",
                                   "legs collide with each other (first seen at t = " +
                                       fixedDecimals(watch.collisionAt_s, 2) + " s)"));
    if (run.torqueSaturatedLong) {
        Finding f = robotFinding(
            Severity::Error, checks::kTorque, -1, tp, run.longestSaturation_s,
            o.limits.maxSaturation_s, "s",
            gait::jointLabel(run.saturatedJoint) + " stays at its torque limit (" +
                fixedDecimals(torqueLimit, 2) + " N m) for " +
                fixedDecimals(run.longestSaturation_s, 2) + " s at a stretch, longer than " +
                fixedDecimals(o.limits.maxSaturation_s, 2) + " s");
        f.joint = run.saturatedJoint;
        f.leg = run.saturatedJoint / robot::kJointsPerLeg;
        out.push_back(f);
    } else {
        int worst = 0;
        for (int j = 1; j < robot::kJoints; ++j)
            if (watch.peakTorque_nm[j] > watch.peakTorque_nm[worst])
                worst = j;
        const double peak = std::max(run.maxTorque_nm, watch.peakTorque_nm[worst]);
        if (peak >= o.limits.torqueSaturationFraction * torqueLimit) {
            Finding f = robotFinding(Severity::Warning, checks::kTorque,
                                     watch.peakTorqueAt_s[worst], tp, peak, torqueLimit, "N m",
                                     gait::jointLabel(worst) + " reaches its torque limit (" +
                                         fixedDecimals(peak, 2) + " of " +
                                         fixedDecimals(torqueLimit, 2) + " N m) for a moment");
            f.joint = worst;
            f.leg = worst / robot::kJointsPerLeg;
            out.push_back(f);
        }
    }
    const std::string support =
        sim::supportShortfall(run.minSupportLegs, o.limits, sim::SupportSource::Ground);
    if (!support.empty())
        out.push_back(robotFinding(Severity::Error, checks::kSupport, -1, tp, run.minSupportLegs,
                                   o.limits.minSupportLegs, "legs", support));
    if (std::isfinite(watch.minMargin_m) && watch.minMargin_m < 0) {
        const bool sustained = watch.longestUnstable_s > o.unstableGrace_s + 1e-9;
        out.push_back(robotFinding(
            sustained ? Severity::Error : Severity::Warning, checks::kStaticStability,
            watch.minMarginAt_s, tp, watch.minMargin_m, 0.0, "m",
            "the centre of mass leaves the support polygon by " +
                fixedDecimals(-watch.minMargin_m * 1000, 1) + " mm at t = " +
                fixedDecimals(watch.minMarginAt_s, 2) + " s (statically unstable for " +
                fixedDecimals(watch.longestUnstable_s, 2) + " s at a stretch" +
                (sustained
                     ? ")"
                     : ", brief: allowed up to " + fixedDecimals(o.unstableGrace_s, 2) + " s)")));
    } else if (std::isinf(watch.minMargin_m) && watch.minMargin_m < 0) {
        out.push_back(robotFinding(
            Severity::Error, checks::kStaticStability, watch.minMarginAt_s, tp, NAN, 0.0, "m",
            "no foot is on the ground at t = " + fixedDecimals(watch.minMarginAt_s, 2) + " s"));
    }
}

} // namespace

double checkDuration(const gait::Gait& gait, const SafetyOptions& options) {
    if (options.duration_s > 0)
        return options.duration_s;
    return std::max(gait.cycleTime_s(), 2.0 * gait.period() * gait.controlPeriod_s);
}

SafetyReport checkGait(const gait::Gait& gait, const sim::SimModel& model, const SafetyOptions& o) {
    SafetyReport report;
    report.gaitName = gait.name;
    report.modelName = model.name;
    report.duration_s = checkDuration(gait, o);
    const double tp = model.robot.controlPeriod_s;
    report.controlSteps = static_cast<int>(std::ceil(report.duration_s / tp - 1e-9));

    const robot::LegStateTable table = robot::makeLegStateTable(model.robot);
    std::vector<robot::JointArray> steps;
    for (int k = 0; k < report.controlSteps; ++k)
        steps.push_back(gait.referencesAt(k, table));
    ReferenceLimits limits;
    limits.omegaMax_rad_s = model.base.omegaMax_rad_s;
    limits.controlPeriod_s = tp;
    limits.maxLagSteps = o.maxLagSteps;
    ReferenceCheck refs = checkReferences(steps, model.robot, limits);
    report.findings = std::move(refs.findings);
    report.maxJointSpeed_deg_s = refs.maxJointSpeed_deg_s;
    const std::string gridSupport =
        sim::supportShortfall(gait.minSupportLegs(), o.limits, sim::SupportSource::GaitGrid);
    if (!gridSupport.empty())
        report.findings.push_back(robotFinding(Severity::Error, checks::kSupport, -1, tp,
                                               gait.minSupportLegs(), o.limits.minSupportLegs,
                                               "legs", gridSupport));

    sim::Simulator sim(model, sim::Setup::Floor);
    RunWatch watch;
    sim::RunOptions run;
    run.duration_s = report.duration_s;
    run.samplePeriod_s = o.samplePeriod_s;
    run.limits = o.limits;
    run.progress = [&](const Progress& p) {
        watch.sample(sim, o.limits, o.samplePeriod_s);
        return reportProgress(o.progress, p);
    };
    const sim::RunResult result = sim::runSchedule(
        sim, [&](int k) { return gait.referencesAt(k, table); }, run);
    report.cancelled = result.cancelled;
    report.maxTorque_nm = result.maxTorque_nm;
    report.minStabilityMargin_m = watch.minMargin_m;
    judgeRun(result, watch, model, o, tp, report);
    return report;
}

} // namespace gs::safety
