#include "sim/simulator_impl.h"

#include <algorithm>

namespace gs::sim {

using namespace detail;

void Simulator::Impl::applyServos() {
    const robot::JointArray* applied = &refs_deg;
    if (latencySteps > 0) {
        // The queue holds the last latencySteps references; it starts full of the
        // settling pose, so nothing new arrives before the delay has passed.
        latencyQueue.push_back(refs_deg);
        while (static_cast<int>(latencyQueue.size()) > latencySteps + 1)
            latencyQueue.pop_front();
        applied = &latencyQueue.front();
    }
    sensors.refApplied_deg = *applied;
    const double k = model.base.servoGain_per_s;
    const double wmax = model.base.omegaMax_rad_s;
    const auto& db = model.effects.deadband;
    const double halfBand = db.enabled ? 0.5 * db.width_deg * kDeg : 0.0;
    for (int j = 0; j < robot::kJoints; ++j) {
        JointDrive& d = drives[j];
        if (!d.motorHinge)
            continue;
        // The servo loop acts on the motor-side angle (the link angle without backlash).
        const double err = (*applied)[j] * kDeg - motorAngle(j);
        const double omega = std::abs(err) < halfBand ? 0.0 : std::clamp(k * err, -wmax, wmax);
        d.omega = omega;
        if (!d.hasBacklash) {
            dJointSetHingeParam(d.motorHinge, dParamVel, omega);
            continue;
        }
        const double q = dJointGetHingeAngle(d.motorHinge);
        const double gap = q - d.motor_rad;
        // engage a face only when the link presses into it (not when it has just let go)
        const double relative = dJointGetHingeAngleRate(d.motorHinge) - omega;
        if (d.contact == 0 && gap >= d.halfBand_rad && relative >= 0)
            d.contact = 1;
        else if (d.contact == 0 && gap <= -d.halfBand_rad && relative <= 0)
            d.contact = -1;
        if (d.contact != 0) {
            // engaged: the motor drives the link, held onto the face it touches
            const double edge = d.motor_rad + d.contact * d.halfBand_rad;
            dJointSetHingeParam(d.motorHinge, dParamVel,
                                omega + kBacklashEdgeGain * (edge - q) / h);
            dJointSetHingeParam(d.motorHinge, dParamFMax, d.torqueLimit_nm);
        } else {
            dJointSetHingeParam(d.motorHinge, dParamVel, 0.0);
            dJointSetHingeParam(d.motorHinge, dParamFMax, 0.0); // free inside the band
        }
    }
    if (model.effects.jointFriction.enabled) {
        const auto& f = model.effects.jointFriction;
        for (int j = 0; j < robot::kJoints; ++j) {
            const JointDrive& d = drives[j];
            if (!d.motorHinge)
                continue;
            dJointID hinge = d.motorHinge;
            const double w = dJointGetHingeAngleRate(hinge);
            const double tau = -(f.coulomb_nm * std::tanh(w / 0.02) + f.viscous_nms_per_rad * w);
            dJointAddHingeTorque(hinge, tau);
        }
    }
}

void Simulator::Impl::updateBacklash(int j) {
    JointDrive& d = drives[j];
    const double q = sensors.q_rad[j];
    const double tau = sensors.torque_nm[j];
    constexpr double kReleaseTorque_nm = 1e-4;
    if ((d.contact > 0 && tau > kReleaseTorque_nm) || (d.contact < 0 && tau < -kReleaseTorque_nm))
        d.contact = 0;
    if (d.contact != 0)
        d.motor_rad = q - d.contact * d.halfBand_rad;
    else
        d.motor_rad += d.omega * h;
}

double Simulator::Impl::motorAngle(int joint) const {
    const JointDrive& d = drives[joint];
    if (!d.motorHinge)
        return 0.0;
    return d.hasBacklash ? d.motor_rad : dJointGetHingeAngle(d.motorHinge);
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
