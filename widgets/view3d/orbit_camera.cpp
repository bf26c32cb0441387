#include "widgets/view3d/orbit_camera.h"
#include "common/units.h"

#include "render/camera_presets.h"

#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gs::widgets {

namespace {}

OrbitCamera::OrbitCamera()
    : homeTarget_(0.0, 0.0, render::kViewTargetHeight_m),
      homeYaw_(render::kDefaultYaw_deg * kRadPerDeg),
      homePitch_(render::kDefaultPitch_deg * kRadPerDeg),
      homeDistance_(render::kDefaultDistance_m) {
    reset();
}

void OrbitCamera::reset() {
    target_ = homeTarget_;
    panOffset_.setZero();
    yaw_ = homeYaw_;
    pitch_ = homePitch_;
    distance_ = homeDistance_;
}

void OrbitCamera::setHome(const Eigen::Vector3d& target_m, double yaw_rad, double pitch_rad,
                          double distance_m) {
    homeTarget_ = target_m;
    homeYaw_ = yaw_rad;
    homePitch_ = pitch_rad;
    homeDistance_ = distance_m;
    reset();
}

render::Camera OrbitCamera::camera() const {
    render::Camera c = render::Camera::orbit(target_ + panOffset_, yaw_, pitch_, distance_, 40.0);
    c.far_m = 60.0;
    return c;
}

void OrbitCamera::setFollowTarget(const Eigen::Vector3d& robot_m) {
    if (follow_)
        target_ = {robot_m.x(), robot_m.y(), 0.05};
}

void OrbitCamera::orbit(double dYaw_rad, double dPitch_rad) {
    yaw_ += dYaw_rad;
    pitch_ = std::clamp(pitch_ + dPitch_rad, -5.0 * kRadPerDeg, 89.0 * kRadPerDeg);
}

void OrbitCamera::zoom(double factor) {
    distance_ = std::clamp(distance_ * factor, 0.15, 20.0);
}

bool OrbitCamera::mousePress(QMouseEvent* event) {
    last_ = event->position().toPoint();
    return false;
}

bool OrbitCamera::mouseMove(QMouseEvent* event, int viewHeight_px) {
    const QPoint p = event->position().toPoint();
    const QPoint d = p - last_;
    last_ = p;
    const Qt::MouseButtons b = event->buttons();
    const bool pan = (b & (Qt::RightButton | Qt::MiddleButton)) ||
                     ((b & Qt::LeftButton) && (event->modifiers() & Qt::ShiftModifier));
    if (pan) {
        // Move the target in the view plane so the floor point under the cursor follows it.
        const double metresPerPx =
            2.0 * distance_ * std::tan(20.0 * kRadPerDeg) / std::max(1, viewHeight_px);
        const Eigen::Vector3d right(-std::sin(yaw_), std::cos(yaw_), 0.0);
        const Eigen::Vector3d forward(-std::cos(yaw_), -std::sin(yaw_), 0.0);
        panOffset_ += metresPerPx * (-d.x() * right + d.y() * forward);
        return true;
    }
    if (b & Qt::LeftButton) {
        orbit(-d.x() * 0.4 * kRadPerDeg, d.y() * 0.4 * kRadPerDeg);
        return true;
    }
    return false;
}

bool OrbitCamera::wheel(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0)
        return false;
    zoom(std::pow(0.88, steps));
    return true;
}

} // namespace gs::widgets
