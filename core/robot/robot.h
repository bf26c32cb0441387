#pragma once
// The robot description: geometry, masses, joint conventions, servo defaults. A value that
// does not change during a simulation run; loaded from a JSON file (docs/robot-format.md).
#include <Eigen/Core>
#include <array>
#include <string>

namespace gs::robot {

constexpr int kLegs = 6;
constexpr int kJointsPerLeg = 3;
constexpr int kJoints = kLegs * kJointsPerLeg;

/// 18 joint values, index leg*3 + joint (leg 0..5 = spec legs 1..6; joint 0 coxa, 1 femur,
/// 2 tibia). Used for references and measured angles alike; the unit is in the variable name.
using JointArray = std::array<double, kJoints>;

inline int jointIndex(int leg, int joint) {
    return leg * kJointsPerLeg + joint;
}

struct LinkSpec {
    double length_m = 0;
    double mass_kg = 0;
};

struct JointRange {
    double min_deg = 0; // relative to neutral
    double max_deg = 0;
};

struct LegSpec {
    std::string name;      // "R1" .. "L3"
    Eigen::Vector3d hip_m; // coxa joint position in the trunk frame
    int side = 1;          // +1 right (x > 0), -1 left
};

struct ServoSpec {
    double gain_per_s = 8.0;      // k of paper eq. 1
    double omega_max_rad_s = 4.0; // clamp of the target velocity
    double torque_limit_nm = 0.9; // ODE motor fmax
};

struct RobotDescription {
    std::string id = "ragno-v1";
    std::string name = "Ragno";
    std::string sourceFile; // where it was loaded from (for messages)

    Eigen::Vector3d trunkSize_m{0.12, 0.22, 0.05}; // x (right) × y (forward) × z (up)
    double trunkMass_kg = 1.010;
    std::array<LegSpec, kLegs> legs;
    double linkSection_m = 0.02; // square cross-section of every link box
    LinkSpec coxa{0.030, 0.040};
    LinkSpec femur{0.070, 0.080};
    LinkSpec tibia{0.100, 0.070};

    /// Absolute neutral angles: coxa 90 (sideways), femur 45 above horizontal, tibia -117
    /// relative to the femur.
    std::array<double, kJointsPerLeg> neutral_deg{90.0, 45.0, -117.0};
    std::array<JointRange, kJointsPerLeg> range_deg{JointRange{-60, 60}, JointRange{-60, 60},
                                                    JointRange{-40, 120}};
    ServoSpec servo;

    double controlPeriod_s = 0.1; // Tp
    double simStep_s = 0.001;
    double floorMu = 2.0;
    double standHeight_m = 0.3;  // trunk height on the stand
    double stepLength_m = 0.050; // Ls of the discrete leg states
    double liftHeight_m = 0.030;

    double totalMass_kg() const {
        return trunkMass_kg + kLegs * (coxa.mass_kg + femur.mass_kg + tibia.mass_kg);
    }
};

/// The spec's Ragno v1 built in code (used to check the bundled file and as a fallback).
RobotDescription ragnoV1();

/// Loads and validates a robot description file. Throws gs::InputError naming file and key.
RobotDescription loadRobot(const std::string& path);
RobotDescription parseRobot(const std::string& jsonText, const std::string& sourceName);
std::string robotToJson(const RobotDescription& robot);

/// The bundled default robot (resources/robots/ragno-v1.json).
RobotDescription loadDefaultRobot();

/// Checks geometry and parameters; throws InputError naming the offending key.
void validateRobot(const RobotDescription& robot);

} // namespace gs::robot
