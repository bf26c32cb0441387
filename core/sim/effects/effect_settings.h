#pragma once
// The state of the effects in a model (SimModel::effects): one EffectSettings per effect of
// the registry (core/sim/effects/registry.h), in registry order. A plain value: copying a
// model copies its effects. Code outside core/sim/effects reaches an effect's settings by
// its name (effectSettings() in registry.h), never by a member of its own.
#include <string>
#include <vector>

namespace gs::sim {

struct EffectSettings {
    bool enabled = false;
    std::vector<double> values; // one per parameter of the effect, in its declared order
    int joint = -1;             // JointSelector::One: the joint (leg*3 + j)
    std::vector<int> joints;    // JointSelector::List: the joints, empty = all 18
};

/// The settings of every effect of the registry, each at its defaults and off until enabled.
class EffectSet {
public:
    EffectSet();
    size_t size() const { return items_.size(); }
    EffectSettings& operator[](size_t index) { return items_[index]; }
    const EffectSettings& operator[](size_t index) const { return items_[index]; }

private:
    std::vector<EffectSettings> items_;
};

} // namespace gs::sim
