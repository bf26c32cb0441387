#include "safety/support_polygon.h"

#include "robot/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs::safety {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

double partMass_kg(const sim::SimModel& model, const sim::BodyBox& box) {
    if (box.leg < 0)
        return box.part == 3 ? box.mass_kg : model.base.trunkMass_kg;
    switch (box.part) {
    case 0:
        return model.base.coxaMass_kg;
    case 1:
        return model.base.femurMass_kg;
    default:
        return model.base.tibiaMass_kg;
    }
}

} // namespace

double stabilityMargin(const Eigen::Vector2d& point, const std::vector<Eigen::Vector2d>& feet) {
    if (feet.empty())
        return -std::numeric_limits<double>::infinity();
    const std::vector<Eigen::Vector2d> hull = convexHull(feet);
    if (hull.size() == 1)
        return -(point - hull[0]).norm();
    if (hull.size() == 2)
        return -distanceToSegment(point, hull[0], hull[1]);
    double nearest = std::numeric_limits<double>::infinity();
    bool inside = true;
    for (size_t i = 0; i < hull.size(); ++i) {
        const Eigen::Vector2d& a = hull[i];
        const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
        inside = inside && cross(a, b, point) >= 0;
        nearest = std::min(nearest, distanceToSegment(point, a, b));
    }
    return inside ? nearest : -nearest;
}

Eigen::Vector3d centreOfMass(const sim::Simulator& sim) {
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    double mass = 0;
    for (const sim::BodyBox& box : sim.boxes()) {
        const double m = partMass_kg(sim.model(), box);
        weighted += m * box.position_m;
        mass += m;
    }
    return mass > 0 ? Eigen::Vector3d(weighted / mass) : sim.sensors().trunkPos_m;
}

double stabilityMarginNow(const sim::Simulator& sim, double groundClearance_m) {
    const sim::SensorFrame& s = sim.sensors();
    std::vector<Eigen::Vector2d> feet;
    for (int leg = 0; leg < robot::kLegs; ++leg)
        if (s.foot_world_m[leg].z() < groundClearance_m)
            feet.emplace_back(s.foot_world_m[leg].x(), s.foot_world_m[leg].y());
    return stabilityMargin(centreOfMass(sim).head<2>(), feet);
}

} // namespace gs::safety
