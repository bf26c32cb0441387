#pragma once
// The identifiable parameters of a model, by name, with their physical meaning, units,
// bounds and defaults: the six base parameters and each effect's parameters. Identification
// and diagnosis work on vectors of these.
#include "sim/effects/registry.h"
#include "sim/model.h"

#include <map>
#include <string>
#include <vector>

namespace gs::sim {

struct ParameterInfo {
    std::string name;   // "k", "backlash.width_deg"
    std::string effect; // "" for base parameters, else the effect's name
    std::string unit;
    std::string meaning;
    double min = 0, max = 0, defaultValue = 0;
};

struct EffectInfo {
    std::string name;     // "backlash"
    std::string meaning;  // one sentence of physics
    std::string evidence; // which experiments can see it
    std::vector<std::string> parameters;
    bool perJoint = false; // has a "joint" selector (JointSelector::One)
};

const std::vector<ParameterInfo>& allParameters();
const ParameterInfo& parameterInfo(const std::string& name); // throws InputError if unknown
const std::vector<EffectInfo>& allEffects();
const EffectInfo* findEffect(const std::string& name);
std::vector<std::string> baseParameterNames();

double getParameter(const SimModel& model, const std::string& name);
void setParameter(SimModel& model, const std::string& name, double value);

bool effectEnabled(const SimModel& model, const std::string& effect);
void setEffectEnabled(SimModel& model, const std::string& effect, bool enabled);
std::vector<std::string> enabledEffects(const SimModel& model);

/// Base parameters plus the parameters of every enabled effect.
std::vector<std::string> freeParameterNames(const SimModel& model);
/// Each of freeParameterNames(model) with its value in `model`.
std::map<std::string, double> freeParameterValues(const SimModel& model);

} // namespace gs::sim
