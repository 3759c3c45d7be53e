// Degrees at the user-facing edge, radians inside (core/README.md, Conventions).
#pragma once

#include <numbers>

namespace omnicaster {

inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

constexpr double deg_to_rad(double degrees) {
  return degrees * kRadiansPerDegree;
}
constexpr double rad_to_deg(double radians) {
  return radians / kRadiansPerDegree;
}

}  // namespace omnicaster
