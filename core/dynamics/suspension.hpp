// The suspension's numbers with their defaults resolved (core/README.md, Suspension and wheel
// loads): one spring and damper per module, tuned on the sprung weight each module carries on
// average.
#pragma once

#include "core/model/robot_params.hpp"

namespace omnicaster {

inline constexpr double kDefaultSag = 0.01;          // [m], the default spring's static sag
inline constexpr double kDefaultDampingRatio = 0.7;  // of the default damper

struct SuspensionSpring {
  double stiffness;  // k [N/m]
  double damping;    // c [N s/m]
  double travel;     // [m], hard stops at ± travel about the rest position
  double sag;        // the mean compression at rest, sprung weight / (N k) [m]
};

// k defaults to (sprung weight / N) / kDefaultSag; c to 2 ζ √(k m_s / N) with ζ = 0.7.
SuspensionSpring resolve_suspension(const RobotParams& params);

}  // namespace omnicaster
