#pragma once
// The gear_compliance effect (see gear_compliance.cpp). Listed in registry.cpp.
#include "sim/effects/effect.h"

namespace gs::sim {

const Effect& gearComplianceEffect();

} // namespace gs::sim
