#include "sim/simulator_impl.h"

namespace gs::sim {

using namespace detail;

void Simulator::Impl::collideWithFloor() {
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

void Simulator::Impl::addContact(dBodyID body, const dContactGeom& geom, bool foot) {
    dContact c{};
    c.geom = geom;
    c.surface.mode = dContactApprox1;
    c.surface.mu = model.robot.floorMu;
    for (const EffectRuntime* e : effects.onContact)
        e->contact(c, foot);
    dJointID j = dJointCreateContact(world, contacts, &c);
    dJointAttach(j, body, nullptr);
}

void Simulator::Impl::checkSelfCollision() {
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

} // namespace gs::sim
