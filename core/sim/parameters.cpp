#include "sim/parameters.h"
#include "common/error.h"

#include <functional>
#include <map>

namespace gs::sim {

namespace {

struct Accessor {
    std::function<double&(SimModel&)> ref;
};

const std::map<std::string, Accessor>& accessors() {
    static const std::map<std::string, Accessor> table = {
        {"trunk_mass", {[](SimModel& m) -> double& { return m.base.trunkMass_kg; }}},
        {"coxa_mass", {[](SimModel& m) -> double& { return m.base.coxaMass_kg; }}},
        {"femur_mass", {[](SimModel& m) -> double& { return m.base.femurMass_kg; }}},
        {"tibia_mass", {[](SimModel& m) -> double& { return m.base.tibiaMass_kg; }}},
        {"k", {[](SimModel& m) -> double& { return m.base.servoGain_per_s; }}},
        {"omega_max", {[](SimModel& m) -> double& { return m.base.omegaMax_rad_s; }}},
        {"backlash.width_deg",
         {[](SimModel& m) -> double& { return m.effects.backlash.width_deg; }}},
        {"latency.delay_ms", {[](SimModel& m) -> double& { return m.effects.latency.delay_ms; }}},
        {"joint_friction.coulomb_nm",
         {[](SimModel& m) -> double& { return m.effects.jointFriction.coulomb_nm; }}},
        {"joint_friction.viscous_nms",
         {[](SimModel& m) -> double& { return m.effects.jointFriction.viscous_nms_per_rad; }}},
        {"deadband.width_deg",
         {[](SimModel& m) -> double& { return m.effects.deadband.width_deg; }}},
        {"soft_floor.stiffness_n_per_m",
         {[](SimModel& m) -> double& { return m.effects.softFloor.stiffness_n_per_m; }}},
        {"soft_floor.damping_ns_per_m",
         {[](SimModel& m) -> double& { return m.effects.softFloor.damping_ns_per_m; }}},
        {"foot_friction.mu", {[](SimModel& m) -> double& { return m.effects.footFriction.mu; }}},
        {"payload.mass_kg", {[](SimModel& m) -> double& { return m.effects.payload.mass_kg; }}},
        {"payload.x_m", {[](SimModel& m) -> double& { return m.effects.payload.offsetX_m; }}},
        {"payload.y_m", {[](SimModel& m) -> double& { return m.effects.payload.offsetY_m; }}},
        {"weak_servo.torque_nm",
         {[](SimModel& m) -> double& { return m.effects.weakServo.torqueLimit_nm; }}},
        {"sensor_offset.offset_deg",
         {[](SimModel& m) -> double& { return m.effects.sensorOffset.offset_deg; }}},
    };
    return table;
}

} // namespace

const std::vector<ParameterInfo>& allParameters() {
    static const std::vector<ParameterInfo> params = {
        {"trunk_mass", "", "kg", "mass of the trunk with electronics and battery", 0.5, 2.0, 1.010},
        {"coxa_mass", "", "kg", "mass of each coxa link", 0.01, 0.12, 0.040},
        {"femur_mass", "", "kg", "mass of each femur link (with its servo)", 0.02, 0.2, 0.080},
        {"tibia_mass", "", "kg", "mass of each tibia link", 0.02, 0.2, 0.070},
        {"k", "", "1/s", "servo P-gain of eq. 1: target speed per unit angle error", 2.0, 30.0,
         8.0},
        {"omega_max", "", "rad/s", "maximum joint speed of the servo", 1.0, 10.0, 4.0},
        {"backlash.width_deg", "backlash", "deg", "full width of the gear's lost-motion band", 0.1,
         10.0, 2.0},
        {"latency.delay_ms", "latency", "ms",
         "delay between sending a reference and the servo using it", 1.0, 150.0, 20.0},
        {"joint_friction.coulomb_nm", "joint_friction", "N m",
         "Coulomb friction torque in each joint", 0.0, 0.5, 0.05},
        {"joint_friction.viscous_nms", "joint_friction", "N m s/rad",
         "viscous friction in each joint", 0.0, 0.2, 0.01},
        {"deadband.width_deg", "deadband", "deg", "servo dead band: no correction below half of it",
         0.1, 10.0, 1.0},
        {"soft_floor.stiffness_n_per_m", "soft_floor", "N/m", "floor contact stiffness per foot",
         200.0, 50000.0, 5000.0},
        {"soft_floor.damping_ns_per_m", "soft_floor", "N s/m", "floor contact damping per foot",
         1.0, 500.0, 50.0},
        {"foot_friction.mu", "foot_friction", "", "foot-floor friction coefficient", 0.1, 3.0, 0.6},
        {"payload.mass_kg", "payload", "kg", "extra mass carried on the trunk", 0.0, 1.0, 0.2},
        {"payload.x_m", "payload", "m", "payload offset to the right of the trunk centre", -0.06,
         0.06, 0.0},
        {"payload.y_m", "payload", "m", "payload offset forward of the trunk centre", -0.11, 0.11,
         0.0},
        {"weak_servo.torque_nm", "weak_servo", "N m", "torque limit of the weak servo", 0.05, 0.9,
         0.45},
        {"sensor_offset.offset_deg", "sensor_offset", "deg", "offset of one joint's angle sensor",
         -10.0, 10.0, 2.0},
    };
    return params;
}

const ParameterInfo& parameterInfo(const std::string& name) {
    for (const auto& p : allParameters())
        if (p.name == name)
            return p;
    throwInputError("", "parameter", "unknown parameter", name);
}

const std::vector<EffectInfo>& allEffects() {
    static const std::vector<EffectInfo> effects = {
        {"backlash",
         "gear lost motion: the link moves freely inside a band around the motor angle",
         "joint angles and foot positions just after each reversal of joint velocity; stand steps",
         {"backlash.width_deg"}},
        {"latency",
         "the servo acts on each reference a fixed time after it was sent",
         "every response starts late by the same time: stand steps and gaits alike",
         {"latency.delay_ms"}},
        {"joint_friction",
         "Coulomb and viscous friction in the joints",
         "only where the 0.9 N m motor saturates: loaded joints in gaits, fast steps",
         {"joint_friction.coulomb_nm", "joint_friction.viscous_nms"}},
        {"deadband",
         "the servo ignores angle errors smaller than half the band",
         "steady-state offsets after small steps; settling that stops short of the reference",
         {"deadband.width_deg"}},
        {"soft_floor",
         "the floor (or foot pad) yields like a spring-damper",
         "trunk height and bounce on the floor only; invisible on the stand",
         {"soft_floor.stiffness_n_per_m", "soft_floor.damping_ns_per_m"}},
        {"foot_friction",
         "the feet slip: floor friction lower than assumed",
         "distance covered by gaits, yaw drift; invisible on the stand",
         {"foot_friction.mu"}},
        {"payload",
         "an extra mass carried on the trunk at an offset",
         "trunk height, tilt and gait distance on the floor; invisible on the stand",
         {"payload.mass_kg", "payload.x_m", "payload.y_m"}},
        {"weak_servo",
         "one servo delivers less torque than the rest",
         "that joint lags under load: its leg in gaits and the trunk lift",
         {"weak_servo.torque_nm"},
         true},
        {"sensor_offset",
         "one joint's angle sensor reads with a constant offset",
         "a constant offset in that joint's measured angle in every experiment",
         {"sensor_offset.offset_deg"},
         true},
    };
    return effects;
}

const EffectInfo* findEffect(const std::string& name) {
    for (const auto& e : allEffects())
        if (e.name == name)
            return &e;
    return nullptr;
}

std::vector<std::string> baseParameterNames() {
    return {"trunk_mass", "coxa_mass", "femur_mass", "tibia_mass", "k", "omega_max"};
}

double getParameter(const SimModel& model, const std::string& name) {
    auto it = accessors().find(name);
    if (it == accessors().end())
        throwInputError("", "parameter", "unknown parameter", name);
    return it->second.ref(const_cast<SimModel&>(model));
}

void setParameter(SimModel& model, const std::string& name, double value) {
    auto it = accessors().find(name);
    if (it == accessors().end())
        throwInputError("", "parameter", "unknown parameter", name);
    it->second.ref(model) = value;
}

namespace {
bool* enabledFlag(SimModel& m, const std::string& effect) {
    Effects& e = m.effects;
    if (effect == "backlash")
        return &e.backlash.enabled;
    if (effect == "latency")
        return &e.latency.enabled;
    if (effect == "joint_friction")
        return &e.jointFriction.enabled;
    if (effect == "deadband")
        return &e.deadband.enabled;
    if (effect == "soft_floor")
        return &e.softFloor.enabled;
    if (effect == "foot_friction")
        return &e.footFriction.enabled;
    if (effect == "payload")
        return &e.payload.enabled;
    if (effect == "weak_servo")
        return &e.weakServo.enabled;
    if (effect == "sensor_offset")
        return &e.sensorOffset.enabled;
    return nullptr;
}
} // namespace

bool effectEnabled(const SimModel& model, const std::string& effect) {
    bool* flag = enabledFlag(const_cast<SimModel&>(model), effect);
    if (!flag)
        throwInputError("", "effect", "unknown effect", effect);
    return *flag;
}

void setEffectEnabled(SimModel& model, const std::string& effect, bool enabled) {
    bool* flag = enabledFlag(model, effect);
    if (!flag)
        throwInputError("", "effect", "unknown effect", effect);
    *flag = enabled;
}

std::vector<std::string> enabledEffects(const SimModel& model) {
    std::vector<std::string> out;
    for (const auto& e : allEffects())
        if (effectEnabled(model, e.name))
            out.push_back(e.name);
    return out;
}

std::vector<std::string> freeParameterNames(const SimModel& model) {
    std::vector<std::string> names = baseParameterNames();
    for (const auto& e : allEffects())
        if (effectEnabled(model, e.name))
            names.insert(names.end(), e.parameters.begin(), e.parameters.end());
    return names;
}

} // namespace gs::sim
