#include "common/error.h"
#include "robot/kinematics.h"
#include "sim/ode_thread.h"
#include "sim/simulator_impl.h"

#include <algorithm>
#include <cmath>

namespace gs::sim {

using namespace detail;

namespace {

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

} // namespace

Simulator::Impl::~Impl() {
    // A world a fatal ODE error interrupted may be half updated (its threading job list, its
    // contact group): tearing it down could fail ODE's checks again, inside a destructor. It
    // is left allocated instead, a few kilobytes per such failure (sim/ode_thread.h).
    if (!odeError.empty())
        return;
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

void Simulator::Impl::build() {
    ensureOdeReadyForThisThread();
    const robot::RobotDescription& r = model.robot;
    const BaseParameters& p = model.base;
    // Refused here rather than by ODE's mass check (dError/dDebug; sim/ode_thread.h).
    for (double v : {p.trunkMass_kg, p.coxaMass_kg, p.femurMass_kg, p.tibiaMass_kg,
                     p.servoGain_per_s, p.omegaMax_rad_s})
        if (!(v > 0 && std::isfinite(v)))
            throwInputError(model.sourceFile, "base",
                            "masses, k and omega_max must be positive and finite",
                            std::to_string(v));
    if (model.effects.payload.enabled && !(std::isfinite(model.effects.payload.mass_kg) &&
                                           std::isfinite(model.effects.payload.offsetX_m) &&
                                           std::isfinite(model.effects.payload.offsetY_m) &&
                                           std::isfinite(model.effects.payload.offsetZ_m)))
        throwInputError(model.sourceFile, "effects.payload", "mass and offsets must be finite");
    if (!(std::isfinite(model.solver.erp) && std::isfinite(model.solver.cfm) && std::isfinite(h) &&
          h > 0))
        throwInputError(model.sourceFile, "solver", "erp, cfm and the step must be finite");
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
        dGeomID g = dCreateBox(nullptr, r.trunkSize_m.x(), r.trunkSize_m.y(), r.trunkSize_m.z());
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
    latencySteps = model.effects.latency.enabled
                       ? static_cast<int>(std::lround(model.effects.latency.delay_ms * 1e-3 / h))
                       : 0;
    startPos = origin;
}

dBodyID Simulator::Impl::makeBox(const Eigen::Vector3d& size, double mass,
                                 const Eigen::Vector3d& pos, const Eigen::Matrix3d& rot) {
    dBodyID b = dBodyCreate(world);
    dMass m;
    dMassSetBoxTotal(&m, mass, size.x(), size.y(), size.z());
    dBodySetMass(b, &m);
    dBodySetPosition(b, pos.x(), pos.y(), pos.z());
    setRotation(b, rot);
    allBodies.push_back(b);
    return b;
}

void Simulator::Impl::connect(int joint, dBodyID parent, dBodyID child,
                              const Eigen::Vector3d& anchor, const Eigen::Vector3d& axis) {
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

bool Simulator::Impl::backlashOn(int joint) const {
    const auto& bl = model.effects.backlash;
    if (!bl.enabled || bl.width_deg <= 0)
        return false;
    return bl.joints.empty() ||
           std::find(bl.joints.begin(), bl.joints.end(), joint) != bl.joints.end();
}

} // namespace gs::sim
