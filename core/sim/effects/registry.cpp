#include "sim/effects/registry.h"
#include "common/error.h"
#include "sim/effects/backlash.h"
#include "sim/effects/deadband.h"
#include "sim/effects/foot_friction.h"
#include "sim/effects/gear_compliance.h"
#include "sim/effects/joint_friction.h"
#include "sim/effects/latency.h"
#include "sim/effects/payload.h"
#include "sim/effects/sensor_offset.h"
#include "sim/effects/servo_friction.h"
#include "sim/effects/soft_floor.h"
#include "sim/effects/weak_servo.h"
#include "sim/model.h"

namespace gs::sim {

const std::vector<const Effect*>& effectRegistry() {
    // The order is part of the model-file and diagnosis output: append new effects.
    // clang-format off
    static const std::vector<const Effect*> effects = {
        &backlashEffect(),
        &latencyEffect(),
        &jointFrictionEffect(),
        &deadbandEffect(),
        &softFloorEffect(),
        &footFrictionEffect(),
        &payloadEffect(),
        &weakServoEffect(),
        &sensorOffsetEffect(),
        &gearComplianceEffect(),
        &coulombViscousEffect(),
        &stribeckEffect(),
        &loadFrictionEffect(),
        &loadStribeckEffect(),
        &driveAsymmetryEffect(),
        &quadraticLoadEffect(),
    };
    // clang-format on
    return effects;
}

int effectIndex(const std::string& name) {
    const auto& all = effectRegistry();
    for (size_t i = 0; i < all.size(); ++i)
        if (all[i]->name() == name)
            return static_cast<int>(i);
    return -1;
}

const Effect* effectNamed(const std::string& name) {
    const int i = effectIndex(name);
    return i < 0 ? nullptr : effectRegistry()[static_cast<size_t>(i)];
}

EffectSet::EffectSet() {
    for (const Effect* e : effectRegistry())
        items_.push_back(e->defaults());
}

EffectSettings& effectSettings(SimModel& model, const std::string& effect) {
    const int i = effectIndex(effect);
    if (i < 0)
        throwInputError("", "effect", "unknown effect", effect);
    return model.effects[static_cast<size_t>(i)];
}

const EffectSettings& effectSettings(const SimModel& model, const std::string& effect) {
    return effectSettings(const_cast<SimModel&>(model), effect);
}

int effectJoint(const SimModel& model, const std::string& effect) {
    return effectSettings(model, effect).joint;
}

void setEffectJoint(SimModel& model, const std::string& effect, int joint) {
    effectSettings(model, effect).joint = joint;
}

int jointDrivenTwice(const SimModel& model) {
    std::array<int, robot::kJoints> drivers{};
    const auto& all = effectRegistry();
    for (size_t i = 0; i < all.size(); ++i) {
        if (!model.effects[i].enabled)
            continue;
        const std::unique_ptr<EffectRuntime> r =
            all[i]->instantiate(model.effects[i], model.step_s());
        if (!r || !(r->hooks() & EffectRuntime::OnDrive))
            continue;
        for (int j = 0; j < robot::kJoints; ++j)
            drivers[static_cast<size_t>(j)] += r->drives(j) ? 1 : 0;
    }
    for (int j = 0; j < robot::kJoints; ++j)
        if (drivers[static_cast<size_t>(j)] > 1)
            return j;
    return -1;
}

bool canActTogether(const SimModel& model, const std::string& effect) {
    SimModel m = model;
    effectSettings(m, effect).enabled = true;
    return jointDrivenTwice(m) < 0;
}

double servoTorqueLimit_nm(const SimModel& model, int joint) {
    double limit = model.robot.servo.torque_limit_nm;
    if (model.servos.isDc(joint)) {
        const servo::DcJointServo s = servo::scaledServo(model.servos.dc);
        limit = servo::stallTorque_nm(s.motor, s.supply_v);
    }
    const auto& all = effectRegistry();
    for (size_t i = 0; i < all.size(); ++i)
        if (model.effects[i].enabled)
            limit = all[i]->torqueLimit_nm(model.effects[i], joint, limit);
    return limit;
}

std::string effectNameList() {
    std::string out;
    for (const Effect* e : effectRegistry())
        out += (out.empty() ? "" : ", ") + e->name();
    return out;
}

} // namespace gs::sim
