#pragma once
// The deadband effect (see deadband.cpp). Listed in registry.cpp.
#include "sim/effects/effect.h"

namespace gs::sim {

const Effect& deadbandEffect();

} // namespace gs::sim
