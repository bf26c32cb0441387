#pragma once
// The robot posed from joint angles and a trunk pose (forward kinematics, no physics): how a
// measured experiment is drawn, and a replay's simulated channels beside it. Channels are
// named as in the measurement format (shared/spec/measurement-format.md): q<L>_<J> (deg from
// neutral), foot<L>_x|y|z (m, trunk frame), trunk_x|y|z (m, world), trunk_roll|pitch|yaw (deg).
#include "render/robot_recording.h"
#include "robot/robot.h"

#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

namespace gs::render {

/// The format's trunk orientation R = Rz(yaw) * Rx(pitch) * Ry(roll), degrees.
Eigen::Matrix3d trunkRotation(double roll_deg, double pitch_deg, double yaw_deg);

/// The robot's boxes (as the simulator lays them out) for joint angles q_deg (relative to
/// neutral) with the trunk at `trunk` in the world; feet, support and centre of mass filled.
PlaybackFrame posedFrame(const robot::RobotDescription& robot, const Eigen::Isometry3d& trunk,
                         const robot::JointArray& q_deg, double t_s);

/// Where the drawing takes what a channel set does not hold.
struct PoseFallback {
    /// Joint angles per sample (e.g. the commanded references) for joints neither measured
    /// (q) nor recoverable from a measured foot position (inverse kinematics).
    std::vector<robot::JointArray> q_deg;
    /// Trunk pose when the trunk columns are absent or empty (the stand, or the start pose).
    Eigen::Isometry3d trunk = Eigen::Isometry3d::Identity();
};

/// A playback recording resampled every period_s from samples at times t_s (the sample at or
/// before each frame's time). Empty cells (NaN) fall back as PoseFallback says.
Recording poseRecording(const robot::RobotDescription& robot, const std::vector<double>& t_s,
                        const std::map<std::string, std::vector<double>>& channels,
                        const PoseFallback& fallback, double period_s = 0.02);

} // namespace gs::render
