#pragma once
// What the renderer draws: a plain value, independent of the simulator and of GL.
// Frames: world x right, y forward, z up; z = 0 is the floor. Lengths in metres.
#include <Eigen/Geometry>

#include <vector>

namespace gs::render {

/// Linear colour, each channel 0..1.
struct Rgba {
    float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;
};

/// A box centred on pose.translation(), edges along the pose's axes.
struct Box {
    Eigen::Vector3d size_m{0.1, 0.1, 0.1};
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    Rgba colour;
    /// Drawn translucent (alpha = colour.a * kGhostAlpha) after the opaque geometry, no shadow.
    bool ghost = false;
    bool castsShadow = true;
};

inline constexpr float kGhostAlpha = 0.4f;

/// A polyline of constant screen width (foot trail, support polygon).
struct LineStrip {
    std::vector<Eigen::Vector3d> points_m;
    Rgba colour{0.1f, 0.1f, 0.1f, 1.0f};
    float width_px = 2.0f;
    bool closed = false; ///< joins the last point to the first
    bool onTop = false;  ///< drawn without depth test (never hidden by boxes)
};

/// A round dot of constant screen size with a dark rim (contact, projected centre of mass).
struct Marker {
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
    Rgba colour{1.0f, 0.2f, 0.2f, 1.0f};
    float diameter_px = 8.0f;
    bool onTop = false;
};

/// A square floor at z = 0 covering centre_m ± halfExtent_m, with grid lines every spacing_m.
struct FloorGrid {
    bool visible = true;
    Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
    double halfExtent_m = 0.5;
    double spacing_m = 0.05;
    int majorEvery = 5; ///< every n-th line (counted from centre) uses majorLineColour; 0 = none
    Rgba floorColour{0.86f, 0.86f, 0.84f, 1.0f};
    Rgba lineColour{0.72f, 0.72f, 0.70f, 1.0f};
    Rgba majorLineColour{0.58f, 0.58f, 0.56f, 1.0f};
};

/// A perspective camera. fovY_deg is the vertical field of view.
struct Camera {
    Eigen::Vector3d eye_m{0.5, -0.8, 0.5};
    Eigen::Vector3d target_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    double fovY_deg = 40.0;
    double near_m = 0.01;
    double far_m = 50.0;

    /// Orbit parameters: yaw_rad is the eye's azimuth about +z measured from +x (yaw 0 looks
    /// from +x towards -x; yaw pi/2 from +y, i.e. from in front of a robot facing +y),
    /// pitch_rad the elevation above the horizontal plane of the target.
    static Camera orbit(const Eigen::Vector3d& target_m, double yaw_rad, double pitch_rad,
                        double distance_m, double fovY_deg = 40.0);
};

/// One directional light. toLight points from the scene towards the light (normalised on use).
struct Light {
    Eigen::Vector3d toLight{0.4, -0.3, 1.0};
    float ambient = 0.38f;
    float diffuse = 0.62f;
    bool shadows = true; ///< planar shadows of the boxes on the floor
    Rgba shadowColour{0.0f, 0.0f, 0.0f, 0.45f};
};

struct Scene {
    std::vector<Box> boxes;
    std::vector<LineStrip> lines;
    std::vector<Marker> markers;
    FloorGrid floor;
    Camera camera;
    Light light;
    Rgba background{0.8f, 0.85f, 0.9f, 1.0f};
};

/// A box of square cross-section thickness_m spanning from a_m to b_m (a leg link).
Box linkBox(const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m, double thickness_m,
            const Rgba& colour);

} // namespace gs::render
