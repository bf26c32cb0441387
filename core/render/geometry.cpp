#include "render/geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gs::render {

namespace {

void push(std::vector<float>* out, const Eigen::Vector3d& v) {
    out->push_back(static_cast<float>(v.x()));
    out->push_back(static_cast<float>(v.y()));
    out->push_back(static_cast<float>(v.z()));
}

void push(std::vector<float>* out, const Rgba& c) {
    out->insert(out->end(), {c.r, c.g, c.b, c.a});
}

void appendLineVertex(std::vector<float>* out, const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                      float offset_px, const Rgba& colour) {
    push(out, p);
    push(out, q);
    out->push_back(offset_px);
    push(out, colour);
}

void appendSegment(std::vector<float>* out, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   float half, const Rgba& colour) {
    // The shader offsets along the screen normal of (other - position); at b that direction is
    // reversed, so the sign flips to stay on the same side of the segment.
    appendLineVertex(out, a, b, half, colour);
    appendLineVertex(out, a, b, -half, colour);
    appendLineVertex(out, b, a, -half, colour);
    appendLineVertex(out, b, a, -half, colour);
    appendLineVertex(out, a, b, -half, colour);
    appendLineVertex(out, b, a, half, colour);
}

} // namespace

Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up) {
    Eigen::Vector3d f = target - eye;
    if (f.norm() < 1e-12)
        f = -Eigen::Vector3d::UnitZ();
    f.normalize();
    Eigen::Vector3d s = f.cross(up);
    if (s.norm() < 1e-9)
        s = f.cross(std::abs(f.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY());
    s.normalize();
    const Eigen::Vector3d u = s.cross(f);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<1, 3>(0, 0) = s.transpose();
    m.block<1, 3>(1, 0) = u.transpose();
    m.block<1, 3>(2, 0) = -f.transpose();
    m(0, 3) = -s.dot(eye);
    m(1, 3) = -u.dot(eye);
    m(2, 3) = f.dot(eye);
    return m;
}

Eigen::Matrix4d perspective(double fovY_deg, double aspect, double near_m, double far_m) {
    const double t = 1.0 / std::tan(0.5 * fovY_deg * std::numbers::pi / 180.0);
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 0) = t / aspect;
    m(1, 1) = t;
    m(2, 2) = (far_m + near_m) / (near_m - far_m);
    m(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
    m(3, 2) = -1.0;
    return m;
}

Eigen::Matrix4d projectionMatrix(const Camera& camera, double aspect) {
    const double fov = std::clamp(camera.fovY_deg, 1.0, 170.0);
    const double near_m = std::max(camera.near_m, 1e-5);
    const double far_m = std::max(camera.far_m, near_m * 2.0);
    return perspective(fov, aspect, near_m, far_m);
}

Eigen::Matrix4d boxModel(const Box& box) {
    Eigen::Matrix4d m = box.pose.matrix();
    m.block<3, 3>(0, 0) = m.block<3, 3>(0, 0) * box.size_m.cwiseAbs().asDiagonal();
    return m;
}

Eigen::Matrix4d planarShadowMatrix(const Eigen::Vector3d& toLight) {
    // Point p goes to p - (p.z / l.z) l, written homogeneously (w' = l.z).
    const Eigen::Vector3d l = toLight.normalized();
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 0) = l.z();
    m(0, 2) = -l.x();
    m(1, 1) = l.z();
    m(1, 2) = -l.y();
    m(3, 3) = l.z();
    return m;
}

std::vector<float> cubeVertices() {
    std::vector<float> v;
    v.reserve(24 * 6);
    for (int axis = 0; axis < 3; ++axis) {
        for (int sign : {1, -1}) {
            Eigen::Vector3d n = Eigen::Vector3d::Zero();
            n[axis] = sign;
            // (u, w) span the face so that u x w = n: corners listed counter-clockwise seen
            // from outside.
            Eigen::Vector3d u = Eigen::Vector3d::Zero();
            u[(axis + 1) % 3] = 1.0;
            const Eigen::Vector3d w = n.cross(u);
            const double corners[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
            for (const auto& c : corners) {
                push(&v, 0.5 * n + c[0] * u + c[1] * w);
                push(&v, n);
            }
        }
    }
    return v;
}

std::vector<std::uint16_t> cubeIndices() {
    std::vector<std::uint16_t> idx;
    for (std::uint16_t f = 0; f < 6; ++f) {
        const std::uint16_t b = static_cast<std::uint16_t>(f * 4);
        idx.insert(idx.end(),
                   {b, static_cast<std::uint16_t>(b + 1), static_cast<std::uint16_t>(b + 2), b,
                    static_cast<std::uint16_t>(b + 2), static_cast<std::uint16_t>(b + 3)});
    }
    return idx;
}

FloorGeometry floorGeometry(const FloorGrid& floor) {
    FloorGeometry g;
    const double h = std::abs(floor.halfExtent_m);
    const Eigen::Vector3d c(floor.centre_m.x(), floor.centre_m.y(), 0.0);
    const Eigen::Vector3d corners[4] = {c + Eigen::Vector3d(-h, -h, 0),
                                        c + Eigen::Vector3d(h, -h, 0), c + Eigen::Vector3d(h, h, 0),
                                        c + Eigen::Vector3d(-h, h, 0)};
    for (int i : {0, 1, 2, 0, 2, 3})
        push(&g.xyz, corners[i]);
    g.quadCount = 6;

    std::vector<float> minor, major;
    if (floor.spacing_m > 0.0 && h > 0.0) {
        constexpr int kMaxLinesPerAxis = 1000;
        const int n =
            std::min(static_cast<int>(std::floor(h / floor.spacing_m + 1e-9)), kMaxLinesPerAxis);
        for (int k = -n; k <= n; ++k) {
            const bool isMajor = floor.majorEvery > 0 && k % floor.majorEvery == 0;
            std::vector<float>* out = isMajor ? &major : &minor;
            const double o = k * floor.spacing_m;
            push(out, c + Eigen::Vector3d(o, -h, 0));
            push(out, c + Eigen::Vector3d(o, h, 0));
            push(out, c + Eigen::Vector3d(-h, o, 0));
            push(out, c + Eigen::Vector3d(h, o, 0));
        }
    }
    g.minorFirst = g.quadCount;
    g.minorCount = static_cast<int>(minor.size() / 3);
    g.majorFirst = g.minorFirst + g.minorCount;
    g.majorCount = static_cast<int>(major.size() / 3);
    g.xyz.insert(g.xyz.end(), minor.begin(), minor.end());
    g.xyz.insert(g.xyz.end(), major.begin(), major.end());
    return g;
}

void appendLineStrip(const LineStrip& strip, std::vector<float>* lineVertices,
                     std::vector<float>* markerVertices) {
    const auto& p = strip.points_m;
    if (p.size() < 2)
        return;
    const float width = std::max(strip.width_px, 1.0f);
    const float half = 0.5f * width;
    const std::size_t segments = strip.closed && p.size() > 2 ? p.size() : p.size() - 1;
    for (std::size_t i = 0; i < segments; ++i)
        appendSegment(lineVertices, p[i], p[(i + 1) % p.size()], half, strip.colour);
    if (width > 2.0f) {
        for (const auto& q : p)
            appendMarker(q, strip.colour, width, 0.0f, markerVertices);
    }
}

void appendMarker(const Eigen::Vector3d& centre, const Rgba& colour, float diameter_px,
                  float rim_px, std::vector<float>* markerVertices) {
    const float corners[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
        push(markerVertices, centre);
        markerVertices->insert(markerVertices->end(), {c[0], c[1], diameter_px, rim_px});
        push(markerVertices, colour);
    }
}

} // namespace gs::render
