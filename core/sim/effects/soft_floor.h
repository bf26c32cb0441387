#pragma once
// The soft_floor effect (see soft_floor.cpp). Listed in registry.cpp.
#include "sim/effects/effect.h"

namespace gs::sim {

const Effect& softFloorEffect();

} // namespace gs::sim
