#pragma once
// How a servo's friction budget acts over one step: the largest torque friction can oppose
// the motion with is tau_fm + b |w| (the budget; the friction effects of
// sim/effects/servo_friction.h build it, bam's models M1-M6 are sets of them), and the
// friction torque is -sign(tau_stop) min(|tau_stop|, tau_fm + b |w|), tau_stop being the
// torque that would stop the joint within the step: it sticks when it can and opposes the
// motion otherwise. Pure functions, SI units.

namespace gs::sim::servo {

struct FrictionBudget {
    double coulomb_nm = 0;          // tau_fm
    double viscous_nms_per_rad = 0; // b
};

/// The largest torque friction opposes the motion with at this speed: tau_fm + b |w|. An
/// engine whose joint motor finds the sticking torque itself (ODE's hinge motor at speed 0
/// with this as its force limit, the robot's DC servos) needs only this.
double frictionLimit_nm(const FrictionBudget& budget, double omega_rad_s);

double frictionTorque(const FrictionBudget& budget, double omega_rad_s, double stopTorque_nm);

} // namespace gs::sim::servo
