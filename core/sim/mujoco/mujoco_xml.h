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
/// The velocity actuator's gain: torque = kv (omega - qdot), up to the force limit. ODE's
/// motor is a velocity constraint. MuJoCo's implicit integrator keeps a stiff gain stable, but
/// it linearises the actuator without its force limit, so a saturated stiff servo is damped
/// as if it were not saturated (kv 200: the hand tripod falls). kv 3..10 walk the hand tripod
/// within 0.087..0.090 m/s; 5 is the middle (docs/simulator.md, "MuJoCo").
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
std::string mujocoXml(const SimModel& model, Setup setup, const LegMask& legs,
                      const ModelTerms& terms);

} // namespace gs::sim::mujoco
