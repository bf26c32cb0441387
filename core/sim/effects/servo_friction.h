#pragma once
// The servo friction family (see servo_friction.cpp): the six terms of the friction models
// that Rhoban's bam compares (M1-M6), each an effect of the bench's servo, and bam's models
// as sets of them. Listed in registry.cpp.
#include "sim/effects/effect.h"

#include <optional>
#include <string>
#include <vector>

namespace gs::sim {

const Effect& coulombViscousEffect(); // M1: Coulomb + viscous
const Effect& stribeckEffect();       // M2's term: extra friction at rest
const Effect& loadFrictionEffect();   // M3's term: per N m of gearbox torque
const Effect& loadStribeckEffect();   // M4's term: the same, at rest
const Effect& driveAsymmetryEffect(); // M5's terms: motor and external torque apart
const Effect& quadraticLoadEffect();  // M6's term: quadratic while torques oppose

/// Whether a servo friction effect's term depends on the joint's motor or load torque
/// (load_friction, load_stribeck, drive_asymmetry, quadratic_load) rather than on its speed.
bool servoFrictionUsesLoad(const Effect& effect);

/// bam's model Mn (1..6) as the effects it is made of, in registry order:
/// M1 = Coulomb + viscous, M2 = M1 + Stribeck, M3 = M1 + load, M4 = M3 + Stribeck + load
/// Stribeck, M5 = M2 + drive asymmetry, M6 = M5 + quadratic load.
std::vector<const Effect*> bamFrictionModel(int model);
/// Parses "m1".."m6" (or "M1".."M6").
std::optional<int> parseBamFrictionModel(const std::string& name);
/// The bam model whose effects are exactly the enabled servo friction effects, 0 if none is.
int bamFrictionModelOf(const EffectSet& effects);

} // namespace gs::sim
