#include "gait/rules.h"

namespace gs::gait {

namespace {

LegDerivation directSource(const GaitRules& rules, int leg) {
    LegDerivation d;
    d.root = leg;
    if (rules.contralateral && leg >= 3) {
        d.source = leg - 3;
        d.rule = "contralateral";
    } else if (rules.ipsilateral && leg % 3 != 0 && !(rules.ipsilateralRightOnly && leg >= 3)) {
        d.source = leg - 1;
        d.rule = "ipsilateral";
    }
    return d;
}

} // namespace

LegDerivation legDerivation(const GaitRules& rules, int leg) {
    LegDerivation d = directSource(rules, leg);
    int current = leg;
    bool shifted = false;
    while (true) {
        LegDerivation step = directSource(rules, current);
        if (step.source < 0)
            break;
        shifted = !shifted;
        current = step.source;
    }
    d.root = current;
    d.shifted = shifted;
    return d;
}

std::vector<int> freeLegs(const GaitRules& rules) {
    std::vector<int> legs;
    for (int leg = 0; leg < robot::kLegs; ++leg)
        if (isFreeLeg(rules, leg))
            legs.push_back(leg);
    return legs;
}

std::string rulesText(const GaitRules& rules) {
    std::string out;
    auto add = [&out](bool on, const char* name) {
        if (!on)
            return;
        if (!out.empty())
            out += "+";
        out += name;
    };
    add(rules.periodic, "periodic");
    add(rules.contralateral, "contralateral");
    add(rules.ipsilateral, rules.ipsilateralRightOnly ? "ipsilateral-right" : "ipsilateral");
    return out.empty() ? "none" : out;
}

} // namespace gs::gait
