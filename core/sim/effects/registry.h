#pragma once
// The effect library: every effect of the simulation model, in a fixed order (the order of
// SimModel::effects, of the model file and of a diagnosis' candidates). Adding an effect:
// its file pair in this folder and one line in registry.cpp (docs/adding-an-effect.md).
#include "sim/effects/effect.h"

#include <string>
#include <vector>

namespace gs::sim {

struct SimModel;

const std::vector<const Effect*>& effectRegistry();
/// The effect of that name, null if none.
const Effect* effectNamed(const std::string& name);
/// Its index in the registry (and in SimModel::effects), -1 if none.
int effectIndex(const std::string& name);

/// An effect's settings in a model; throw InputError for an unknown name.
EffectSettings& effectSettings(SimModel& model, const std::string& effect);
const EffectSettings& effectSettings(const SimModel& model, const std::string& effect);

/// The joint of a one-joint effect (weak servo, sensor offset) and setting it.
int effectJoint(const SimModel& model, const std::string& effect);
void setEffectJoint(SimModel& model, const std::string& effect, int joint);

/// A joint's servo torque limit with the model's effects: the robot's limit (the paper's
/// servo) or the DC servo's stall torque (SimModel::servos), then the effects'.
double servoTorqueLimit_nm(const SimModel& model, int joint);

/// The first joint that more than one of the model's enabled effects drives (effects that take
/// over a joint's drive, like backlash and a compliant gear, cannot share a joint), -1 if none:
/// the model's effects can act together. The simulator refuses a model with such a joint.
int jointDrivenTwice(const SimModel& model);
/// Whether `effect`, enabled with its settings in `model`, can act together with the model's
/// other enabled effects (no joint driven twice).
bool canActTogether(const SimModel& model, const std::string& effect);

/// The names of every effect, comma-separated ("backlash, latency, ...").
std::string effectNameList();

} // namespace gs::sim
