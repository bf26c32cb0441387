#include "common/error.h"
#include "robot/kinematics.h"
#include "sim/effects/enabled_runtimes.h"
#include "sim/effects/registry.h"
#include "sim/ode_thread.h"
#include "sim/segment_frame.h"
#include "sim/simulator_impl.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

namespace gs::sim {

using namespace detail;

namespace {

void setRotation(dBodyID b, const Eigen::Matrix3d& m) {
    dMatrix3 r = {m(0, 0), m(0, 1), m(0, 2), 0,       m(1, 0), m(1, 1),
                  m(1, 2), 0,       m(2, 0), m(2, 1), m(2, 2), 0};
    dBodySetRotation(b, r);
}

// Values ODE would refuse with a fatal error of its own (its mass check: dError/dDebug,
// sim/ode_thread.h) are refused here, with the key and value.
void requireBuildableModel(const SimModel& model, double h) {
    const BaseParameters& p = model.base;
    for (double v : {p.trunkMass_kg, p.coxaMass_kg, p.femurMass_kg, p.tibiaMass_kg,
                     p.servoGain_per_s, p.omegaMax_rad_s})
        if (!(v > 0 && std::isfinite(v)))
            throwInputError(model.sourceFile, "base",
                            "masses, k and omega_max must be positive and finite",
                            std::to_string(v));
    const auto& effects = effectRegistry();
    for (size_t e = 0; e < effects.size(); ++e) {
        const EffectSettings& settings = model.effects[e];
        if (!settings.enabled)
            continue;
        for (size_t k = 0; k < settings.values.size(); ++k)
            if (!std::isfinite(settings.values[k]))
                throwInputError(model.sourceFile,
                                "effects." + effects[e]->name() + "." +
                                    effects[e]->description().parameters[k].key,
                                "must be a finite number", std::to_string(settings.values[k]));
    }
    if (!(std::isfinite(model.solver.erp) && std::isfinite(model.solver.cfm) && std::isfinite(h) &&
          h > 0))
        throwInputError(model.sourceFile, "solver", "erp, cfm and the step must be finite");
}

// The worlds that fatal ODE errors interrupted, kept for the process's lifetime (see ~Impl):
// referenced from here, they are neither torn down nor reported as leaks.
struct AbandonedWorlds {
    std::mutex mutex;
    std::vector<void*> handles;
};
AbandonedWorlds& abandonedWorlds() {
    static AbandonedWorlds* worlds = new AbandonedWorlds; // never destroyed, on purpose
    return *worlds;
}

} // namespace

void Simulator::Impl::keepAbandonedWorld() {
    AbandonedWorlds& kept = abandonedWorlds();
    std::lock_guard<std::mutex> lock(kept.mutex);
    for (void* h : {static_cast<void*>(world), static_cast<void*>(threading),
                    static_cast<void*>(contacts), static_cast<void*>(floor)})
        if (h)
            kept.handles.push_back(h);
    for (auto& l : links)
        if (l.floorGeom)
            kept.handles.push_back(l.floorGeom);
    for (auto g : selfGeoms)
        if (g)
            kept.handles.push_back(g);
}

Simulator::Impl::~Impl() {
    // A world a fatal ODE error interrupted may be half updated (its threading job list, its
    // contact group): tearing it down could fail ODE's checks again, inside a destructor. It
    // is left allocated instead, a few kilobytes per such failure (sim/ode_thread.h).
    if (!odeError.empty()) {
        keepAbandonedWorld();
        return;
    }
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
    requireBuildableModel(model, h);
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
    makeEffectHooks();
    if (const int joint = jointDrivenTwice(model); joint >= 0)
        throwInputError(model.sourceFile, "effects",
                        "two effects drive the same joint; enable one of them for it",
                        jointName(joint));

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
    buildEffects(origin);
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
    d.torqueLimit_nm = servoTorqueLimit_nm(model, joint);
    d.axisLocalParent = rotationOf(parent).transpose() * axis;
    for (EffectRuntime* e : effects.onDrive)
        if (!d.owner && e->drives(joint)) // one at most (build() refused a joint driven twice)
            d.owner = e;
    d.dc = model.servos.isDc(joint);
    if (d.dc && d.owner)
        throwInputError(model.sourceFile, "servo.joints",
                        "an effect drives this joint (backlash, gear_compliance), which the DC "
                        "servo does not support; leave the joint out of one of them",
                        jointName(joint));
    auto hinge = [&](dBodyID a, dBodyID b) {
        dJointID j = dJointCreateHinge(world, nullptr);
        dJointAttach(j, a, b);
        dJointSetHingeAnchor(j, anchor.x(), anchor.y(), anchor.z());
        dJointSetHingeAxis(j, axis.x(), axis.y(), axis.z());
        return j;
    };
    d.motorHinge = hinge(child, parent);
    effects.hinges[joint] = d.motorHinge;
    hasDrives = hasDrives || d.owner;
    dJointSetHingeParam(d.motorHinge, dParamFMax, d.dc ? 0.0 : d.torqueLimit_nm);
    dJointSetHingeParam(d.motorHinge, dParamVel, 0.0);
    dJointSetFeedback(d.motorHinge, &d.feedback);
    if (d.dc)
        addArmature(child, axis);
}

// The motor's reflected inertia turns about the joint axis: a zero-mass axial inertia
// J a a^T added to the link's tensor (about its centre of mass; no parallel-axis term).
void Simulator::Impl::addArmature(dBodyID link, const Eigen::Vector3d& axis) {
    const double inertia = dcServo.motor.armature_kgm2;
    const Eigen::Vector3d a = rotationOf(link).transpose() * axis.normalized();
    dMass m;
    dBodyGetMass(link, &m);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m.I[r * 4 + c] += inertia * a(r) * a(c);
    dBodySetMass(link, &m);
}

void Simulator::Impl::makeEffectHooks() {
    for (std::unique_ptr<EffectRuntime>& r : enabledRuntimes(model, h)) {
        const unsigned hooks = r->hooks();
        const std::pair<EffectRuntime::Hook, std::vector<EffectRuntime*>*> lists[] = {
            {EffectRuntime::OnBuild, &effects.onBuild},
            {EffectRuntime::OnCommand, &effects.onCommand},
            {EffectRuntime::OnServo, &effects.onServo},
            {EffectRuntime::OnDrive, &effects.onDrive},
            {EffectRuntime::OnTorque, &effects.onTorque},
            {EffectRuntime::OnContact, &effects.onContact},
            {EffectRuntime::OnSensors, &effects.onSensors},
            {EffectRuntime::OnFriction, &effects.onFriction}};
        for (const auto& [hook, list] : lists)
            if (hooks & hook)
                list->push_back(r.get());
        effects.runtimes.push_back(std::move(r));
    }
}

void Simulator::Impl::buildEffects(const Eigen::Vector3d& origin) {
    BuildContext b{world, trunk, origin, h,
                   [&](const Eigen::Vector3d& size, double mass, const Eigen::Vector3d& pos) {
                       dBodyID body = makeBox(size, mass, pos, Eigen::Matrix3d::Identity());
                       extraBodies.push_back({body, size, mass});
                       return body;
                   }};
    for (EffectRuntime* e : effects.onBuild)
        e->build(b);
}

} // namespace gs::sim
