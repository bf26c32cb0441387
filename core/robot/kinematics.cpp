#include "robot/kinematics.h"
#include "common/units.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gs::robot {

namespace {

std::string describeTarget(int leg, const Eigen::Vector3d& p) {
    std::ostringstream s;
    s << "leg " << leg + 1 << ": foot target (" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
    return s.str();
}

} // namespace

Eigen::Vector3d radialDirection(const RobotDescription& robot, int leg, double coxa_rad) {
    const int side = robot.legs[leg].side;
    return {side * std::cos(coxa_rad), std::sin(coxa_rad), 0.0};
}

std::array<Eigen::Vector3d, 4> legPoints(const RobotDescription& robot, int leg,
                                         const LegAngles& a) {
    const Eigen::Vector3d hip = robot.legs[leg].hip_m;
    const Eigen::Vector3d u = radialDirection(robot, leg, a[0]);
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const double femurAbs = robot.neutral_deg[1] * kRadPerDeg + a[1];
    const double tibiaAbs = femurAbs + robot.neutral_deg[2] * kRadPerDeg + a[2];
    const Eigen::Vector3d femurJoint = hip + robot.coxa.length_m * u;
    const Eigen::Vector3d knee =
        femurJoint + robot.femur.length_m * (std::cos(femurAbs) * u + std::sin(femurAbs) * z);
    const Eigen::Vector3d foot =
        knee + robot.tibia.length_m * (std::cos(tibiaAbs) * u + std::sin(tibiaAbs) * z);
    return {hip, femurJoint, knee, foot};
}

Eigen::Vector3d footPosition(const RobotDescription& robot, int leg, const LegAngles& a) {
    return legPoints(robot, leg, a)[3];
}

bool withinRange(const RobotDescription& robot, const LegAngles& a) {
    for (int j = 0; j < 3; ++j) {
        const double deg = a[j] / kRadPerDeg;
        if (deg < robot.range_deg[j].min_deg - 1e-9 || deg > robot.range_deg[j].max_deg + 1e-9)
            return false;
    }
    return true;
}

LegAngles inverseKinematics(const RobotDescription& robot, int leg, const Eigen::Vector3d& foot) {
    if (leg < 0 || leg >= kLegs)
        throw IkError("no leg " + std::to_string(leg + 1) + " (legs are 1..6)");
    if (!foot.allFinite())
        throw IkError(describeTarget(leg, foot) + " is not finite");
    const int side = robot.legs[leg].side;
    const Eigen::Vector3d d = foot - robot.legs[leg].hip_m;
    const double horizontal = std::hypot(d.x(), d.y());
    if (horizontal < 1e-9)
        throw IkError(describeTarget(leg, foot) + " lies on the coxa axis");
    const double coxa = std::atan2(d.y(), side * d.x());
    const double radial = horizontal; // the foot lies in the leg plane by construction
    const double a = radial - robot.coxa.length_m;
    const double b = d.z();
    const double lf = robot.femur.length_m;
    const double lt = robot.tibia.length_m;
    const double reach = std::hypot(a, b);
    if (reach > lf + lt || reach < std::abs(lf - lt))
        throw IkError(describeTarget(leg, foot) + " is out of reach (distance " +
                      std::to_string(reach) + " m from the femur joint, reach " +
                      std::to_string(std::abs(lf - lt)) + ".." + std::to_string(lf + lt) + ")");
    const double cosKnee =
        std::clamp((reach * reach - lf * lf - lt * lt) / (2 * lf * lt), -1.0, 1.0);
    const double knee = -std::acos(cosKnee); // knee up: the tibia folds down
    const double femurAbs =
        std::atan2(b, a) - std::atan2(lt * std::sin(knee), lf + lt * std::cos(knee));
    LegAngles rel(coxa, femurAbs - robot.neutral_deg[1] * kRadPerDeg,
                  knee - robot.neutral_deg[2] * kRadPerDeg);
    if (!withinRange(robot, rel)) {
        std::ostringstream s;
        s << describeTarget(leg, foot) << " needs joint angles (" << rel[0] / kRadPerDeg << ", "
          << rel[1] / kRadPerDeg << ", " << rel[2] / kRadPerDeg
          << ") deg, outside the joint ranges";
        throw IkError(s.str());
    }
    return rel;
}

} // namespace gs::robot
