#pragma once
// The model file's `servo` object (docs/model-format.md): which joints carry a DC-motor servo
// and its parameters. Used by model.cpp.
#include "common/json_util.h"
#include "sim/model.h"

namespace gs::sim {

/// Reads `servo` (absent: the paper's servo on every joint) into model.servos.
void readJointServos(const JsonReader& root, SimModel& model);
/// The `servo` object of a model with a DC servo; null for the paper's servo (not written, so
/// that such models keep their text and model key).
Json jointServosToJson(const SimModel& model);
/// The servo friction effects (sim/effects/servo_friction.h) a robot's DC servo can carry:
/// those that depend on the speed only (the robot's simulator does not know a joint's load
/// torque before the step).
bool robotServoFrictionEffect(const std::string& effect);

} // namespace gs::sim
