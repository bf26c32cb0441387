#include "render/pendulum_scene.h"

#include <cmath>

namespace gs::render {

namespace {

const Eigen::Vector3d kAxis(0.0, 0.0, kPendulumAxisHeight_m);
constexpr double kArmSection_m = 0.012;
constexpr double kMassSize_m = 0.045;

Box placed(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, const Rgba& colour) {
    Box b;
    b.size_m = size;
    b.pose.translation() = centre;
    b.colour = colour;
    return b;
}

/// The arm and the mass at angle a: the mass at axis + L (0, sin a, -cos a).
void addPendulum(Scene& s, double length, double a, bool ghost) {
    const Eigen::Vector3d tip = kAxis + length * Eigen::Vector3d(0, std::sin(a), -std::cos(a));
    const Rgba arm = ghost ? Rgba{0.3f, 0.5f, 1.0f, 1.0f} : Rgba{0.85f, 0.55f, 0.15f, 1.0f};
    const Rgba mass = ghost ? Rgba{0.3f, 0.5f, 1.0f, 1.0f} : Rgba{0.35f, 0.35f, 0.4f, 1.0f};
    // the arm starts in front of the servo (x > 0) so that it is not hidden in its body
    const Eigen::Vector3d front(0.03, 0, 0);
    Box bar = linkBox(kAxis + front, tip + front, kArmSection_m, arm);
    Box weight = placed({0.02, kMassSize_m, kMassSize_m}, tip + front, mass);
    weight.pose.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
    for (Box* b : {&bar, &weight}) {
        b->ghost = ghost;
        b->castsShadow = !ghost;
        s.boxes.push_back(*b);
    }
}

} // namespace

Camera pendulumCamera() {
    return Camera::orbit(pendulumViewTarget(), kPendulumViewYaw_rad, kPendulumViewPitch_rad,
                         kPendulumViewDistance_m, 40.0);
}

Scene pendulumScene(const PendulumPose& pose, const std::optional<Camera>& camera) {
    Scene s;
    s.camera = camera ? *camera : pendulumCamera();
    s.floor.halfExtent_m = 0.4;
    s.light.toLight = {0.6, -0.4, 1.0};
    const Rgba frame{0.55f, 0.57f, 0.6f, 1.0f};
    // the post behind the servo, its foot plate, and the servo body around the axis
    s.boxes.push_back(placed({0.02, 0.03, kAxis.z()}, {-0.03, 0, kAxis.z() / 2}, frame));
    s.boxes.push_back(placed({0.12, 0.12, 0.01}, {-0.03, 0, 0.005}, frame));
    const Rgba servo = pose.torqueOn ? Rgba{0.2f, 0.6f, 0.3f, 1.0f} : Rgba{0.5f, 0.5f, 0.5f, 1.0f};
    s.boxes.push_back(placed({0.04, 0.045, 0.025}, kAxis - Eigen::Vector3d(0, 0, 0.005), servo));
    addPendulum(s, pose.length_m, pose.angle_rad, false);
    if (pose.ghost_rad)
        addPendulum(s, pose.length_m, *pose.ghost_rad, true);
    Marker axis;
    axis.position_m = kAxis + Eigen::Vector3d(0.036, 0, 0);
    axis.colour = {0.95f, 0.95f, 0.95f, 1.0f};
    axis.diameter_px = 6.0f;
    axis.onTop = true;
    s.markers.push_back(axis);
    return s;
}

} // namespace gs::render
