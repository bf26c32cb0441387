#pragma once
// Samples a running simulation the way the robot's sensors and the motion capture do: joint
// angles, foot tips in the trunk frame, trunk pose in the world, a two-axis accelerometer
// (specific force averaged over each sample interval) and a gyroscope.
#include "sim/simulator.h"

#include <vector>

namespace gs::sim {

struct TraceSample {
    double t_s = 0;
    robot::JointArray q_deg{};   // measured joint angles (with sensor offsets)
    robot::JointArray ref_deg{}; // the reference sent at that time
    robot::JointArray torque_nm{};
    std::array<Eigen::Vector3d, robot::kLegs> foot_trunk_m;
    std::array<bool, robot::kLegs> footContact{};
    Eigen::Vector3d trunk_m = Eigen::Vector3d::Zero();    // world, relative to t = 0 (z: height)
    double roll_deg = 0, pitch_deg = 0, yaw_deg = 0;      // R = Rz(yaw) Rx(pitch) Ry(roll)
    double accX = 0, accY = 0;                            // m/s², trunk frame
    Eigen::Vector3d gyro_deg_s = Eigen::Vector3d::Zero(); // trunk frame
};

/// Roll, pitch, yaw (degrees) of a trunk rotation, in the measurement format's convention.
Eigen::Vector3d rollPitchYaw_deg(const Eigen::Matrix3d& trunkToWorld);

class TraceRecorder {
public:
    explicit TraceRecorder(const Simulator& sim) : sim_(sim) { restart(); }
    void restart();
    /// Call after every Simulator::step(): accumulates the accelerometer average.
    void afterStep();
    /// Takes a sample now (the accelerometer averaged since the previous sample).
    TraceSample sample(const robot::JointArray& refSent_deg);

private:
    const Simulator& sim_;
    Eigen::Vector3d lastVel_ = Eigen::Vector3d::Zero();
    Eigen::Vector2d accSum_ = Eigen::Vector2d::Zero();
    int accCount_ = 0;
};

} // namespace gs::sim
