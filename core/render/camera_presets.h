#pragma once
// Named views of the robot for still images and benchmarks (gaitstudio-cli render --camera).
// `default` is the studio's start view (OrbitCamera::reset), a 3/4 view from behind-right.
#include "render/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace gs::render {

/// Orbit parameters of the studio's default view.
inline constexpr double kDefaultYaw_deg = -40.0;
inline constexpr double kDefaultPitch_deg = 28.0;
inline constexpr double kDefaultDistance_m = 0.58;
inline constexpr double kViewTargetHeight_m = 0.05;

/// "default", "side", "top", "front", "follow".
const std::vector<std::string>& cameraPresetNames();

/// The preset `name` looking at the robot whose centre of mass is at robot_m (only x and y are
/// used) and that started at start_m: `follow` keeps the default view centred on the robot, the
/// others look at the middle of its path so the walked distance shows. nullopt for an unknown
/// name.
std::optional<Camera> cameraPreset(const std::string& name, const Eigen::Vector3d& robot_m,
                                   const Eigen::Vector3d& start_m = Eigen::Vector3d::Zero());

} // namespace gs::render
