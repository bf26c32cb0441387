#pragma once
// The joint_friction effect (see joint_friction.cpp). Listed in registry.cpp.
#include "sim/effects/effect.h"

namespace gs::sim {

const Effect& jointFrictionEffect();

} // namespace gs::sim
