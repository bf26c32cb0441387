#include "robot/robot.h"
#include "common/error.h"

#include <cmath>

namespace gs::robot {

RobotDescription ragnoV1() {
    RobotDescription r;
    const char* names[kLegs] = {"R1", "R2", "R3", "L1", "L2", "L3"};
    const double ys[3] = {0.09, 0.0, -0.09};
    for (int leg = 0; leg < kLegs; ++leg) {
        const int side = leg < 3 ? 1 : -1;
        r.legs[leg].name = names[leg];
        r.legs[leg].side = side;
        r.legs[leg].hip_m = Eigen::Vector3d(side * 0.06, ys[leg % 3], 0.0);
    }
    return r;
}

namespace {

void requirePositive(const std::string& file, const std::string& key, double v) {
    if (!(v > 0) || !std::isfinite(v))
        throwInputError(file, key, "must be a positive number", std::to_string(v));
}

} // namespace

void validateRobot(const RobotDescription& r) {
    const std::string& f = r.sourceFile;
    for (int i = 0; i < 3; ++i)
        requirePositive(f, "trunk.size_m[" + std::to_string(i) + "]", r.trunkSize_m[i]);
    requirePositive(f, "trunk.mass_kg", r.trunkMass_kg);
    requirePositive(f, "links.section_m", r.linkSection_m);
    requirePositive(f, "links.coxa.length_m", r.coxa.length_m);
    requirePositive(f, "links.femur.length_m", r.femur.length_m);
    requirePositive(f, "links.tibia.length_m", r.tibia.length_m);
    requirePositive(f, "links.coxa.mass_kg", r.coxa.mass_kg);
    requirePositive(f, "links.femur.mass_kg", r.femur.mass_kg);
    requirePositive(f, "links.tibia.mass_kg", r.tibia.mass_kg);
    requirePositive(f, "servo.gain_per_s", r.servo.gain_per_s);
    requirePositive(f, "servo.omega_max_rad_s", r.servo.omega_max_rad_s);
    requirePositive(f, "servo.torque_limit_nm", r.servo.torque_limit_nm);
    requirePositive(f, "control_period_s", r.controlPeriod_s);
    requirePositive(f, "sim_step_s", r.simStep_s);
    if (r.simStep_s > r.controlPeriod_s)
        throwInputError(f, "sim_step_s", "must not exceed control_period_s",
                        std::to_string(r.simStep_s));
    requirePositive(f, "floor.mu", r.floorMu);
    requirePositive(f, "stand_height_m", r.standHeight_m);
    requirePositive(f, "leg_states.step_length_m", r.stepLength_m);
    requirePositive(f, "leg_states.lift_m", r.liftHeight_m);
    if (r.linkSection_m >= r.coxa.length_m + r.femur.length_m)
        throwInputError(f, "links.section_m", "link section larger than the links",
                        std::to_string(r.linkSection_m));
    const char* jointNames[3] = {"coxa", "femur", "tibia"};
    for (int j = 0; j < 3; ++j) {
        const auto& range = r.range_deg[j];
        if (!(range.min_deg < 0 && range.max_deg > 0))
            throwInputError(f, std::string("joint_limits_deg.") + jointNames[j],
                            "range must contain the neutral angle 0 (min < 0 < max)",
                            std::to_string(range.min_deg) + ".." + std::to_string(range.max_deg));
    }
    for (int leg = 0; leg < kLegs; ++leg) {
        const LegSpec& l = r.legs[leg];
        const std::string key = "legs[" + std::to_string(leg) + "]";
        if (l.side != 1 && l.side != -1)
            throwInputError(f, key + ".side", "must be \"right\" or \"left\"");
        if (!l.hip_m.allFinite())
            throwInputError(f, key + ".hip_m", "not a finite position");
        if (l.side * l.hip_m.x() <= 0)
            throwInputError(f, key + ".hip_m",
                            "a " + std::string(l.side > 0 ? "right" : "left") +
                                " leg's hip must lie on that side of the trunk (x " +
                                (l.side > 0 ? "> 0" : "< 0") + ")",
                            std::to_string(l.hip_m.x()));
        if (std::abs(l.hip_m.y()) > r.trunkSize_m.y() / 2 + 1e-9 ||
            std::abs(l.hip_m.x()) > r.trunkSize_m.x() / 2 + r.coxa.length_m)
            throwInputError(f, key + ".hip_m", "hip lies outside the trunk",
                            std::to_string(l.hip_m.x()) + ", " + std::to_string(l.hip_m.y()));
        for (int other = 0; other < leg; ++other)
            if ((r.legs[other].hip_m - l.hip_m).norm() < r.linkSection_m)
                throwInputError(f, key + ".hip_m",
                                "coincides with the hip of legs[" + std::to_string(other) + "]");
    }
    // Legs 1-3 must be on the right, front to rear; 4-6 their mirror: the leg numbering of
    // the gait rules depends on it.
    for (int leg = 0; leg < kLegs; ++leg) {
        const int expectedSide = leg < 3 ? 1 : -1;
        if (r.legs[leg].side != expectedSide)
            throwInputError(f, "legs[" + std::to_string(leg) + "].side",
                            std::string("legs 1-3 are the right legs and 4-6 the left legs; "
                                        "expected ") +
                                (expectedSide > 0 ? "right" : "left"));
    }
}

} // namespace gs::robot
