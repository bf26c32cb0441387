#include "bench_reference.h"
#include "common/units.h"

#include <algorithm>
#include <cmath>
#include <ode/ode.h>

namespace gs::cli {

namespace {

struct Box {
    dBodyID body;
};

dBodyID box(dWorldID w, double lx, double ly, double lz, double mass, const double p[3],
            const double x[3], const double y[3]) {
    dBodyID b = dBodyCreate(w);
    dMass m;
    dMassSetBoxTotal(&m, mass, lx, ly, lz);
    dBodySetMass(b, &m);
    dBodySetPosition(b, p[0], p[1], p[2]);
    const double z[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2],
                         x[0] * y[1] - x[1] * y[0]};
    dMatrix3 r = {x[0], y[0], z[0], 0, x[1], y[1], z[1], 0, x[2], y[2], z[2], 0};
    dBodySetRotation(b, r);
    return b;
}

} // namespace

double runReferenceLoop(const ReferenceRobot& robot, int evaluations) {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
    dWorldID world = dWorldCreate();
    dThreadingImplementationID threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                         threading);
    dWorldSetGravity(world, 0, 0, -9.81);
    dWorldSetERP(world, 0.2);
    dWorldSetCFM(world, 1e-9);
    dJointGroupID contacts = dJointGroupCreate(0);

    // Ragno v1 at its neutral pose (ragno-reference.md), hand-built.
    const double femurAbs = 45 * kRadPerDeg, tibiaAbs = (45 - 117) * kRadPerDeg;
    const double lc = 0.03, lf = 0.07, lt = 0.10;
    const double footZ = lf * std::sin(femurAbs) + lt * std::sin(tibiaAbs);
    const double z0 = -footZ;
    const double trunkPos[3] = {0, 0, z0};
    const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0};
    dBodyID trunk = box(world, 0.12, 0.22, 0.05, 1.01, trunkPos, ex, ey);
    std::vector<dBodyID> bodies{trunk};
    std::array<dJointID, 18> hinges{};
    std::array<dBodyID, 6> tibias{};
    const double hipY[3] = {0.09, 0, -0.09};
    for (int leg = 0; leg < 6; ++leg) {
        const double side = leg < 3 ? 1 : -1;
        const double hip[3] = {side * 0.06, hipY[leg % 3], z0};
        const double u[3] = {side, 0, 0};
        const double pitch[3] = {0, -side, 0}; // u × z
        const double fj[3] = {hip[0] + lc * side, hip[1], z0};
        const double knee[3] = {fj[0] + lf * std::cos(femurAbs) * side, hip[1],
                                z0 + lf * std::sin(femurAbs)};
        const double foot[3] = {knee[0] + lt * std::cos(tibiaAbs) * side, hip[1],
                                knee[2] + lt * std::sin(tibiaAbs)};
        const double* pts[4] = {hip, fj, knee, foot};
        const double masses[3] = {0.04, 0.08, 0.07};
        const double lengths[3] = {lc, lf, lt};
        dBodyID parent = trunk;
        for (int part = 0; part < 3; ++part) {
            const double* a = pts[part];
            const double* b = pts[part + 1];
            double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
            const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            for (double& c : d)
                c /= n;
            const double mid[3] = {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
            dBodyID body = box(world, lengths[part], 0.02, 0.02, masses[part], mid, d, pitch);
            bodies.push_back(body);
            dJointID j = dJointCreateHinge(world, nullptr);
            dJointAttach(j, body, parent);
            dJointSetHingeAnchor(j, a[0], a[1], a[2]);
            if (part == 0)
                dJointSetHingeAxis(j, 0, 0, side);
            else
                dJointSetHingeAxis(j, pitch[0], pitch[1], pitch[2]);
            dJointSetHingeParam(j, dParamFMax, 0.9);
            hinges[leg * 3 + part] = j;
            parent = body;
        }
        tibias[leg] = parent;
        (void)u;
    }
    struct Saved {
        dVector3 p;
        dQuaternion q;
    };
    std::vector<Saved> initial(bodies.size());
    for (size_t i = 0; i < bodies.size(); ++i) {
        const dReal* p = dBodyGetPosition(bodies[i]);
        const dReal* q = dBodyGetQuaternion(bodies[i]);
        for (int k = 0; k < 3; ++k)
            initial[i].p[k] = p[k];
        for (int k = 0; k < 4; ++k)
            initial[i].q[k] = q[k];
    }

    const double h = 0.001;
    const int steps = static_cast<int>(std::lround(robot.duration_s / h));
    double distance = 0;
    for (int e = 0; e < evaluations; ++e) {
        for (size_t i = 0; i < bodies.size(); ++i) {
            dBodySetPosition(bodies[i], initial[i].p[0], initial[i].p[1], initial[i].p[2]);
            dBodySetQuaternion(bodies[i], initial[i].q);
            dBodySetLinearVel(bodies[i], 0, 0, 0);
            dBodySetAngularVel(bodies[i], 0, 0, 0);
        }
        for (int s = 0; s < steps; ++s) {
            const auto& refs = robot.refs_deg[static_cast<size_t>(s / 100) % robot.refs_deg.size()];
            for (int j = 0; j < 18; ++j) {
                const double err = refs[j] * kRadPerDeg - dJointGetHingeAngle(hinges[j]);
                dJointSetHingeParam(hinges[j], dParamVel, std::clamp(8.0 * err, -4.0, 4.0));
            }
            for (int leg = 0; leg < 6; ++leg) {
                dVector3 tip;
                dBodyGetRelPointPos(tibias[leg], lt / 2, 0, 0, tip);
                if (tip[2] < 0) {
                    dContact c{};
                    c.surface.mode = dContactApprox1;
                    c.surface.mu = 2.0;
                    c.geom.pos[0] = tip[0];
                    c.geom.pos[1] = tip[1];
                    c.geom.pos[2] = tip[2];
                    c.geom.normal[2] = 1;
                    c.geom.depth = -tip[2];
                    dJointAttach(dJointCreateContact(world, contacts, &c), tibias[leg], nullptr);
                }
            }
            dWorldStep(world, h);
            dJointGroupEmpty(contacts);
        }
        distance = dBodyGetPosition(trunk)[1];
    }
    dJointGroupDestroy(contacts);
    dWorldDestroy(world);
    dThreadingFreeImplementation(threading);
    return distance;
}

} // namespace gs::cli
