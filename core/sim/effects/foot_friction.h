#pragma once
// The foot_friction effect (see foot_friction.cpp). Listed in registry.cpp.
#include "sim/effects/effect.h"

namespace gs::sim {

const Effect& footFrictionEffect();

} // namespace gs::sim
