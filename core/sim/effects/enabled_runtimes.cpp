#include "sim/effects/enabled_runtimes.h"
#include "sim/effects/registry.h"

namespace gs::sim {

std::vector<std::unique_ptr<EffectRuntime>> enabledRuntimes(const SimModel& model, double h) {
    std::vector<std::unique_ptr<EffectRuntime>> out;
    const auto& registry = effectRegistry();
    for (size_t i = 0; i < registry.size(); ++i) {
        if (!model.effects[i].enabled)
            continue;
        if (std::unique_ptr<EffectRuntime> r = registry[i]->instantiate(model.effects[i], h))
            out.push_back(std::move(r));
    }
    return out;
}

} // namespace gs::sim
