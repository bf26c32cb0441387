#pragma once
// The weak_servo effect (see weak_servo.cpp). Listed in registry.cpp.
#include "sim/effects/effect.h"

namespace gs::sim {

const Effect& weakServoEffect();

} // namespace gs::sim
