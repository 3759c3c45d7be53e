// One module's constant geometry: where its steer axis sits on the base and the size of its wheel
// and offset, as drawn or as built (a robot file's [[module]] tables; core/README.md,
// Conventions).
#pragma once

#include <Eigen/Core>

#include "core/model/robot_params.hpp"

namespace omnicaster {

// The constant part of module i: where its steer axis is and the wheel's dimensions.
struct ModuleGeometry {
  double beta;           // β_i [rad], angle of the steer axis about the base centre
  double base_radius;    // h [m]
  double wheel_radius;   // r [m]
  double caster_offset;  // b [m]
};

// Module `module`'s geometry: the nominal h, r, b with the module's own overrides (as built).
ModuleGeometry module_geometry(const RobotParams& params, int module);

// ψ_i = β_i + φ_i, the rolling direction in {B}.
inline double heading(const ModuleGeometry& g, double steer) {
  return g.beta + steer;
}

// p_BS: steer axis S_i = h (cos β, sin β).
Eigen::Vector2d steer_axis(const ModuleGeometry& g);

}  // namespace omnicaster
