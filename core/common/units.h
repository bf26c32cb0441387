#pragma once
// Angle units. Names carry their unit (_deg, _rad); conversions go through these two factors
// so that every file converts with the same double.
#include <numbers>

namespace gs {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

} // namespace gs
