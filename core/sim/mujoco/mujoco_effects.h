#pragma once
// The model's effects in the MuJoCo engine. Effects that act on the command, the servo's speed
// and the readings (OnCommand, OnServo, OnSensors) and torque limits act as they are; the
// ODE-typed hooks get MuJoCo counterparts: a floor contact's surface (OnContact: friction,
// soft ERP/CFM as a spring-damper) is read off the effect's own hook, bodies an effect adds
// (OnBuild) are carried fixed to the trunk, joint friction (OnTorque) becomes MuJoCo's joint
// frictionloss and damping. An effect that takes over a hinge's drive (OnDrive: backlash, a
// compliant gear) has no counterpart: the engine refuses the model with an InputError.
#include "sim/effects/effect.h"
#include "sim/model.h"

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

namespace gs::sim::mujoco {

/// A contact surface: friction and, when an effect softens it, a spring-damper.
struct Surface {
    double mu = 1.0;
    std::optional<double> stiffness_n_per_m, damping_ns_per_m;
};

/// A body an effect adds: box size, mass, position relative to the trunk's start position.
struct AddedBody {
    Eigen::Vector3d size_m;
    double mass_kg = 0;
    Eigen::Vector3d offset_m;
};

/// What the effects change in the compiled MuJoCo model.
struct ModelTerms {
    Surface foot, link;
    double jointFrictionloss_nm = 0, jointDamping_nms = 0;
    std::vector<AddedBody> bodies;
};

/// The effects' terms of the MuJoCo model; throws InputError (naming the effect) for an
/// effect the MuJoCo engine cannot express.
ModelTerms modelTerms(const SimModel& model, double h);

/// Why the MuJoCo engine cannot express the effect with these settings ("" if it can).
std::string cannotExpress(const Effect& effect, const EffectSettings& settings, double h);

/// The effects' hooks that run beside MuJoCo, per simulator.
struct Runtimes {
    std::vector<std::unique_ptr<EffectRuntime>> all;
    std::vector<EffectRuntime*> onCommand, onServo, onSensors;
};
Runtimes makeRuntimes(const SimModel& model, double h);

} // namespace gs::sim::mujoco
