#pragma once
#include "robot/robot.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace gs::sim {

enum class Setup { Floor, Stand };

/// What the simulator measures after each step. World frame: the robot frame at t = 0 moved
/// down to the floor; the trunk frame: x right, y forward, z up.
struct SensorFrame {
    double t_s = 0;                    // since the end of settling
    robot::JointArray q_rad{};         // link angles relative to neutral
    robot::JointArray qMeasured_deg{}; // as the robot's sensors read them (offsets)
    robot::JointArray qdot_rad_s{};
    robot::JointArray torque_nm{};      // motor torque about each joint axis
    robot::JointArray refApplied_deg{}; // the reference the servo acts on (after latency)
    std::array<Eigen::Vector3d, robot::kLegs> foot_trunk_m; // foot tips in the trunk frame
    std::array<Eigen::Vector3d, robot::kLegs> foot_world_m;
    std::array<bool, robot::kLegs> footContact{};
    Eigen::Vector3d trunkPos_m = Eigen::Vector3d::Zero();        // world
    Eigen::Matrix3d trunkRot = Eigen::Matrix3d::Identity();      // trunk → world
    Eigen::Vector3d trunkVel_m_s = Eigen::Vector3d::Zero();      // world
    Eigen::Vector3d trunkAngVel_rad_s = Eigen::Vector3d::Zero(); // world
    bool trunkTouchesFloor = false;
    bool linkTouchesFloor = false;
    int contactCount = 0;
};

} // namespace gs::sim
