#include "common/units.h"
#include "sim/servo/friction.h"
#include "sim/simulator_impl.h"

#include <algorithm>

namespace gs::sim {

using namespace detail;

void Simulator::Impl::applyServos() {
    const robot::JointArray* applied = &refs_deg;
    for (EffectRuntime* e : effects.onCommand)
        applied = &e->command(*applied);
    sensors.refApplied_deg = *applied;
    const double k = model.base.servoGain_per_s;
    const double wmax = model.base.omegaMax_rad_s;
    for (int j = 0; j < robot::kJoints; ++j) {
        JointDrive& d = drives[j];
        if (!d.motorHinge)
            continue;
        // The servo loop of eq. 1 acts on the motor-side angle (the link angle unless an
        // effect drives the joint).
        const double err = (*applied)[j] * kRadPerDeg - motorAngle(j);
        if (d.dc) {
            applyDcServo(j, err);
            continue;
        }
        double omega = std::clamp(k * err, -wmax, wmax);
        for (const EffectRuntime* e : effects.onServo)
            omega = e->servoSpeed(err, omega);
        if (d.owner)
            d.owner->drive(j, d.motorHinge, omega, d.torqueLimit_nm);
        else
            dJointSetHingeParam(d.motorHinge, dParamVel, omega);
    }
    for (const EffectRuntime* e : effects.onTorque)
        e->addTorques(effects.hinges);
}

// The DC servo's torque is applied to the hinge; its angular motor, at speed 0 with the
// friction budget as its force limit, is the friction: ODE finds the sticking torque.
void Simulator::Impl::applyDcServo(int j, double err) {
    JointDrive& d = drives[j];
    const double w = linkRate(j);
    double drive = 1.0; // the OnServo effects (a dead band) gate the drive as eq. 1's speed
    for (const EffectRuntime* e : effects.onServo)
        drive = e->servoSpeed(err, drive);
    d.dcTorque_nm = servo::jointServoTorque(dcServo, err, w, d.torqueLimit_nm, drive);
    FrictionContext fc;
    fc.motorTorque_nm = d.dcTorque_nm;
    fc.omega_rad_s = w;
    for (const EffectRuntime* e : effects.onFriction)
        e->friction(fc);
    const servo::FrictionBudget budget{fc.coulomb_nm, fc.viscous_nms_per_rad};
    dJointSetHingeParam(d.motorHinge, dParamVel, 0.0);
    dJointSetHingeParam(d.motorHinge, dParamFMax, servo::frictionLimit_nm(budget, w));
    dJointAddHingeTorque(d.motorHinge, d.dcTorque_nm);
}

double Simulator::Impl::motorAngle(int joint) const {
    const JointDrive& d = drives[joint];
    if (!d.motorHinge)
        return 0.0;
    return d.owner ? d.owner->motorAngle(joint, d.motorHinge) : dJointGetHingeAngle(d.motorHinge);
}

double Simulator::Impl::linkAngle(int joint) const {
    const JointDrive& d = drives[joint];
    if (!d.motorHinge)
        return 0.0;
    return dJointGetHingeAngle(d.motorHinge);
}

double Simulator::Impl::linkRate(int joint) const {
    const JointDrive& d = drives[joint];
    if (!d.motorHinge)
        return 0.0;
    return dJointGetHingeAngleRate(d.motorHinge);
}

} // namespace gs::sim
