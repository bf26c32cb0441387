#pragma once
// The robot's hardware, simulated: the engine's ODE model on the floor or clamped on a stand,
// stepped 1 ms at a time, with what the real robot adds around its servos (a safe-speed ramp
// for moves the host did not ask for, holding the present pose on ESTOP) and what its sensors
// and a motion-capture system would measure. Plain C++ (no Qt).
#include "robot_hardware.h"
#include "sim/recorder.h"
#include "sim/simulator.h"

#include <memory>

namespace gs::robotd {

class VirtualRobot : public RobotHardware {
public:
    /// Builds the floor and the stand worlds (each settled in the neutral pose); starts on
    /// the floor. Throws gs::InputError for an unusable model.
    VirtualRobot(const sim::SimModel& model, double safeSpeed_deg_s);

    /// Puts the robot at rest in the neutral pose in `setup` (the settled state of that world;
    /// the world frame restarts there).
    void setSetup(sim::Setup setup) override;
    sim::Setup setup() const { return setup_; }

    /// New references (degrees relative to neutral). With `safeSpeed` the servos' references
    /// move there at the safe speed; otherwise they jump there (the servos' own dynamics
    /// remain).
    void command(const robot::JointArray& refs_deg, bool safeSpeed) override;
    /// ESTOP: every joint holds the angle it has now, at once.
    void holdPresentPose() override;
    /// True while a safe-speed move has not reached its references.
    bool approaching() const { return safe_; }

    /// One step of the simulation (1 ms for Ragno).
    void step() override;
    double step_s() const;
    /// The sensors now; the accelerometer is averaged since the previous sample().
    RobotSample sample() override;

    const robot::RobotDescription& robot() const override { return model_.robot; }
    const sim::SimModel& model() const { return model_; }
    /// The references the servos act on now, degrees.
    const robot::JointArray& servoReferences_deg() const { return applied_; }
    /// True when the simulation became unusable; recover() puts the robot back at rest.
    bool blewUp() const override;
    void recover() override;

private:
    sim::Simulator& sim();
    const sim::Simulator& sim() const;

    sim::SimModel model_;
    double safeSpeed_deg_s_;
    sim::Setup setup_ = sim::Setup::Floor;
    std::unique_ptr<sim::Simulator> floor_, stand_;
    std::unique_ptr<sim::TraceRecorder> floorRecorder_, standRecorder_;
    robot::JointArray target_{};  // commanded
    robot::JointArray applied_{}; // to the servos (ramped when safe_)
    bool safe_ = false;
};

} // namespace gs::robotd
