#pragma once
// The studio's camera: an orbit about a target with yaw, pitch and distance, optionally
// following the robot. Mouse gestures (shared by RobotView and RobotImageView): left drag
// orbits, right or middle drag (or Shift + left) pans, the wheel zooms.
#include "render/scene.h"

#include <QPoint>

class QMouseEvent;
class QWheelEvent;

namespace gs::widgets {

class OrbitCamera {
public:
    OrbitCamera();

    render::Camera camera() const;
    /// When following, the target tracks `robot_m` (only x and y; the height stays).
    void setFollowTarget(const Eigen::Vector3d& robot_m);
    void setFollow(bool follow) { follow_ = follow; }
    bool follow() const { return follow_; }
    void reset();
    /// Where reset() goes (default: the robot's view of camera_presets.h); resets to it.
    void setHome(const Eigen::Vector3d& target_m, double yaw_rad, double pitch_rad,
                 double distance_m);

    double yaw_rad() const { return yaw_; }
    double pitch_rad() const { return pitch_; }
    double distance_m() const { return distance_; }
    const Eigen::Vector3d& target_m() const { return target_; }

    /// Return true when the view changed (repaint).
    bool mousePress(QMouseEvent* event);
    bool mouseMove(QMouseEvent* event, int viewHeight_px);
    bool wheel(QWheelEvent* event);
    void orbit(double dYaw_rad, double dPitch_rad);
    void zoom(double factor);

private:
    Eigen::Vector3d target_;
    Eigen::Vector3d homeTarget_;
    double homeYaw_ = 0, homePitch_ = 0, homeDistance_ = 0;
    Eigen::Vector3d panOffset_ = Eigen::Vector3d::Zero();
    double yaw_ = 0, pitch_ = 0, distance_ = 0;
    bool follow_ = true;
    QPoint last_;
};

} // namespace gs::widgets
