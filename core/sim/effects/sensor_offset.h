#pragma once
// The sensor_offset effect (see sensor_offset.cpp). Listed in registry.cpp.
#include "sim/effects/effect.h"

namespace gs::sim {

const Effect& sensorOffsetEffect();

} // namespace gs::sim
