// The physical ranges of what a base is asked to do and where (app/cli/README.md, Physical
// ranges): commanded speeds, places and headings, steer angles. Scripts, trajectories, the
// command line and Python check what they read against these.
#pragma once

#include "core/base/physical_range.hpp"

namespace omnicaster {

inline constexpr PhysicalRange kLinearSpeedRange{-100.0, 100.0, "m/s"};     // a commanded vx, vy
inline constexpr PhysicalRange kAngularSpeedRange{-100.0, 100.0, "rad/s"};  // a commanded ω
inline constexpr PhysicalRange kLinearAccelerationRange{-1000.0, 1000.0, "m/s²"};
inline constexpr PhysicalRange kAngularAccelerationRange{-1000.0, 1000.0, "rad/s²"};
inline constexpr PhysicalRange kPositionRange{-1e4, 1e4, "m"};         // a place in the world
inline constexpr PhysicalRange kHeadingRange{-36000.0, 36000.0, "°"};  // a heading, turns counted
inline constexpr PhysicalRange kSteerAngleRange{-360.0, 360.0, "°"};  // a steer angle or heading ψ

}  // namespace omnicaster
