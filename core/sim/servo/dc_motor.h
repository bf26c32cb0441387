#pragma once
// A DC-motor position servo (hobby servos such as the Feetech STS3215): the firmware's
// P-controller sets a PWM duty, the H-bridge applies duty x supply voltage to the winding,
// the motor's torque is kt x current, the back-EMF kt x speed opposes the voltage, and a
// gearbox multiplies torque and divides speed. Torque off opens the bridge: no current, the
// output free-wheels (friction still acts). Pure functions, SI units, output side.
#include "sim/servo/parameter_spec.h"

#include <string>
#include <vector>

namespace gs::sim::servo {

struct DcMotorParams {
    /// Motor torque constant (= back-EMF constant) [N m/A = V s/rad], motor side.
    double kt_nm_per_a = 3.607;
    /// Winding resistance [ohm].
    double resistance_ohm = 9.817;
    /// Gear ratio N (motor turns per output turn): output torque N kt i, back-EMF N kt w.
    /// With N = 1, kt is the effective output-side constant that bam identifies.
    double gearRatio = 1.0;
    /// Reflected armature inertia at the output [kg m^2] (N^2 x rotor inertia).
    double armature_kgm2 = 0.02777;
    /// Firmware duty per (kp x rad of error): duty = kp x errorGain x error (README: 0.16489).
    double errorGain_per_rad = 0.16489;
    /// Duty limit (the bridge's full on).
    double maxDuty = 1.0;
};

/// duty = clamp(kp x errorGain x error, -maxDuty, maxDuty).
double dutyCycle(const DcMotorParams& p, double kp, double error_rad);

/// Output torque [N m] at a duty, a supply voltage and an output speed: with the bridge
/// driving, N kt (duty V - N kt w) / R; with torque off, 0 (free-wheeling).
double motorTorque(const DcMotorParams& p, double duty, double supply_v, double omega_rad_s,
                   bool torqueEnabled);

/// Effective output-side constants: N kt [N m/A] and the inertia the joint adds.
double outputTorqueConstant(const DcMotorParams& p);

/// Name, unit, default, bounds of each parameter (for files, identification and messages).
const std::vector<ParameterSpec>& dcMotorParameterSpecs();
/// Reads / writes a parameter by its spec name; throws std::out_of_range for another name.
double& dcMotorParameter(DcMotorParams& p, const std::string& name);

} // namespace gs::sim::servo
