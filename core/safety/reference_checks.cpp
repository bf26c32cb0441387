#include "safety/reference_checks.h"

#include "common/text.h"
#include "gait/validation.h"

#include <cmath>

namespace gs::safety {

namespace {

/// The worst step of one joint for one check, and how many steps broke the limit.
struct Worst {
    double excess = 0; // how far beyond the limit (0: within)
    double value = 0;
    double limit = 0;
    int step = -1;
    int count = 0;
    void offer(double candidateExcess, double v, double l, int k) {
        if (candidateExcess <= 0)
            return;
        ++count;
        if (candidateExcess > excess) {
            excess = candidateExcess;
            value = v;
            limit = l;
            step = k;
        }
    }
};

} // namespace

ReferenceCheck checkReferences(const std::vector<robot::JointArray>& steps_deg,
                               const robot::RobotDescription& robot, const ReferenceLimits& limits,
                               const robot::JointArray& start_deg) {
    ReferenceCheck out;
    const double tp = limits.controlPeriod_s;
    const double omegaMax_deg_s = limits.omegaMax_rad_s * 180.0 / M_PI;
    const double errorSpeed_deg_s = limits.maxLagSteps * omegaMax_deg_s;
    std::array<Worst, robot::kJoints> range{}, tooFast{}, lagging{};
    for (size_t k = 0; k < steps_deg.size(); ++k) {
        const robot::JointArray& refs = steps_deg[k];
        const robot::JointArray& before = k == 0 ? start_deg : steps_deg[k - 1];
        for (int j = 0; j < robot::kJoints; ++j) {
            const robot::JointRange& r = robot.range_deg[j % robot::kJointsPerLeg];
            const double v = refs[j];
            const int step = static_cast<int>(k);
            if (!std::isfinite(v)) {
                range[j].offer(1e9, v, r.max_deg, step);
                continue;
            }
            if (v > r.max_deg)
                range[j].offer(v - r.max_deg, v, r.max_deg, step);
            else if (v < r.min_deg)
                range[j].offer(r.min_deg - v, v, r.min_deg, step);
            const double speed = std::abs(v - before[j]) / tp;
            out.maxJointSpeed_deg_s = std::max(out.maxJointSpeed_deg_s, speed);
            tooFast[j].offer(speed - errorSpeed_deg_s, speed, errorSpeed_deg_s, step);
            lagging[j].offer(speed - omegaMax_deg_s, speed, omegaMax_deg_s, step);
        }
    }
    for (int j = 0; j < robot::kJoints; ++j) {
        const std::string joint = gait::jointLabel(j);
        const auto finding = [&](Severity severity, const char* check, const Worst& w,
                                 const std::string& unit, const std::string& message) {
            Finding f;
            f.severity = severity;
            f.check = check;
            f.leg = j / robot::kJointsPerLeg;
            f.joint = j;
            f.step = w.step;
            f.time_s = w.step * tp;
            f.value = w.value;
            f.limit = w.limit;
            f.unit = unit;
            f.message = message;
            out.findings.push_back(f);
        };
        const robot::JointRange& r = robot.range_deg[j % robot::kJointsPerLeg];
        if (range[j].step >= 0)
            finding(Severity::Error, checks::kJointRange, range[j], "deg",
                    joint + " reference " + fixedDecimals(range[j].value, 1) + " deg at step " +
                        std::to_string(range[j].step) + " is outside its range " +
                        fixedDecimals(r.min_deg, 1) + ".." + fixedDecimals(r.max_deg, 1) +
                        " deg (" + std::to_string(range[j].count) + " step(s) out of range)");
        if (tooFast[j].step >= 0)
            finding(Severity::Error, checks::kJointSpeed, tooFast[j], "deg/s",
                    joint + " is asked to move " + fixedDecimals(tooFast[j].value * tp, 1) +
                        " deg in one control step at step " + std::to_string(tooFast[j].step) +
                        " (" + fixedDecimals(tooFast[j].value, 0) + " deg/s): the servo (" +
                        fixedDecimals(omegaMax_deg_s, 0) + " deg/s) needs " +
                        fixedDecimals(tooFast[j].value / omegaMax_deg_s, 1) +
                        " control steps for it, at most " + fixedDecimals(limits.maxLagSteps, 1) +
                        " allowed (" + std::to_string(tooFast[j].count) + " step(s) too fast)");
        else if (lagging[j].step >= 0)
            finding(Severity::Warning, checks::kJointSpeed, lagging[j], "deg/s",
                    joint + " is asked for " + fixedDecimals(lagging[j].value, 0) +
                        " deg/s at step " + std::to_string(lagging[j].step) +
                        ", more than the servo's " + fixedDecimals(omegaMax_deg_s, 0) +
                        " deg/s: it reaches the reference late (" +
                        std::to_string(lagging[j].count) + " step(s))");
    }
    return out;
}

} // namespace gs::safety
