#include "sim/simulator.h"
#include "common/error.h"
#include "robot/kinematics.h"
#include "sim/ode_thread.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>
#include <ode/ode.h>

namespace gs::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kSelfCollisionEvery = 10;
// The tibia's collision box stops this far short of the tip, so that the foot touches the
// floor only at its tip point (the spec's point foot); see docs/simulator.md.
constexpr double kTibiaTipClearance_m = 0.02;
// Backlash: the link engages the motor's gear face when it reaches the edge of the band; the
// engaged face is pulled back onto the edge with this Baumgarte factor per step.
constexpr double kBacklashEdgeGain = 0.2;

Eigen::Vector3d toEigen(const dReal* v) {
    return {v[0], v[1], v[2]};
}

Eigen::Matrix3d rotationOf(dBodyID b) {
    const dReal* r = dBodyGetRotation(b); // row-major 3x4
    Eigen::Matrix3d m;
    m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
    return m;
}

void setRotation(dBodyID b, const Eigen::Matrix3d& m) {
    dMatrix3 r = {m(0, 0), m(0, 1), m(0, 2), 0,       m(1, 0), m(1, 1),
                  m(1, 2), 0,       m(2, 0), m(2, 1), m(2, 2), 0};
    dBodySetRotation(b, r);
}

/// A frame whose x axis runs along `along` and whose y axis is `side` (made orthogonal).
Eigen::Matrix3d segmentFrame(const Eigen::Vector3d& along, const Eigen::Vector3d& side) {
    Eigen::Vector3d x = along.normalized();
    Eigen::Vector3d y = (side - side.dot(x) * x).normalized();
    Eigen::Matrix3d m;
    m.col(0) = x;
    m.col(1) = y;
    m.col(2) = x.cross(y);
    return m;
}

struct BodySnapshot {
    dVector3 pos;
    dQuaternion quat;
    dVector3 linVel;
    dVector3 angVel;
};

struct Link {
    dBodyID body = nullptr;
    dGeomID floorGeom = nullptr; // null for bodies that never touch the floor
    Eigen::Vector3d size_m;
    int leg = -1;
    int part = 0;
};

struct JointDrive {
    dJointID motorHinge = nullptr; // parent→link; its angular motor is the servo
    dJointFeedback feedback{};
    Eigen::Vector3d axisLocalParent; // axis in the parent body's frame, for torque readout
    dBodyID parent = nullptr;
    double torqueLimit_nm = 0.9;
    bool hasBacklash = false;
    // With backlash the servo's own (motor-side) angle is a state of its own, and the gear
    // either drives the link at one face of the band (contact ±1) or lets it move freely (0).
    double motor_rad = 0;
    int contact = 0;
    double halfBand_rad = 0;
    double omega = 0; // last commanded motor speed
};

} // namespace

struct Simulator::Impl {
    SimModel model;
    Setup setup;
    double settle_s;
    double h;

    dWorldID world = nullptr;
    dThreadingImplementationID threading = nullptr;
    dJointGroupID contacts = nullptr;
    dGeomID floor = nullptr;
    dBodyID trunk = nullptr;
    dBodyID payload = nullptr;
    std::vector<Link> links; // trunk first, then coxa/femur/tibia per leg
    std::array<std::array<int, 3>, robot::kLegs> linkIndex{};
    std::array<JointDrive, robot::kJoints> drives;
    std::array<dGeomID, robot::kLegs * 2> selfGeoms{}; // femur and tibia per leg

    robot::JointArray refs_deg{};
    std::deque<robot::JointArray> latencyQueue;
    int latencySteps = 0;

    SensorFrame sensors;
    double time = 0;
    long stepCount = 0;
    bool blewUp = false;
    bool selfCollision = false;
    double startHeading = 0;
    Eigen::Vector3d startPos = Eigen::Vector3d::Zero();
    Eigen::Matrix3d headingInv = Eigen::Matrix3d::Identity();

    std::vector<BodySnapshot> settled;
    std::vector<dBodyID> allBodies;

    LegMask legMask = kAllLegs;

    Impl(const SimModel& m, Setup s, double settle, const LegMask& legs)
        : model(m), setup(s), settle_s(settle) {
        h = model.step_s();
        if (setup == Setup::Stand)
            legMask = legs;
    }

    bool active(int joint) const { return legMask[joint / robot::kJointsPerLeg]; }

    ~Impl() {
        if (contacts)
            dJointGroupDestroy(contacts);
        for (auto& l : links)
            if (l.floorGeom)
                dGeomDestroy(l.floorGeom);
        for (auto g : selfGeoms)
            if (g)
                dGeomDestroy(g);
        if (floor)
            dGeomDestroy(floor);
        if (world)
            dWorldDestroy(world);
        if (threading)
            dThreadingFreeImplementation(threading);
    }

    dBodyID makeBox(const Eigen::Vector3d& size, double mass, const Eigen::Vector3d& pos,
                    const Eigen::Matrix3d& rot) {
        dBodyID b = dBodyCreate(world);
        dMass m;
        dMassSetBoxTotal(&m, mass, size.x(), size.y(), size.z());
        dBodySetMass(b, &m);
        dBodySetPosition(b, pos.x(), pos.y(), pos.z());
        setRotation(b, rot);
        allBodies.push_back(b);
        return b;
    }

    bool backlashOn(int joint) const {
        const auto& bl = model.effects.backlash;
        if (!bl.enabled || bl.width_deg <= 0)
            return false;
        return bl.joints.empty() ||
               std::find(bl.joints.begin(), bl.joints.end(), joint) != bl.joints.end();
    }

    void connect(int joint, dBodyID parent, dBodyID child, const Eigen::Vector3d& anchor,
                 const Eigen::Vector3d& axis) {
        JointDrive& d = drives[joint];
        d.parent = parent;
        d.torqueLimit_nm = model.robot.servo.torque_limit_nm;
        if (model.effects.weakServo.enabled && model.effects.weakServo.joint == joint)
            d.torqueLimit_nm = model.effects.weakServo.torqueLimit_nm;
        d.axisLocalParent = rotationOf(parent).transpose() * axis;
        d.hasBacklash = backlashOn(joint);
        auto hinge = [&](dBodyID a, dBodyID b) {
            dJointID j = dJointCreateHinge(world, nullptr);
            dJointAttach(j, a, b);
            dJointSetHingeAnchor(j, anchor.x(), anchor.y(), anchor.z());
            dJointSetHingeAxis(j, axis.x(), axis.y(), axis.z());
            return j;
        };
        d.motorHinge = hinge(child, parent);
        if (d.hasBacklash)
            d.halfBand_rad = 0.5 * model.effects.backlash.width_deg * kDeg;
        dJointSetHingeParam(d.motorHinge, dParamFMax, d.torqueLimit_nm);
        dJointSetHingeParam(d.motorHinge, dParamVel, 0.0);
        dJointSetFeedback(d.motorHinge, &d.feedback);
    }

    void build() {
        ensureOdeReadyForThisThread();
        const robot::RobotDescription& r = model.robot;
        const BaseParameters& p = model.base;
        if (!(p.trunkMass_kg > 0 && p.coxaMass_kg > 0 && p.femurMass_kg > 0 && p.tibiaMass_kg > 0 &&
              p.servoGain_per_s > 0 && p.omegaMax_rad_s > 0))
            throwInputError(model.sourceFile, "base", "masses, k and omega_max must be positive");
        world = dWorldCreate();
        threading = dThreadingAllocateSelfThreadedImplementation();
        dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                             threading);
        dWorldSetGravity(world, 0, 0, -9.81);
        dWorldSetERP(world, model.solver.erp);
        dWorldSetCFM(world, model.solver.cfm);
        dWorldSetQuickStepNumIterations(world, model.solver.quickIterations);
        dWorldSetAutoDisableFlag(world, 0);
        contacts = dJointGroupCreate(0);
        floor = dCreatePlane(nullptr, 0, 0, 1, 0);

        const Eigen::Vector3d neutralFoot = robot::footPosition(r, 0, robot::LegAngles::Zero());
        const double height = setup == Setup::Stand ? r.standHeight_m : -neutralFoot.z();
        const Eigen::Vector3d origin(0, 0, height);

        trunk = makeBox(r.trunkSize_m, p.trunkMass_kg, origin, Eigen::Matrix3d::Identity());
        links.push_back({trunk, nullptr, r.trunkSize_m, -1, 0});
        if (setup == Setup::Stand)
            dBodySetKinematic(trunk);

        const double s = r.linkSection_m;
        const double masses[3] = {p.coxaMass_kg, p.femurMass_kg, p.tibiaMass_kg};
        const double lengths[3] = {r.coxa.length_m, r.femur.length_m, r.tibia.length_m};
        for (int leg = 0; leg < robot::kLegs; ++leg) {
            if (!legMask[leg])
                continue;
            const auto pts = robot::legPoints(r, leg, robot::LegAngles::Zero());
            const Eigen::Vector3d u = robot::radialDirection(r, leg, 0.0);
            const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
            const Eigen::Vector3d pitchAxis = u.cross(up);
            const Eigen::Vector3d axes[3] = {r.legs[leg].side * up, pitchAxis, pitchAxis};
            dBodyID parent = trunk;
            for (int part = 0; part < 3; ++part) {
                const Eigen::Vector3d a = origin + pts[part];
                const Eigen::Vector3d b = origin + pts[part + 1];
                const Eigen::Matrix3d rot = segmentFrame(b - a, pitchAxis);
                const Eigen::Vector3d size(lengths[part], s, s);
                dBodyID body = makeBox(size, masses[part], 0.5 * (a + b), rot);
                Link link{body, nullptr, size, leg, part};
                if (setup == Setup::Floor) {
                    double collisionLength = lengths[part];
                    double offset = 0;
                    if (part == 2) {
                        collisionLength = lengths[part] - kTibiaTipClearance_m;
                        offset = -0.5 * kTibiaTipClearance_m;
                    }
                    link.floorGeom = dCreateBox(nullptr, collisionLength, s, s);
                    dGeomSetBody(link.floorGeom, body);
                    dGeomSetOffsetPosition(link.floorGeom, offset, 0, 0);
                }
                linkIndex[leg][part] = static_cast<int>(links.size());
                links.push_back(link);
                connect(robot::jointIndex(leg, part), parent, body, a, axes[part]);
                if (part >= 1) {
                    dGeomID g = dCreateBox(nullptr, lengths[part], s, s);
                    dGeomSetBody(g, body);
                    selfGeoms[leg * 2 + part - 1] = g;
                }
                parent = body;
            }
        }
        if (setup == Setup::Floor) {
            dGeomID g =
                dCreateBox(nullptr, r.trunkSize_m.x(), r.trunkSize_m.y(), r.trunkSize_m.z());
            dGeomSetBody(g, trunk);
            links[0].floorGeom = g;
        }
        if (model.effects.payload.enabled && model.effects.payload.mass_kg > 0) {
            const auto& pl = model.effects.payload;
            const Eigen::Vector3d pos =
                origin + Eigen::Vector3d(pl.offsetX_m, pl.offsetY_m, pl.offsetZ_m);
            payload = makeBox(Eigen::Vector3d(0.03, 0.03, 0.02), pl.mass_kg, pos,
                              Eigen::Matrix3d::Identity());
            dJointID fixed = dJointCreateFixed(world, nullptr);
            dJointAttach(fixed, payload, trunk);
            dJointSetFixed(fixed);
        }
        for (const auto& d : drives)
            hasAnyBacklash = hasAnyBacklash || d.hasBacklash;
        latencySteps =
            model.effects.latency.enabled
                ? static_cast<int>(std::lround(model.effects.latency.delay_ms * 1e-3 / h))
                : 0;
        startPos = origin;
    }

    double motorAngle(int joint) const {
        const JointDrive& d = drives[joint];
        if (!d.motorHinge)
            return 0.0;
        return d.hasBacklash ? d.motor_rad : dJointGetHingeAngle(d.motorHinge);
    }

    double linkAngle(int joint) const {
        const JointDrive& d = drives[joint];
        if (!d.motorHinge)
            return 0.0;
        return dJointGetHingeAngle(d.motorHinge);
    }

    double linkRate(int joint) const {
        const JointDrive& d = drives[joint];
        if (!d.motorHinge)
            return 0.0;
        return dJointGetHingeAngleRate(d.motorHinge);
    }

    void applyServos() {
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
                const double tau =
                    -(f.coulomb_nm * std::tanh(w / 0.02) + f.viscous_nms_per_rad * w);
                dJointAddHingeTorque(hinge, tau);
            }
        }
    }

    void addContact(dBodyID body, const dContactGeom& geom, bool foot) {
        dContact c{};
        c.geom = geom;
        c.surface.mode = dContactApprox1;
        c.surface.mu = model.effects.footFriction.enabled ? model.effects.footFriction.mu
                                                          : model.robot.floorMu;
        if (model.effects.softFloor.enabled && foot) {
            const double kp = model.effects.softFloor.stiffness_n_per_m;
            const double kd = model.effects.softFloor.damping_ns_per_m;
            c.surface.mode |= dContactSoftERP | dContactSoftCFM;
            c.surface.soft_erp = h * kp / (h * kp + kd);
            c.surface.soft_cfm = 1.0 / (h * kp + kd);
        }
        dJointID j = dJointCreateContact(world, contacts, &c);
        dJointAttach(j, body, nullptr);
    }

    void collideWithFloor() {
        sensors.trunkTouchesFloor = false;
        sensors.linkTouchesFloor = false;
        sensors.contactCount = 0;
        sensors.footContact.fill(false);
        if (setup != Setup::Floor)
            return;
        const double lt = model.robot.tibia.length_m;
        for (int leg = 0; leg < robot::kLegs; ++leg) {
            dBodyID tibia = links[linkIndex[leg][2]].body;
            dVector3 tip;
            dBodyGetRelPointPos(tibia, 0.5 * lt, 0, 0, tip);
            if (tip[2] < 0) {
                dContactGeom g{};
                g.pos[0] = tip[0];
                g.pos[1] = tip[1];
                g.pos[2] = tip[2];
                g.normal[2] = 1;
                g.depth = -tip[2];
                addContact(tibia, g, true);
                sensors.footContact[leg] = true;
                ++sensors.contactCount;
            }
        }
        dContactGeom geoms[8];
        for (const Link& link : links) {
            if (!link.floorGeom)
                continue;
            dReal aabb[6];
            dGeomGetAABB(link.floorGeom, aabb);
            if (aabb[4] > 0)
                continue;
            const int n = dCollide(link.floorGeom, floor, 8, geoms, sizeof(dContactGeom));
            for (int i = 0; i < n; ++i)
                addContact(link.body, geoms[i], false);
            if (n > 0) {
                sensors.contactCount += n;
                if (link.leg < 0)
                    sensors.trunkTouchesFloor = true;
                else
                    sensors.linkTouchesFloor = true;
            }
        }
    }

    void checkSelfCollision() {
        dContactGeom g[1];
        const int pairs[4][2] = {{0, 1}, {1, 2}, {3, 4}, {4, 5}};
        for (const auto& pr : pairs) {
            if (!legMask[pr[0]] || !legMask[pr[1]])
                continue;
            for (int a = 0; a < 2; ++a)
                for (int b = 0; b < 2; ++b) {
                    dGeomID ga = selfGeoms[pr[0] * 2 + a];
                    dGeomID gb = selfGeoms[pr[1] * 2 + b];
                    dReal A[6], B[6];
                    dGeomGetAABB(ga, A);
                    dGeomGetAABB(gb, B);
                    if (A[0] > B[1] || B[0] > A[1] || A[2] > B[3] || B[2] > A[3] || A[4] > B[5] ||
                        B[4] > A[5])
                        continue;
                    if (dCollide(ga, gb, 1, g, sizeof(dContactGeom)) > 0)
                        selfCollision = true;
                }
        }
    }

    /// After a step: a face that would have to pull the link lets go, and the motor side
    /// moves with the link while engaged, at its commanded speed while free.
    void updateBacklash(int j) {
        JointDrive& d = drives[j];
        const double q = sensors.q_rad[j];
        const double tau = sensors.torque_nm[j];
        constexpr double kReleaseTorque_nm = 1e-4;
        if ((d.contact > 0 && tau > kReleaseTorque_nm) ||
            (d.contact < 0 && tau < -kReleaseTorque_nm))
            d.contact = 0;
        if (d.contact != 0)
            d.motor_rad = q - d.contact * d.halfBand_rad;
        else
            d.motor_rad += d.omega * h;
    }

    bool stepped = false;

    void readSensors() {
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
            sensors.qMeasured_deg[j] = sensors.q_rad[j] / kDeg;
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
            if (d.hasBacklash && stepped)
                updateBacklash(j);
        }
        if (model.effects.sensorOffset.enabled)
            sensors.qMeasured_deg[model.effects.sensorOffset.joint] +=
                model.effects.sensorOffset.offset_deg;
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
            sensors.foot_world_m[leg] =
                headingInv * (world - startPos) +
                Eigen::Vector3d(0, 0, setup == Setup::Floor ? startPos.z() : 0);
            sensors.foot_trunk_m[leg] = rotT * (world - pos);
        }
        if (!pos.allFinite() || pos.norm() > 100 || sensors.trunkVel_m_s.norm() > 50)
            blewUp = true;
    }

    void rawStep() {
        applyServos();
        collideWithFloor();
        if (model.solver.stepper == Stepper::Exact)
            dWorldStep(world, h);
        else
            dWorldQuickStep(world, h);
        dJointGroupEmpty(contacts);
        if (hasAnyBacklash) {
            stepped = true;
            readSensors();
            stepped = false;
        }
    }

    bool hasAnyBacklash = false;
    struct BacklashState {
        double motor_rad;
        int contact;
    };
    std::array<BacklashState, robot::kJoints> settledBacklash{};

    void snapshot() {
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
        for (int j = 0; j < robot::kJoints; ++j)
            settledBacklash[j] = {drives[j].motor_rad, drives[j].contact};
    }

    void restore() {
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
            d.motor_rad = settledBacklash[j].motor_rad;
            d.contact = settledBacklash[j].contact;
        }
    }

    void startClock() {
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
        latencyQueue.assign(static_cast<size_t>(latencySteps), refs_deg);
        readSensors();
    }

    void settle() {
        refs_deg.fill(0.0);
        const long steps = std::lround(settle_s / h);
        for (long i = 0; i < steps; ++i)
            rawStep();
        snapshot();
    }
};

Simulator::Simulator(const SimModel& model, Setup setup, double settle_s, const LegMask& legs)
    : impl_(std::make_unique<Impl>(model, setup, settle_s, legs)) {
    validateRobot(model.robot);
    impl_->build();
    impl_->settle();
    impl_->startClock();
}

Simulator::~Simulator() = default;

void Simulator::reset() {
    impl_->restore();
    impl_->startClock();
}

void Simulator::setReferences(const robot::JointArray& refs_deg) {
    impl_->refs_deg = refs_deg;
}

void Simulator::step() {
    Impl& s = *impl_;
    if (s.blewUp)
        return;
    // The clock advances first so that the sensors read inside rawStep (with backlash, for
    // the gear update) carry this step's time and need not be read a second time.
    s.time = static_cast<double>(++s.stepCount) * s.h;
    s.rawStep();
    if (s.stepCount % kSelfCollisionEvery == 0)
        s.checkSelfCollision();
    if (!s.hasAnyBacklash)
        s.readSensors();
}

double Simulator::time_s() const {
    return impl_->time;
}
double Simulator::step_s() const {
    return impl_->h;
}
const SensorFrame& Simulator::sensors() const {
    return impl_->sensors;
}
const SimModel& Simulator::model() const {
    return impl_->model;
}
Setup Simulator::setup() const {
    return impl_->setup;
}
bool Simulator::blewUp() const {
    return impl_->blewUp;
}
bool Simulator::selfCollision() const {
    return impl_->selfCollision;
}
const LegMask& Simulator::legs() const {
    return impl_->legMask;
}

std::vector<BodyBox> Simulator::boxes() const {
    std::vector<BodyBox> out;
    for (const Link& l : impl_->links) {
        const dReal* p = dBodyGetPosition(l.body);
        const dReal* q = dBodyGetQuaternion(l.body);
        BodyBox b;
        b.size_m = l.size_m;
        b.position_m = Eigen::Vector3d(p[0], p[1], p[2]);
        b.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
        b.leg = l.leg;
        b.part = l.part;
        out.push_back(b);
    }
    if (impl_->payload) {
        const dReal* p = dBodyGetPosition(impl_->payload);
        const dReal* q = dBodyGetQuaternion(impl_->payload);
        out.push_back({Eigen::Vector3d(0.03, 0.03, 0.02), Eigen::Vector3d(p[0], p[1], p[2]),
                       Eigen::Quaterniond(q[0], q[1], q[2], q[3]), -1, 3});
    }
    return out;
}

} // namespace gs::sim
