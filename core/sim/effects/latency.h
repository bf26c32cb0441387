#pragma once
// The latency effect (see latency.cpp). Listed in registry.cpp.
#include "sim/effects/effect.h"

namespace gs::sim {

const Effect& latencyEffect();

} // namespace gs::sim
