#pragma once
// The six discrete leg states of the paper (Fig. 7) and their joint references.
#include "robot/kinematics.h"

#include <array>

namespace gs::robot {

enum class LegState : int {
    SupportNeutral = 0,
    SupportPosterior = 1,
    TransferPosterior = 2,
    TransferNeutral = 3,
    TransferAnterior = 4,
    SupportAnterior = 5,
};
constexpr int kLegStateCount = 6;

inline bool isSupport(int state) {
    return state == 0 || state == 1 || state == 5;
}
/// Paper eq. 6: the state half a cycle away.
inline int phaseShift(int state) {
    return state <= 2 ? state + 3 : state - 3;
}
const char* legStateName(int state);

/// Foot target of a state in the trunk frame: the neutral foot point moved ±Ls/2 along y and
/// raised by the lift height for transfer states.
Eigen::Vector3d legStateFootTarget(const RobotDescription& robot, int leg, int state);

/// Joint references of one leg in a state, degrees relative to neutral (by IK).
Eigen::Vector3d legStateReferences_deg(const RobotDescription& robot, int leg, int state);

/// All 6 legs × 6 states, precomputed: table[leg][state] = references in degrees.
using LegStateTable = std::array<std::array<Eigen::Vector3d, kLegStateCount>, kLegs>;
LegStateTable makeLegStateTable(const RobotDescription& robot);

/// 18 references (degrees) for one control step given each leg's state.
JointArray referencesForStates(const LegStateTable& table, const std::array<int, kLegs>& states);

} // namespace gs::robot
