#include "virtual_robot.h"
#include "common/units.h"

#include <algorithm>
#include <cmath>

namespace gs::robotd {

namespace {}

VirtualRobot::VirtualRobot(const sim::SimModel& model, double safeSpeed_deg_s)
    : model_(model), safeSpeed_deg_s_(safeSpeed_deg_s) {
    floor_ = std::make_unique<sim::Simulator>(model_, sim::Setup::Floor);
    stand_ = std::make_unique<sim::Simulator>(model_, sim::Setup::Stand);
    floorRecorder_ = std::make_unique<sim::TraceRecorder>(*floor_);
    standRecorder_ = std::make_unique<sim::TraceRecorder>(*stand_);
}

sim::Simulator& VirtualRobot::sim() {
    return setup_ == sim::Setup::Stand ? *stand_ : *floor_;
}

const sim::Simulator& VirtualRobot::sim() const {
    return setup_ == sim::Setup::Stand ? *stand_ : *floor_;
}

void VirtualRobot::setSetup(sim::Setup setup) {
    setup_ = setup;
    sim().reset();
    (setup_ == sim::Setup::Stand ? standRecorder_ : floorRecorder_)->restart();
    target_.fill(0.0);
    applied_.fill(0.0);
    safe_ = false;
    sim().setReferences(applied_);
}

void VirtualRobot::command(const robot::JointArray& refs_deg, bool safeSpeed) {
    target_ = refs_deg;
    safe_ = safeSpeed;
    if (!safe_)
        applied_ = target_;
}

void VirtualRobot::holdPresentPose() {
    const sim::SensorFrame& s = sim().sensors();
    for (int j = 0; j < robot::kJoints; ++j)
        target_[j] = s.q_rad[j] * kDegPerRad;
    applied_ = target_;
    safe_ = false;
    sim().setReferences(applied_);
}

void VirtualRobot::step() {
    if (safe_) {
        const double maxStep = safeSpeed_deg_s_ * step_s();
        bool reached = true;
        for (int j = 0; j < robot::kJoints; ++j) {
            const double d = target_[j] - applied_[j];
            applied_[j] += std::clamp(d, -maxStep, maxStep);
            reached = reached && std::abs(target_[j] - applied_[j]) < 1e-9;
        }
        safe_ = !reached;
    }
    sim().setReferences(applied_);
    sim().step();
    (setup_ == sim::Setup::Stand ? standRecorder_ : floorRecorder_)->afterStep();
}

double VirtualRobot::step_s() const {
    return sim().step_s();
}

RobotSample VirtualRobot::sample() {
    const sim::TraceSample t =
        (setup_ == sim::Setup::Stand ? standRecorder_ : floorRecorder_)->sample(applied_);
    RobotSample out;
    out.q_deg = t.q_deg;
    out.accX = t.accX;
    out.accY = t.accY;
    out.gyro_deg_s = t.gyro_deg_s;
    out.foot_trunk_m = t.foot_trunk_m;
    out.trunk_m = t.trunk_m;
    out.roll_deg = t.roll_deg;
    out.pitch_deg = t.pitch_deg;
    out.yaw_deg = t.yaw_deg;
    return out;
}

bool VirtualRobot::blewUp() const {
    return sim().blewUp();
}

void VirtualRobot::recover() {
    setSetup(setup_);
}

} // namespace gs::robotd
