#include "sim/servo/joint_servo.h"

#include <algorithm>
#include <cmath>

namespace gs::sim::servo {

double stallTorque_nm(const DcMotorParams& p, double supply_v) {
    return outputTorqueConstant(p) * p.maxDuty * supply_v / p.resistance_ohm;
}

DcJointServo scaledServo(const DcJointServo& servo) {
    DcJointServo out = servo;
    if (!(servo.scaleToTorque_nm > 0))
        return out;
    const double s = servo.scaleToTorque_nm / stallTorque_nm(servo.motor, servo.supply_v);
    out.motor.kt_nm_per_a *= std::sqrt(s);
    out.supply_v *= std::sqrt(s);
    out.motor.armature_kgm2 *= s;
    out.scaleToTorque_nm = 0.0;
    return out;
}

double jointServoTorque(const DcJointServo& s, double error_rad, double omega_rad_s,
                        double torqueLimit_nm, double drive) {
    const double duty = drive * dutyCycle(s.motor, s.kp, error_rad);
    const double tau = motorTorque(s.motor, duty, s.supply_v, omega_rad_s, true);
    return std::clamp(tau, -torqueLimit_nm, torqueLimit_nm);
}

} // namespace gs::sim::servo
