#include "sim/effects/effect.h"
#include "sim/model.h"

#include <algorithm>

namespace gs::sim {

EffectSettings Effect::defaults() const {
    EffectSettings s;
    for (const ParameterSpec& p : d_.parameters)
        s.values.push_back(p.defaultValue);
    s.joint = d_.defaultJoint;
    return s;
}

DiagnosisHints floorOnlyHints(std::vector<std::string> fittedWith) {
    DiagnosisHints h;
    h.setups = Setups::Floor;
    h.channels = Channels::AllByDefault;
    h.fittedWithAllChannels = std::move(fittedWith);
    h.evidence = Evidence::Activity;
    return h;
}

namespace {

int readJointName(const JsonReader& at, const std::string& key, const std::string& name) {
    auto idx = parseJointName(name);
    if (!idx)
        at.fail(key, "unknown joint (expected e.g. leg2_femur)", "\"" + name + "\"");
    return *idx;
}

} // namespace

void Effect::readJson(const JsonReader& e, EffectSettings& s) const {
    s.enabled = e.boolean("enabled", true);
    for (size_t i = 0; i < d_.parameters.size(); ++i) {
        const ParameterSpec& p = d_.parameters[i];
        if (!e.has(p.key))
            continue;
        const double v = e.number(p.key);
        if (v < p.min || v > p.max)
            e.fail(p.key,
                   "outside the physical range " + std::to_string(p.min) + " .. " +
                       std::to_string(p.max) + " " + p.unit,
                   std::to_string(v));
        s.values[i] = v;
    }
    if (d_.joints == JointSelector::One && e.has("joint"))
        s.joint = readJointName(e, "joint", e.string("joint"));
    if (d_.joints == JointSelector::List && e.has("joints")) {
        JsonReader joints = e.at("joints");
        for (size_t i = 0; i < joints.size(); ++i)
            s.joints.push_back(readJointName(joints.at(i), "", joints.at(i).asString()));
    }
}

Json Effect::toJson(const EffectSettings& s) const {
    Json e = {{"enabled", s.enabled}};
    for (size_t i = 0; i < d_.parameters.size(); ++i)
        e[d_.parameters[i].key] = s.values[i];
    if (d_.joints == JointSelector::One)
        e["joint"] = jointName(s.joint);
    if (d_.joints == JointSelector::List && !s.joints.empty()) {
        Json joints = Json::array();
        for (int j : s.joints)
            joints.push_back(jointName(j));
        e["joints"] = joints;
    }
    return e;
}

bool jointListed(const std::vector<int>& joints, int joint) {
    return joints.empty() || std::find(joints.begin(), joints.end(), joint) != joints.end();
}

} // namespace gs::sim
