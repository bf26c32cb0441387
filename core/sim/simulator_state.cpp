#include "common/units.h"
#include "robot/kinematics.h"
#include "sim/simulator_impl.h"

#include <cmath>

namespace gs::sim {

using namespace detail;

void Simulator::Impl::rawStep() {
    applyServos();
    collideWithFloor();
    if (model.solver.stepper == Stepper::Exact)
        dWorldStep(world, h);
    else
        dWorldQuickStep(world, h);
    dJointGroupEmpty(contacts);
    if (hasDrives) {
        stepped = true;
        readSensors();
        stepped = false;
    }
}

void Simulator::Impl::readSensors() {
    const robot::RobotDescription& r = model.robot;
    const Eigen::Vector3d pos = toEigen(dBodyGetPosition(trunk));
    const Eigen::Matrix3d rot = rotationOf(trunk);
    sensors.t_s = time;
    sensors.trunkPos_m = headingInv * (pos - startPos) +
                         Eigen::Vector3d(0, 0, setup == Setup::Floor ? startPos.z() : 0.0);
    sensors.trunkRot = headingInv * rot;
    sensors.trunkVel_m_s = headingInv * toEigen(dBodyGetLinearVel(trunk));
    sensors.trunkAngVel_rad_s = headingInv * toEigen(dBodyGetAngularVel(trunk));
    const Eigen::Matrix3d rotT = rot.transpose();
    for (int j = 0; j < robot::kJoints; ++j) {
        const JointDrive& d = drives[j];
        sensors.q_rad[j] = linkAngle(j);
        sensors.qdot_rad_s[j] = linkRate(j);
        sensors.qMeasured_deg[j] = sensors.q_rad[j] / kRadPerDeg;
        if (!d.motorHinge) {
            sensors.torque_nm[j] = 0;
            continue;
        }
        const Eigen::Vector3d axis = rotationOf(d.parent) * d.axisLocalParent;
        // Feedback torque is about body 1's centre of mass; move it to the anchor so that
        // its component along the axis is the motor's (and stops') torque alone.
        dVector3 anchor;
        dJointGetHingeAnchor(d.motorHinge, anchor);
        const Eigen::Vector3d lever =
            toEigen(anchor) - toEigen(dBodyGetPosition(dJointGetBody(d.motorHinge, 0)));
        const Eigen::Vector3d tauAnchor =
            toEigen(d.feedback.t1) - lever.cross(toEigen(d.feedback.f1));
        sensors.torque_nm[j] = tauAnchor.dot(axis);
        if (d.dc) // the motor's torque is applied, not a constraint: feedback holds friction
            sensors.torque_nm[j] += d.dcTorque_nm;
        if (d.owner && stepped)
            d.owner->afterStep(j, sensors.q_rad[j], sensors.torque_nm[j]);
    }
    for (const EffectRuntime* e : effects.onSensors)
        e->sense(sensors);
    const double lt = r.tibia.length_m;
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        if (!legMask[leg]) {
            sensors.foot_trunk_m[leg] = robot::footPosition(r, leg, robot::LegAngles::Zero());
            sensors.foot_world_m[leg] = rot * sensors.foot_trunk_m[leg] + pos;
            continue;
        }
        dVector3 tip;
        dBodyGetRelPointPos(links[linkIndex[leg][2]].body, 0.5 * lt, 0, 0, tip);
        const Eigen::Vector3d world = toEigen(tip);
        sensors.foot_world_m[leg] = headingInv * (world - startPos) +
                                    Eigen::Vector3d(0, 0, setup == Setup::Floor ? startPos.z() : 0);
        sensors.foot_trunk_m[leg] = rotT * (world - pos);
    }
    if (!pos.allFinite() || pos.norm() > 100 || sensors.trunkVel_m_s.norm() > 50)
        blewUp = true;
    // On the stand the trunk is kinematic and never moves: a leg that diverges shows only in
    // its own bodies and joints, so every one of them is checked.
    for (dBodyID b : allBodies) {
        const Eigen::Vector3d p = toEigen(dBodyGetPosition(b));
        const Eigen::Vector3d v = toEigen(dBodyGetLinearVel(b));
        const Eigen::Vector3d w = toEigen(dBodyGetAngularVel(b));
        if (!p.allFinite() || !v.allFinite() || !w.allFinite() || p.norm() > 100 || v.norm() > 50 ||
            w.norm() > 1e4)
            blewUp = true;
    }
    for (int j = 0; j < robot::kJoints; ++j)
        if (!std::isfinite(sensors.q_rad[j]) || !std::isfinite(sensors.qdot_rad_s[j]) ||
            !std::isfinite(sensors.torque_nm[j]))
            blewUp = true;
}

void Simulator::Impl::settle() {
    refs_deg.fill(0.0);
    const long steps = std::lround(settle_s / h);
    for (long i = 0; i < steps; ++i)
        rawStep();
    snapshot();
}

void Simulator::Impl::snapshot() {
    settled.clear();
    for (dBodyID b : allBodies) {
        BodySnapshot s;
        const dReal* p = dBodyGetPosition(b);
        const dReal* q = dBodyGetQuaternion(b);
        const dReal* v = dBodyGetLinearVel(b);
        const dReal* w = dBodyGetAngularVel(b);
        for (int i = 0; i < 3; ++i) {
            s.pos[i] = p[i];
            s.linVel[i] = v[i];
            s.angVel[i] = w[i];
        }
        for (int i = 0; i < 4; ++i)
            s.quat[i] = q[i];
        settled.push_back(s);
    }
    for (auto& e : effects.runtimes)
        e->snapshot();
}

void Simulator::Impl::restore() {
    for (size_t i = 0; i < allBodies.size(); ++i) {
        dBodyID b = allBodies[i];
        const BodySnapshot& s = settled[i];
        dBodySetPosition(b, s.pos[0], s.pos[1], s.pos[2]);
        dBodySetQuaternion(b, s.quat);
        dBodySetLinearVel(b, s.linVel[0], s.linVel[1], s.linVel[2]);
        dBodySetAngularVel(b, s.angVel[0], s.angVel[1], s.angVel[2]);
        dBodySetForce(b, 0, 0, 0);
        dBodySetTorque(b, 0, 0, 0);
    }
    for (int j = 0; j < robot::kJoints; ++j) {
        JointDrive& d = drives[j];
        if (d.motorHinge)
            dJointSetHingeParam(d.motorHinge, dParamVel, 0.0);
    }
    for (auto& e : effects.runtimes)
        e->restore();
}

void Simulator::Impl::startClock() {
    // World frame of the measurements: the trunk at t = 0, in its heading, on the floor.
    const Eigen::Vector3d pos = toEigen(dBodyGetPosition(trunk));
    const Eigen::Matrix3d rot = rotationOf(trunk);
    startHeading = std::atan2(-rot(0, 1), rot(1, 1));
    headingInv = Eigen::AngleAxisd(-startHeading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    startPos = Eigen::Vector3d(pos.x(), pos.y(), 0.0);
    if (setup == Setup::Stand)
        startPos = pos;
    time = 0;
    stepCount = 0;
    blewUp = false;
    selfCollision = false;
    refs_deg.fill(0.0);
    for (auto& e : effects.runtimes)
        e->reset(refs_deg);
    readSensors();
}

} // namespace gs::sim
