#pragma once
// What the protocol logic (RobotController) drives: the robot's servos, sensors and setup.
// VirtualRobot (the simulated Ragno) implements it; tests/fuzz gives the controller a
// lightweight one so that fuzzing explores the protocol rather than the physics. Plain C++.
#include "robot/robot.h"
#include "sim/sensors.h"

#include <Eigen/Core>
#include <array>

namespace gs::robotd {

/// One reading of the sensors and of the (simulated) motion capture.
struct RobotSample {
    robot::JointArray q_deg{}; // measured joint angles, degrees relative to neutral
    double accX = 0, accY = 0; // specific force in the trunk frame, m/s², averaged since the
                               // previous sample
    Eigen::Vector3d gyro_deg_s = Eigen::Vector3d::Zero(); // trunk frame
    std::array<Eigen::Vector3d, robot::kLegs> foot_trunk_m{};
    Eigen::Vector3d trunk_m = Eigen::Vector3d::Zero(); // world, since the last setSetup()
    double roll_deg = 0, pitch_deg = 0, yaw_deg = 0;
};

class RobotHardware {
public:
    virtual ~RobotHardware() = default;
    virtual const robot::RobotDescription& robot() const = 0;
    /// At rest in the neutral pose in `setup`.
    virtual void setSetup(sim::Setup setup) = 0;
    /// New references (degrees relative to neutral), at the safe speed or at once.
    virtual void command(const robot::JointArray& refs_deg, bool safeSpeed) = 0;
    /// ESTOP: every joint holds the angle it has now, at once.
    virtual void holdPresentPose() = 0;
    /// One control step (1 ms).
    virtual void step() = 0;
    virtual RobotSample sample() = 0;
    /// True when the robot's state became unusable; recover() puts it back at rest.
    virtual bool blewUp() const = 0;
    virtual void recover() = 0;
};

} // namespace gs::robotd
