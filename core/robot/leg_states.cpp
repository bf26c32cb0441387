#include "robot/leg_states.h"

#include <cmath>

namespace gs::robot {

const char* legStateName(int state) {
    switch (state) {
    case 0:
        return "support neutral";
    case 1:
        return "support posterior";
    case 2:
        return "transfer posterior";
    case 3:
        return "transfer neutral";
    case 4:
        return "transfer anterior";
    case 5:
        return "support anterior";
    default:
        return "invalid";
    }
}

Eigen::Vector3d legStateFootTarget(const RobotDescription& robot, int leg, int state) {
    if (state < 0 || state >= kLegStateCount)
        throw IkError("leg " + std::to_string(leg + 1) + ": leg state " + std::to_string(state) +
                      " does not exist (states are 0..5)");
    const Eigen::Vector3d neutral = footPosition(robot, leg, LegAngles::Zero());
    const double half = robot.stepLength_m / 2;
    double dy = 0;
    if (state == 1 || state == 2)
        dy = -half;
    else if (state == 4 || state == 5)
        dy = half;
    const double dz = isSupport(state) ? 0.0 : robot.liftHeight_m;
    return neutral + Eigen::Vector3d(0, dy, dz);
}

Eigen::Vector3d legStateReferences_deg(const RobotDescription& robot, int leg, int state) {
    return inverseKinematics(robot, leg, legStateFootTarget(robot, leg, state)) * (180.0 / M_PI);
}

LegStateTable makeLegStateTable(const RobotDescription& robot) {
    LegStateTable table;
    for (int leg = 0; leg < kLegs; ++leg)
        for (int s = 0; s < kLegStateCount; ++s)
            table[leg][s] = legStateReferences_deg(robot, leg, s);
    return table;
}

JointArray referencesForStates(const LegStateTable& table, const std::array<int, kLegs>& states) {
    JointArray refs{};
    for (int leg = 0; leg < kLegs; ++leg)
        for (int j = 0; j < kJointsPerLeg; ++j)
            refs[jointIndex(leg, j)] = table[leg][states[leg]][j];
    return refs;
}

} // namespace gs::robot
