// Degrees and radians. hoikit computes in radians; options, reports and tests that speak
// degrees convert with these factors (`angle_rad * kDegreesPerRadian`).
#pragma once

#include <numbers>

namespace hoikit {

inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

}  // namespace hoikit
