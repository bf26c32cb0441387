#pragma once
// The MuJoCo model of the robot as MJCF text, made from the same robot description, base
// parameters and effects as the ODE engine's world (simulator_build.cpp): trunk and links as
// boxes with the same masses and inertias, hinges at the same anchors and axes, the servo of
// eq. 1 as a velocity actuator with the servo's force limit, point-like feet (small spheres at
// the tibia tips) and the floor, or the trunk fixed to the world on the stand.
// The names it gives bodies, joints and geoms are those below; mujoco_model.cpp finds them.
#include "sim/engine.h"
#include "sim/mujoco/mujoco_effects.h"

#include <string>

namespace gs::sim::mujoco {

// The contact and servo settings of the MuJoCo engine (docs/simulator.md, "MuJoCo").
constexpr double kFootRadius_m = 0.001;
/// The servo of eq. 1 as a velocity servo of gain kv with the servo's force limit:
/// torque = clamp(kv (omega - qdot), -limit, limit). MuJoCo's implicit integrator would keep a
/// stiff velocity actuator stable but costs 2.5x the step (2.2.2 differentiates all of the
/// dynamics). So the Euler integrator, which integrates joint damping implicitly, carries the
/// servo: joint damping kv and a motor that adds kv qdot (the step's start) plus the clamped
/// servo torque (servoCommand). The torque the joint gets is the clamped servo torque less kv
/// times the step's change of qdot: a saturated joint carries h kv of extra inertia (5e-3
/// kg m2 at kv 5: a coxa on the stand reaches omega_max 6x later than on ODE). Stiffer servos
/// walk faster and less ODE-like (the hand tripod: kv 5 0.088 m/s, 20 0.098, 100 falls); a
/// saturation switch judged per step chattered or let contact impulses through unlimited.
/// docs/simulator.md, "MuJoCo".
constexpr double kServoKv_nms = 5.0;
/// Contact time constant and damping ratio (solref), impedance (solimp).
constexpr const char* kSolref = "0.004 1";
constexpr const char* kSolimp = "0.95 0.99 0.001";

std::string bodyName(int leg, int part); // "l0p1"; "trunk" for leg -1
std::string jointXmlName(int joint);     // "j4"
std::string footGeomName(int leg);       // "foot2"
std::string selfGeomName(int leg, int part);
std::string floorGeomName(int leg, int part); // the link's box against the floor; "trunkbox"
std::string addedBodyName(int index);         // "x0"

/// The MJCF document of the model in a setup, with the legs of `legs`.
/// The motor command that realises the servo (kServoKv_nms): the joint's damping cancelled at
/// the step's start and the servo torque, clamped to the limit.
inline double servoCommand(double omega, double qdot, double limit_nm) {
    const double torque = kServoKv_nms * (omega - qdot);
    return (torque > limit_nm    ? limit_nm
            : torque < -limit_nm ? -limit_nm
                                 : torque) +
           kServoKv_nms * qdot;
}

std::string mujocoXml(const SimModel& model, Setup setup, const LegMask& legs,
                      const ModelTerms& terms);

} // namespace gs::sim::mujoco
