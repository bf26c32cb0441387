#pragma once
// The servo bench as a Scene (docs/bench-setup.md): a post on the floor carrying the servo, its
// output axis along x, the arm hanging down at angle 0 with the point mass at its end; the
// measured pendulum optionally as a translucent ghost over the simulated one. Plain values (no
// simulator): the workbench's 3D view of a bench data set and its golden test.
#include "render/scene.h"

#include <optional>

namespace gs::render {

struct PendulumPose {
    double length_m = 0.1;           // axis to the point mass
    double angle_rad = 0;            // 0 = hanging down, positive about +x (towards +y)
    std::optional<double> ghost_rad; // the measured angle, drawn translucent
    bool torqueOn = true;            // the servo drawn green when driving, grey when free-wheeling
};

/// Height of the servo's axis above the floor.
inline constexpr double kPendulumAxisHeight_m = 0.28;

/// The bench at `pose`, seen from the +x side (the swing plane faces the camera) a little from
/// above; `camera` replaces that view when given.
Scene pendulumScene(const PendulumPose& pose, const std::optional<Camera>& camera = {});
/// The default camera of pendulumScene: an orbit about this target.
inline constexpr double kPendulumViewYaw_rad = 0.35, kPendulumViewPitch_rad = 0.25,
                        kPendulumViewDistance_m = 0.55;
inline Eigen::Vector3d pendulumViewTarget() {
    return {0.0, 0.0, kPendulumAxisHeight_m - 0.08};
}
Camera pendulumCamera();

} // namespace gs::render
