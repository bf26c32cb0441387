#include "sim/servo/dc_motor.h"

#include <algorithm>
#include <stdexcept>

namespace gs::sim::servo {

double dutyCycle(const DcMotorParams& p, double kp, double error_rad) {
    return std::clamp(kp * p.errorGain_per_rad * error_rad, -p.maxDuty, p.maxDuty);
}

double outputTorqueConstant(const DcMotorParams& p) {
    return p.gearRatio * p.kt_nm_per_a;
}

double motorTorque(const DcMotorParams& p, double duty, double supply_v, double omega_rad_s,
                   bool torqueEnabled) {
    if (!torqueEnabled)
        return 0.0; // bridge open: no current flows, no back-EMF braking
    const double k = outputTorqueConstant(p);
    const double current_a = (duty * supply_v - k * omega_rad_s) / p.resistance_ohm;
    return k * current_a;
}

const std::vector<ParameterSpec>& dcMotorParameterSpecs() {
    static const std::vector<ParameterSpec> specs = {
        {"kt", "N m/A", 3.607, 0.05, 10.0, "torque constant (= back-EMF constant), motor side"},
        {"R", "ohm", 9.817, 0.1, 30.0, "winding resistance"},
        {"gear_ratio", "1", 1.0, 1.0, 1000.0, "motor turns per output turn"},
        {"armature", "kg m^2", 0.02777, 1e-5, 0.1, "reflected armature inertia at the output"},
        {"error_gain", "1/rad", 0.16489, 0.01, 1.0, "duty per kp per rad of position error"},
        {"max_duty", "1", 1.0, 0.1, 1.0, "duty limit"},
    };
    return specs;
}

double& dcMotorParameter(DcMotorParams& p, const std::string& name) {
    if (name == "kt")
        return p.kt_nm_per_a;
    if (name == "R")
        return p.resistance_ohm;
    if (name == "gear_ratio")
        return p.gearRatio;
    if (name == "armature")
        return p.armature_kgm2;
    if (name == "error_gain")
        return p.errorGain_per_rad;
    if (name == "max_duty")
        return p.maxDuty;
    throw std::out_of_range("no DC-motor parameter named " + name);
}

} // namespace gs::sim::servo
