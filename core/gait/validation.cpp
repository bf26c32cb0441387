#include "gait/validation.h"
#include "common/error.h"

#include <cmath>
#include <sstream>

namespace gs::gait {

namespace {

constexpr int kMaxSteps = 100000;
constexpr double kRuleTolerance_deg = 1e-6;
constexpr double kRangeTolerance_deg = 1e-9;

std::string cellKey(const char* array, size_t row, size_t column) {
    return std::string(array) + "[" + std::to_string(row) + "][" + std::to_string(column) + "]";
}

std::string number(double v) {
    std::ostringstream ss;
    ss.precision(12);
    ss << v;
    return ss.str();
}

void checkShape(const Gait& gait, const std::string& source) {
    if (gait.steps < 1 || gait.steps > kMaxSteps)
        throwInputError(source, "steps", "must be 1.." + std::to_string(kMaxSteps),
                        std::to_string(gait.steps));
    if (!std::isfinite(gait.controlPeriod_s) || !(gait.controlPeriod_s > 0))
        throwInputError(source, "control_period_s", "must be a positive number of seconds",
                        number(gait.controlPeriod_s));
    if (gait.rules.periodic && (gait.cycleLength < 2 || gait.cycleLength > gait.steps))
        throwInputError(source, "rules.cycle_length",
                        "must be 2..steps (" + std::to_string(gait.steps) + ")",
                        std::to_string(gait.cycleLength));
    if (!gait.rules.periodic && gait.cycleLength != gait.steps)
        throwInputError(source, "rules.cycle_length",
                        "a non-periodic gait plays all its steps (" + std::to_string(gait.steps) +
                            ")",
                        std::to_string(gait.cycleLength));
    const size_t n = static_cast<size_t>(gait.steps);
    if (gait.encoding == Encoding::Discrete) {
        for (size_t leg = 0; leg < robot::kLegs; ++leg)
            if (gait.states[leg].size() != n)
                throwInputError(source, "legs[" + std::to_string(leg) + "]",
                                "expected " + std::to_string(n) + " states (steps)",
                                std::to_string(gait.states[leg].size()) + " states");
    } else if (gait.refs_deg.size() != n) {
        throwInputError(source, "references_deg", "expected " + std::to_string(n) + " rows (steps)",
                        std::to_string(gait.refs_deg.size()) + " rows");
    }
}

void checkValues(const Gait& gait, const std::string& source, const JointRanges& ranges) {
    const size_t n = static_cast<size_t>(gait.steps);
    if (gait.encoding == Encoding::Discrete) {
        for (size_t leg = 0; leg < robot::kLegs; ++leg)
            for (size_t c = 0; c < n; ++c) {
                const int s = gait.states[leg][c];
                if (s < 0 || s >= robot::kLegStateCount)
                    throwInputError(source, cellKey("legs", leg, c),
                                    "leg state must be 0..5 (leg " + std::to_string(leg + 1) +
                                        ", step " + std::to_string(c) + ")",
                                    std::to_string(s));
            }
        return;
    }
    for (size_t c = 0; c < n; ++c)
        for (size_t j = 0; j < robot::kJoints; ++j) {
            const double v = gait.refs_deg[c][j];
            const robot::JointRange& r = ranges[j % robot::kJointsPerLeg];
            if (!std::isfinite(v))
                throwInputError(source, cellKey("references_deg", c, j),
                                "reference is not a finite number (" +
                                    jointLabel(static_cast<int>(j)) + ")",
                                number(v));
            if (v < r.min_deg - kRangeTolerance_deg || v > r.max_deg + kRangeTolerance_deg)
                throwInputError(source, cellKey("references_deg", c, j),
                                jointLabel(static_cast<int>(j)) +
                                    " reference outside the joint range " + number(r.min_deg) +
                                    ".." + number(r.max_deg) + " deg",
                                number(v));
        }
}

void checkRules(const Gait& gait, const std::string& source) {
    const int p = gait.period();
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        const LegDerivation d = legDerivation(gait.rules, leg);
        if (d.source < 0)
            continue;
        const std::string what =
            std::string(d.rule) + " rule: leg " + std::to_string(leg + 1) +
            (d.shifted ? " must be the 180 deg phase shift of leg " : " must equal leg ") +
            std::to_string(d.root + 1);
        for (int c = 0; c < p; ++c) {
            const size_t l = static_cast<size_t>(leg), cc = static_cast<size_t>(c);
            if (gait.encoding == Encoding::Discrete) {
                const int expected = gait.stateAt(leg, c);
                if (gait.states[l][cc] != expected)
                    throwInputError(source, cellKey("legs", l, cc),
                                    what + " (expected " + std::to_string(expected) + " at step " +
                                        std::to_string(c) + ")",
                                    std::to_string(gait.states[l][cc]));
                continue;
            }
            for (int j = 0; j < robot::kJointsPerLeg; ++j) {
                const int joint = robot::jointIndex(leg, j);
                const double expected = gait.refAt_deg(joint, c);
                const double actual = gait.refs_deg[cc][static_cast<size_t>(joint)];
                if (std::abs(actual - expected) > kRuleTolerance_deg)
                    throwInputError(
                        source, cellKey("references_deg", cc, static_cast<size_t>(joint)),
                        what +
                            (d.shifted ? " delayed by " + std::to_string(p / 2) + " steps"
                                       : std::string()) +
                            " (" + jointLabel(joint) + ", expected " + number(expected) + ")",
                        number(actual));
            }
        }
    }
}

} // namespace

JointRanges defaultJointRanges() {
    return robot::RobotDescription{}.range_deg;
}

std::string jointLabel(int joint) {
    static const char* names[] = {"coxa", "femur", "tibia"};
    return "leg " + std::to_string(joint / robot::kJointsPerLeg + 1) + " " +
           names[joint % robot::kJointsPerLeg];
}

void validateGait(const Gait& gait, const std::string& source, const JointRanges& ranges) {
    checkShape(gait, source);
    checkValues(gait, source, ranges);
    checkRules(gait, source);
}

} // namespace gs::gait
