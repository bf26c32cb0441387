#pragma once
// A DC-motor servo on a robot joint (a bench-identified servo put on Ragno, docs/model-format.md
// `servo`): the law of dc_motor.h with the robot's supply voltage and P-gain register,
// optionally scaled to another stall torque, limited at the joint's torque limit. Pure
// functions, engine-neutral: the simulator applies the torque, the friction budget
// (friction.h) and the armature to its own joint.
#include "sim/servo/dc_motor.h"

namespace gs::sim::servo {

struct DcJointServo {
    DcMotorParams motor;
    /// The supply voltage [V]. Default: the logs' nominal 15 V that the bench identification
    /// used (docs/bench-setup.md: the fitted kt and R belong to it).
    double supply_v = 15.0;
    /// The firmware's P-gain register (the Feetech STS factory value is 32).
    double kp = 32.0;
    /// > 0: scale the motor so that its stall torque is this [N m]; 0 = as identified.
    double scaleToTorque_nm = 0.0;
};

/// The torque at full duty and rest: N kt maxDuty V / R.
double stallTorque_nm(const DcMotorParams& p, double supply_v);

/// The servo as it acts. With scaleToTorque_nm > 0 and s = target / stall torque, the torque
/// constant and the supply voltage are both multiplied by sqrt(s) and the armature by s: the
/// stall torque becomes the target, the back-EMF damping N^2 kt^2 / R and the armature scale
/// with it, the no-load speed V / (N kt) and the duty law stay. Every torque of the servo's
/// own motion scales by s, so its unloaded response (bandwidth, damping ratio) is the
/// identified one: a smaller servo of the same series.
DcJointServo scaledServo(const DcJointServo& servo);

/// The output torque [N m] for a position error and an output speed: duty from the
/// P-controller, torque from the DC motor, clamped at +-torqueLimit_nm (the servo's current
/// limit: its stall torque, or lower where an effect weakens it). `drive` scales the duty
/// (1; 0 inside a dead band).
double jointServoTorque(const DcJointServo& scaled, double error_rad, double omega_rad_s,
                        double torqueLimit_nm, double drive = 1.0);

} // namespace gs::sim::servo
