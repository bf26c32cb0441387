#include "render/robot_scene.h"

#include "robot/convex_hull.h"

#include <algorithm>
#include <cmath>

namespace gs::render {

namespace {

Rgba shade(Rgba c, float factor) {
    return {c.r * factor, c.g * factor, c.b * factor, c.a};
}

Box toBox(const sim::BodyBox& b) {
    Box box;
    box.size_m = b.size_m;
    box.pose = Eigen::Isometry3d::Identity();
    box.pose.linear() = b.orientation.normalized().toRotationMatrix();
    box.pose.translation() = b.position_m;
    if (b.leg < 0)
        box.colour =
            b.part == 3 ? Rgba{0.25f, 0.25f, 0.28f, 1.0f} : Rgba{0.42f, 0.45f, 0.50f, 1.0f};
    else
        box.colour = shade(legColour(b.leg), b.part == 0 ? 0.75f : b.part == 1 ? 0.9f : 1.0f);
    return box;
}

void addTrails(const Recording& rec, int index, double trail_s, Scene& scene) {
    const int back = std::max(1, static_cast<int>(std::lround(trail_s / rec.period_s)));
    const int first = std::max(0, index - back);
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        LineStrip trail;
        trail.colour = shade(legColour(leg), 0.8f);
        trail.width_px = 1.6f;
        for (int i = first; i <= index; ++i)
            trail.points_m.push_back(rec.frames[i].foot_m[leg] + Eigen::Vector3d(0, 0, 0.001));
        if (trail.points_m.size() >= 2)
            scene.lines.push_back(std::move(trail));
    }
}

} // namespace

Rgba legColour(int leg) {
    static const Rgba colours[robot::kLegs] = {
        {0.84f, 0.19f, 0.19f, 1.0f}, {0.95f, 0.52f, 0.10f, 1.0f}, {0.86f, 0.74f, 0.10f, 1.0f},
        {0.17f, 0.63f, 0.30f, 1.0f}, {0.18f, 0.43f, 0.82f, 1.0f}, {0.56f, 0.29f, 0.76f, 1.0f}};
    return colours[std::clamp(leg, 0, robot::kLegs - 1)];
}

Scene buildScene(const Recording& rec, int index, const SceneOptions& options, const Camera& camera,
                 const Recording* ghost) {
    Scene scene;
    scene.camera = camera;
    scene.background = {0.80f, 0.84f, 0.89f, 1.0f};
    scene.light.shadows = options.shadows;
    scene.floor.halfExtent_m = 3.0;
    scene.floor.spacing_m = 0.05;
    scene.floor.majorEvery = 10;
    if (rec.frames.empty())
        return scene;
    index = std::clamp(index, 0, static_cast<int>(rec.frames.size()) - 1);
    const PlaybackFrame& f = rec.frames[index];
    // Keep the floor under the robot wherever it walks (snapped so the grid does not slide).
    const double snap = scene.floor.spacing_m * scene.floor.majorEvery;
    scene.floor.centre_m = {std::round(f.centreOfMass_m.x() / snap) * snap,
                            std::round(f.centreOfMass_m.y() / snap) * snap};
    for (const sim::BodyBox& b : f.boxes)
        scene.boxes.push_back(toBox(b));
    if (ghost && !ghost->frames.empty()) {
        const int gi = std::clamp(index, 0, static_cast<int>(ghost->frames.size()) - 1);
        for (const sim::BodyBox& b : ghost->frames[gi].boxes) {
            Box box = toBox(b);
            box.ghost = true;
            box.castsShadow = false;
            box.colour = {0.30f, 0.55f, 0.95f, 1.0f};
            scene.boxes.push_back(box);
        }
    }
    if (options.trails)
        addTrails(rec, index, options.trail_s, scene);
    std::vector<Eigen::Vector2d> supportFeet;
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        if (!f.support[leg])
            continue;
        supportFeet.push_back(f.foot_m[leg].head<2>());
        if (options.contacts) {
            Marker m;
            m.position_m = {f.foot_m[leg].x(), f.foot_m[leg].y(), 0.0005};
            m.colour = legColour(leg);
            m.diameter_px = 9.0f;
            scene.markers.push_back(m);
        }
    }
    if (options.supportPolygon && supportFeet.size() >= 3) {
        LineStrip polygon;
        polygon.closed = true;
        polygon.width_px = 2.5f;
        polygon.colour = {0.08f, 0.42f, 0.20f, 1.0f};
        for (const Eigen::Vector2d& p : convexHull(supportFeet))
            polygon.points_m.emplace_back(p.x(), p.y(), 0.0008);
        scene.lines.push_back(std::move(polygon));
    }
    if (options.centreOfMass) {
        Marker com;
        com.position_m = {f.centreOfMass_m.x(), f.centreOfMass_m.y(), 0.0};
        com.colour = {1.0f, 0.84f, 0.0f, 1.0f};
        com.diameter_px = 12.0f;
        com.onTop = true;
        scene.markers.push_back(com);
    }
    return scene;
}

} // namespace gs::render
