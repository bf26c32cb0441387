#pragma once
// Leg kinematics in the trunk frame (x right, y forward, z up), angles relative to neutral.
#include "common/error.h"
#include "robot/robot.h"

#include <Eigen/Core>
#include <stdexcept>

namespace gs::robot {

/// Coxa, femur, tibia angles of one leg, radians relative to neutral.
using LegAngles = Eigen::Vector3d;

/// An unreachable or out-of-range target: bad input, named by leg and target.
class IkError : public InputError {
public:
    using InputError::InputError;
};

/// Unit radial direction of a leg for coxa angle `coxa_rad` (relative): +x for right legs and
/// -x for left legs at neutral; positive coxa swings the foot forward (+y) on every leg.
Eigen::Vector3d radialDirection(const RobotDescription& robot, int leg, double coxa_rad);

/// The joint positions of one leg in the trunk frame: [hip, femur joint, knee, foot tip].
std::array<Eigen::Vector3d, 4> legPoints(const RobotDescription& robot, int leg,
                                         const LegAngles& angles_rad);

Eigen::Vector3d footPosition(const RobotDescription& robot, int leg, const LegAngles& angles_rad);

/// Inverse kinematics with the knee up. Throws IkError (naming leg and target) when the target
/// is out of reach or outside the joint ranges; never returns NaN.
LegAngles inverseKinematics(const RobotDescription& robot, int leg, const Eigen::Vector3d& foot_m);

/// True when all three angles are inside the joint ranges.
bool withinRange(const RobotDescription& robot, const LegAngles& angles_rad);

} // namespace gs::robot
