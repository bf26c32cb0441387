#include "sim/parameters.h"
#include "common/error.h"
#include "sim/effects/registry.h"

#include <functional>
#include <map>

namespace gs::sim {

namespace {

const std::map<std::string, std::function<double&(SimModel&)>>& baseAccessors() {
    static const std::map<std::string, std::function<double&(SimModel&)>> table = {
        {"trunk_mass", [](SimModel& m) -> double& { return m.base.trunkMass_kg; }},
        {"coxa_mass", [](SimModel& m) -> double& { return m.base.coxaMass_kg; }},
        {"femur_mass", [](SimModel& m) -> double& { return m.base.femurMass_kg; }},
        {"tibia_mass", [](SimModel& m) -> double& { return m.base.tibiaMass_kg; }},
        {"k", [](SimModel& m) -> double& { return m.base.servoGain_per_s; }},
        {"omega_max", [](SimModel& m) -> double& { return m.base.omegaMax_rad_s; }},
    };
    return table;
}

/// "backlash.width_deg" → its value in the model; throws InputError if unknown.
double& parameterRef(SimModel& model, const std::string& name) {
    auto it = baseAccessors().find(name);
    if (it != baseAccessors().end())
        return it->second(model);
    const size_t dot = name.find('.');
    if (dot != std::string::npos) {
        const int e = effectIndex(name.substr(0, dot));
        if (e >= 0) {
            const auto& params = effectRegistry()[static_cast<size_t>(e)]->description().parameters;
            for (size_t i = 0; i < params.size(); ++i)
                if (params[i].key == name.substr(dot + 1))
                    return model.effects[static_cast<size_t>(e)].values[i];
        }
    }
    throwInputError("", "parameter", "unknown parameter", name);
}

} // namespace

const std::vector<ParameterInfo>& allParameters() {
    static const std::vector<ParameterInfo> params = [] {
        std::vector<ParameterInfo> out = {
            {"trunk_mass", "", "kg", "mass of the trunk with electronics and battery", 0.5, 2.0,
             1.010},
            {"coxa_mass", "", "kg", "mass of each coxa link", 0.01, 0.12, 0.040},
            {"femur_mass", "", "kg", "mass of each femur link (with its servo)", 0.02, 0.2, 0.080},
            {"tibia_mass", "", "kg", "mass of each tibia link", 0.02, 0.2, 0.070},
            {"k", "", "1/s", "servo P-gain of eq. 1: target speed per unit angle error", 2.0, 30.0,
             8.0},
            {"omega_max", "", "rad/s", "maximum joint speed of the servo", 1.0, 10.0, 4.0},
        };
        for (const Effect* e : effectRegistry())
            for (const ParameterSpec& p : e->description().parameters)
                out.push_back({e->name() + "." + p.key, e->name(), p.unit, p.meaning, p.min, p.max,
                               p.defaultValue});
        return out;
    }();
    return params;
}

const ParameterInfo& parameterInfo(const std::string& name) {
    for (const auto& p : allParameters())
        if (p.name == name)
            return p;
    throwInputError("", "parameter", "unknown parameter", name);
}

const std::vector<EffectInfo>& allEffects() {
    static const std::vector<EffectInfo> effects = [] {
        std::vector<EffectInfo> out;
        for (const Effect* e : effectRegistry()) {
            const EffectDescription& d = e->description();
            EffectInfo info{d.name, d.physics, d.evidence, {}, d.joints == JointSelector::One};
            for (const ParameterSpec& p : d.parameters)
                info.parameters.push_back(d.name + "." + p.key);
            out.push_back(info);
        }
        return out;
    }();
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
    return parameterRef(const_cast<SimModel&>(model), name);
}

void setParameter(SimModel& model, const std::string& name, double value) {
    parameterRef(model, name) = value;
}

bool effectEnabled(const SimModel& model, const std::string& effect) {
    return effectSettings(model, effect).enabled;
}

void setEffectEnabled(SimModel& model, const std::string& effect, bool enabled) {
    effectSettings(model, effect).enabled = enabled;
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

std::map<std::string, double> freeParameterValues(const SimModel& model) {
    std::map<std::string, double> values;
    for (const auto& name : freeParameterNames(model))
        values[name] = getParameter(model, name);
    return values;
}

} // namespace gs::sim
