#include "core/model/module_geometry.hpp"

#include <cmath>

#include "core/base/check.hpp"

namespace omnicaster {

ModuleGeometry module_geometry(const RobotParams& params, int module) {
  expect(module >= 0 && module < params.geometry.count, "module index out of range");
  const Geometry& g = params.geometry;
  // the module as built: its own h, r and b where the robot file gives them
  const ModuleOverride& o = g.modules[static_cast<std::size_t>(module)];
  const ModuleGeometry out{
      g.beta[static_cast<std::size_t>(module)], o.base_radius.value_or(g.base_radius),
      o.wheel_radius.value_or(g.wheel_radius), o.caster_offset.value_or(g.caster_offset)};
  expect(out.wheel_radius > 0.0 && out.caster_offset > 0.0,
         "needs r > 0 and b > 0 (validate the robot)");
  return out;
}

Eigen::Vector2d steer_axis(const ModuleGeometry& g) {
  return g.base_radius * Eigen::Vector2d(std::cos(g.beta), std::sin(g.beta));
}

}  // namespace omnicaster
