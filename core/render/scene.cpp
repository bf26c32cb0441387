#include "render/scene.h"

#include <cmath>

namespace gs::render {

Camera Camera::orbit(const Eigen::Vector3d& target_m, double yaw_rad, double pitch_rad,
                     double distance_m, double fovY_deg) {
    Camera c;
    c.target_m = target_m;
    const double cp = std::cos(pitch_rad);
    c.eye_m = target_m + distance_m * Eigen::Vector3d(cp * std::cos(yaw_rad),
                                                      cp * std::sin(yaw_rad), std::sin(pitch_rad));
    c.up = Eigen::Vector3d::UnitZ();
    c.fovY_deg = fovY_deg;
    return c;
}

Box linkBox(const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m, double thickness_m,
            const Rgba& colour) {
    Box box;
    const Eigen::Vector3d d = b_m - a_m;
    const double length = d.norm();
    box.size_m = Eigen::Vector3d(length, thickness_m, thickness_m);
    box.pose.translation() = 0.5 * (a_m + b_m);
    if (length > 0.0) {
        box.pose.linear() =
            Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), d).toRotationMatrix();
    }
    box.colour = colour;
    return box;
}

} // namespace gs::render
