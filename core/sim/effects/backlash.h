#pragma once
// The backlash effect (see backlash.cpp). Listed in registry.cpp.
#include "sim/effects/effect.h"

namespace gs::sim {

const Effect& backlashEffect();

} // namespace gs::sim
