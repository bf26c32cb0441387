#include "render/camera_presets.h"
#include "common/units.h"

#include <algorithm>
#include <numbers>

namespace gs::render {

namespace {

struct Preset {
    const char* name;
    double yaw_deg, pitch_deg;
    bool follows;
};

// Yaw is the eye's azimuth from +x; the robot faces +y, so yaw 90 looks at its front.
constexpr Preset kPresets[] = {
    {"default", kDefaultYaw_deg, kDefaultPitch_deg, false},
    {"side", 0.0, 8.0, false},
    {"top", -90.0, 89.0, false},
    {"front", 90.0, 12.0, false},
    {"follow", kDefaultYaw_deg, kDefaultPitch_deg, true},
};

} // namespace

const std::vector<std::string>& cameraPresetNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const Preset& p : kPresets)
            n.emplace_back(p.name);
        return n;
    }();
    return names;
}

std::optional<Camera> cameraPreset(const std::string& name, const Eigen::Vector3d& robot_m,
                                   const Eigen::Vector3d& start_m) {
    const auto* preset = std::find_if(std::begin(kPresets), std::end(kPresets),
                                      [&](const Preset& p) { return name == p.name; });
    if (preset == std::end(kPresets))
        return std::nullopt;
    const Eigen::Vector2d centre =
        preset->follows ? robot_m.head<2>() : Eigen::Vector2d(0.5 * (robot_m + start_m).head<2>());
    // Back off so the whole path stays in view of a still camera.
    const double path_m = preset->follows ? 0.0 : (robot_m - start_m).head<2>().norm();
    const double distance_m = kDefaultDistance_m + 1.2 * path_m;
    Camera c =
        Camera::orbit({centre.x(), centre.y(), kViewTargetHeight_m}, preset->yaw_deg * kRadPerDeg,
                      preset->pitch_deg * kRadPerDeg, distance_m, 40.0);
    c.far_m = 60.0;
    return c;
}

} // namespace gs::render
