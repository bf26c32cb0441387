#pragma once
// The hooks of a model's enabled effects for one simulator, whichever engine runs it.
#include "sim/effects/effect.h"
#include "sim/model.h"

#include <memory>
#include <vector>

namespace gs::sim {

/// One runtime per enabled effect that acts (its instantiate() gave one), in registry order.
std::vector<std::unique_ptr<EffectRuntime>> enabledRuntimes(const SimModel& model, double h);

} // namespace gs::sim
