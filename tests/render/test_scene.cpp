#include "test_scene.h"
#include "common/units.h"

#include <cmath>
#include <numbers>

namespace gs::render::test {

namespace {

constexpr double kLink = 0.012; // link cross-section, m

Eigen::Vector3d radial(double angle_rad, double r, double z) {
    return {r * std::cos(angle_rad), r * std::sin(angle_rad), z};
}

} // namespace

TestScene makeTestScene() {
    TestScene t;
    Scene& s = t.scene;
    s.background = {0.8f, 0.85f, 0.9f, 1.0f};
    s.floor.halfExtent_m = 0.5;
    s.floor.spacing_m = 0.05;
    s.camera = Camera::orbit({0.0, 0.0, 0.03}, 50.0 * kRadPerDeg, 30.0 * kRadPerDeg, 0.6, 40.0);
    s.light.toLight = {0.35, -0.5, 1.0};

    Box trunk;
    trunk.size_m = {0.12, 0.22, 0.05};
    trunk.pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.045);
    trunk.colour = {0.45f, 0.48f, 0.53f, 1.0f};
    s.boxes.push_back(trunk);

    const Rgba colours[6] = {{0.85f, 0.20f, 0.20f, 1.0f}, {0.95f, 0.55f, 0.10f, 1.0f},
                             {0.90f, 0.80f, 0.15f, 1.0f}, {0.20f, 0.70f, 0.30f, 1.0f},
                             {0.20f, 0.45f, 0.85f, 1.0f}, {0.60f, 0.30f, 0.80f, 1.0f}};
    // Legs 0-2 on the right (x > 0) front to rear, 3-5 on the left front to rear.
    const double rowY[3] = {0.08, 0.0, -0.08};
    const double splay_deg[3] = {30.0, 0.0, -30.0};
    Eigen::Vector3d feet[6];
    for (int leg = 0; leg < 6; ++leg) {
        const bool right = leg < 3;
        const int row = leg % 3;
        const double side = right ? 1.0 : -1.0;
        const double angle =
            right ? splay_deg[row] * kRadPerDeg : (180.0 - splay_deg[row]) * kRadPerDeg;
        const Eigen::Vector3d hip(side * 0.06, rowY[row], 0.045);
        const Eigen::Vector3d knee0 = hip + radial(angle, 0.03, 0.0);
        const Eigen::Vector3d knee1 = hip + radial(angle, 0.0733, 0.025);
        feet[leg] = hip + radial(angle, 0.10, 0.0);
        feet[leg].z() = 0.5 * kLink;
        t.legColours[leg] = colours[leg];
        s.boxes.push_back(linkBox(hip, knee0, kLink, colours[leg]));
        s.boxes.push_back(linkBox(knee0, knee1, kLink, colours[leg]));
        s.boxes.push_back(linkBox(knee1, feet[leg], kLink, colours[leg]));
        t.femurMid[leg] = 0.5 * (knee0 + knee1);
    }

    // Trail of the right-front foot during its last swing, and the tripod's support polygon.
    LineStrip trail;
    trail.colour = {0.75f, 0.35f, 0.05f, 1.0f};
    trail.width_px = 2.0f;
    for (int i = 0; i <= 12; ++i) {
        const double u = i / 12.0;
        trail.points_m.emplace_back(feet[0].x(), feet[0].y() - 0.08 * (1.0 - u),
                                    0.025 * std::sin(std::numbers::pi * u));
    }
    s.lines.push_back(trail);
    LineStrip support;
    support.colour = {0.10f, 0.45f, 0.15f, 1.0f};
    support.width_px = 3.0f;
    support.closed = true;
    for (int leg : {0, 4, 2}) {
        support.points_m.emplace_back(feet[leg].x(), feet[leg].y(), 0.0);
        Marker contact;
        contact.position_m = {feet[leg].x(), feet[leg].y(), 0.0};
        contact.colour = {0.9f, 0.1f, 0.1f, 1.0f};
        contact.diameter_px = 9.0f;
        s.markers.push_back(contact);
    }
    s.lines.push_back(support);

    t.centreOfMass = {0.0, 0.0, 0.0};
    Marker com;
    com.position_m = t.centreOfMass;
    com.colour = {1.0f, 0.85f, 0.0f, 1.0f};
    com.diameter_px = 12.0f;
    com.onTop = true;
    s.markers.push_back(com);
    return t;
}

} // namespace gs::render::test
