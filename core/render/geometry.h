#pragma once
// CPU side of the renderer: camera matrices, the unit cube, floor grid, screen-width line
// ribbons and marker quads as flat float arrays ready for glBufferData. No GL calls here.
#include "render/scene.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace gs::render {

Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up);
Eigen::Matrix4d perspective(double fovY_deg, double aspect, double near_m, double far_m);
/// The camera's perspective matrix, with fov, near and far clamped to usable values.
Eigen::Matrix4d projectionMatrix(const Camera& camera, double aspect);

/// pose * scale(size): maps the unit cube [-0.5, 0.5]^3 onto the box.
Eigen::Matrix4d boxModel(const Box& box);

/// Projects points along toLight onto the plane z = 0 (toLight.z() must be > 0).
Eigen::Matrix4d planarShadowMatrix(const Eigen::Vector3d& toLight);

/// Unit cube with per-face normals: 24 vertices of (x, y, z, nx, ny, nz), 36 CCW indices.
std::vector<float> cubeVertices();
std::vector<std::uint16_t> cubeIndices();

/// Floor quad (6 vertices, triangles) then minor and major grid lines (GL_LINES), xyz only.
struct FloorGeometry {
    std::vector<float> xyz;
    int quadFirst = 0, quadCount = 0;
    int minorFirst = 0, minorCount = 0;
    int majorFirst = 0, majorCount = 0;
};
FloorGeometry floorGeometry(const FloorGrid& floor);

/// Line ribbon vertex: position(3), other end(3), signed half width in px(1), rgba(4).
inline constexpr int kLineVertexFloats = 11;
/// Marker vertex: centre(3), corner in [-1, 1]^2 (2), diameter px(1), rim px(1), rgba(4).
inline constexpr int kMarkerVertexFloats = 11;

/// Appends the strip's segments as triangles to *lineVertices and, for wide lines, round joins
/// as rimless discs to *markerVertices.
void appendLineStrip(const LineStrip& strip, std::vector<float>* lineVertices,
                     std::vector<float>* markerVertices);
void appendMarker(const Eigen::Vector3d& centre, const Rgba& colour, float diameter_px,
                  float rim_px, std::vector<float>* markerVertices);

} // namespace gs::render
