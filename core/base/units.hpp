// Degrees and rpm at the user-facing edge, radians and rad/s inside (core/README.md, Conventions).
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

// Motor speeds are in rpm at the edge (robot files, telemetry), rad/s inside.
inline constexpr double kRpmPerRadPerSecond = 60.0 / (2.0 * std::numbers::pi);

constexpr double rpm_to_rad_per_second(double rpm) {
  return rpm / kRpmPerRadPerSecond;
}

}  // namespace omnicaster
