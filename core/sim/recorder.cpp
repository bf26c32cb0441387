#include "sim/recorder.h"
#include "common/units.h"

#include <algorithm>
#include <cmath>

namespace gs::sim {

namespace {
constexpr double kGravity = 9.81;
} // namespace

Eigen::Vector3d rollPitchYaw_deg(const Eigen::Matrix3d& r) {
    const double pitch = std::asin(std::clamp(r(2, 1), -1.0, 1.0));
    const double roll = std::atan2(-r(2, 0), r(2, 2));
    const double yaw = std::atan2(-r(0, 1), r(1, 1));
    return {roll * kDegPerRad, pitch * kDegPerRad, yaw * kDegPerRad};
}

void TraceRecorder::restart() {
    lastVel_ = sim_.sensors().trunkVel_m_s;
    accSum_.setZero();
    accCount_ = 0;
}

void TraceRecorder::afterStep() {
    const SensorFrame& s = sim_.sensors();
    const Eigen::Vector3d a = (s.trunkVel_m_s - lastVel_) / sim_.step_s();
    lastVel_ = s.trunkVel_m_s;
    const Eigen::Vector3d specific = s.trunkRot.transpose() * (a + Eigen::Vector3d(0, 0, kGravity));
    accSum_ += specific.head<2>();
    ++accCount_;
}

TraceSample TraceRecorder::sample(const robot::JointArray& refSent_deg) {
    const SensorFrame& s = sim_.sensors();
    TraceSample out;
    out.t_s = s.t_s;
    out.q_deg = s.qMeasured_deg;
    out.ref_deg = refSent_deg;
    out.torque_nm = s.torque_nm;
    out.foot_trunk_m = s.foot_trunk_m;
    out.footContact = s.footContact;
    out.trunk_m = s.trunkPos_m;
    const Eigen::Vector3d rpy = rollPitchYaw_deg(s.trunkRot);
    out.roll_deg = rpy.x();
    out.pitch_deg = rpy.y();
    out.yaw_deg = rpy.z();
    if (accCount_ > 0) {
        out.accX = accSum_.x() / accCount_;
        out.accY = accSum_.y() / accCount_;
    } else {
        const Eigen::Vector3d g = s.trunkRot.transpose() * Eigen::Vector3d(0, 0, kGravity);
        out.accX = g.x();
        out.accY = g.y();
    }
    out.gyro_deg_s = s.trunkRot.transpose() * s.trunkAngVel_rad_s * kDegPerRad;
    accSum_.setZero();
    accCount_ = 0;
    return out;
}

} // namespace gs::sim
