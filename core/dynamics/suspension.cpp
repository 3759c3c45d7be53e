#include "core/dynamics/suspension.hpp"

#include <cmath>

#include "core/dynamics/mass_distribution.hpp"

namespace omnicaster {

SuspensionSpring resolve_suspension(const RobotParams& params) {
  const int n = params.geometry.count;
  const double sprung_per_module =
      (n * resolve_module_inertia(params).module_mass + params.mass.chassis) / n;  // [kg]
  const double weight_per_module = sprung_per_module * kGravity;
  SuspensionSpring out{};
  out.stiffness = params.suspension.stiffness.value_or(weight_per_module / kDefaultSag);
  out.damping = params.suspension.damping.value_or(2.0 * kDefaultDampingRatio *
                                                   std::sqrt(out.stiffness * sprung_per_module));
  out.travel = params.suspension.travel;
  out.sag = weight_per_module / out.stiffness;
  return out;
}

}  // namespace omnicaster
