#pragma once
// The six servo friction models that Rhoban's bam compares (Duclusaud & Passault,
// "Extended friction models for the physics simulation of servo actuators", 2024), as a
// friction budget: the largest torque friction can oppose the motion with,
//   tau_fm = Coulomb part (+ Stribeck, + load-dependent parts) and a viscous coefficient b.
// The simulator applies -sign(tau_stop) min(|tau_stop|, tau_fm + b |w|), tau_stop being the
// torque that would stop the joint within one step (frictionTorque). Pure functions, SI units.
//   M1 Coulomb + viscous                         tau_fm = f0
//   M2 + Stribeck                                + s(w) fs,          s = exp(-|w/ws|^alpha)
//   M3 load-dependent (no Stribeck)              f0 + mu |tau_e - tau_m|
//   M4 load-dependent Stribeck                   M3 + s fs + s mu_s |tau_e - tau_m|
//   M5 drive/back-drive asymmetry                f0 + |mu_e tau_e - mu_m tau_m|
//                                                + s fs + s |mu_es tau_e - mu_ms tau_m|
//   M6 M5 + quadratic load term, only when motor and load torques oppose each other:
//        + s q_e tau_e^2 while the motor wins (|tau_e| < |tau_m|, driving),
//        + s q_m tau_m^2 while the load wins (|tau_e| > |tau_m|, back-driven).
// tau_m: the motor's torque, tau_e: the external (gravity) torque at the joint, w: speed.
#include "sim/servo/parameter_spec.h"
#include <optional>

#include <string>
#include <vector>

namespace gs::sim::servo {

enum class FrictionModel { M1, M2, M3, M4, M5, M6 };

std::string frictionModelName(FrictionModel m); // "m1" .. "m6"
std::optional<FrictionModel> parseFrictionModel(const std::string& name);
/// One line: what the model adds ("Coulomb + viscous", ...).
std::string frictionModelTitle(FrictionModel m);

struct FrictionParams {
    double base_nm = 0.05;                // f0: Coulomb friction, always present [N m]
    double stribeck_nm = 0.05;            // fs: extra friction at rest (M2, M4-M6) [N m]
    double loadBase = 0.05;               // mu: per N m of gearbox torque (M3, M4) [1]
    double loadStribeck = 0.05;           // mu_s: same, at rest (M4) [1]
    double loadMotor = 0.05;              // mu_m: per N m of motor torque (M5, M6) [1]
    double loadExternal = 0.05;           // mu_e: per N m of external torque (M5, M6) [1]
    double loadMotorStribeck = 0.05;      // mu_ms (M5, M6) [1]
    double loadExternalStribeck = 0.05;   // mu_es (M5, M6) [1]
    double loadMotorQuad_per_nm = 0.0;    // q_m: back-driven quadratic term (M6) [1/(N m)]
    double loadExternalQuad_per_nm = 0.0; // q_e: driving quadratic term (M6) [1/(N m)]
    double stribeckSpeed_rad_s = 0.2;     // ws (M2, M4-M6) [rad/s]
    double stribeckAlpha = 1.35;          // alpha: Stribeck curve exponent (M2, M4-M6) [1]
    double viscous_nms_per_rad = 0.1;     // b: viscous friction [N m s/rad]
};

struct FrictionBudget {
    double coulomb_nm = 0;          // tau_fm
    double viscous_nms_per_rad = 0; // b
};

FrictionBudget frictionBudget(FrictionModel model, const FrictionParams& p, double motorTorque_nm,
                              double externalTorque_nm, double omega_rad_s);

/// The friction torque applied over one step: -sign(tau_stop) min(|tau_stop|,
/// tau_fm + b |w|) — it stops the joint (sticks) when it can, opposes the motion otherwise.
double frictionTorque(const FrictionBudget& budget, double omega_rad_s, double stopTorque_nm);

/// The parameter specs (name as bam names it, unit, default, bounds, meaning) and which of
/// them a model uses.
using FrictionParameterSpec = ParameterSpec;
const std::vector<FrictionParameterSpec>& frictionParameterSpecs();
std::vector<std::string> frictionParameterNames(FrictionModel model);
/// Reads / writes a parameter by name; throws std::out_of_range for another name.
double& frictionParameter(FrictionParams& p, const std::string& name);

} // namespace gs::sim::servo
