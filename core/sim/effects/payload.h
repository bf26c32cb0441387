#pragma once
// The payload effect (see payload.cpp). Listed in registry.cpp.
#include "sim/effects/effect.h"

namespace gs::sim {

const Effect& payloadEffect();

} // namespace gs::sim
