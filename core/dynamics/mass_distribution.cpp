#include "core/dynamics/mass_distribution.hpp"

#include <cmath>

#include "core/base/check.hpp"
#include "core/kinematics/module_kinematics.hpp"

namespace omnicaster {

MassDistribution mass_distribution(const RobotParams& params, const ModuleVector& steer) {
  const int n = params.geometry.count;
  expect(steer.size() == n, "one steer angle per module");
  const ModuleInertia m = resolve_module_inertia(params);
  const double r = params.geometry.wheel_radius;

  MassDistribution out{};
  // sprung: the module shares at d2 on their radial lines, the chassis extra at its offset
  out.sprung_mass = n * m.module_mass + params.mass.chassis;
  Eigen::Vector2d first_moment =
      params.mass.chassis *
      Eigen::Vector2d(params.mass.chassis_offset[0], params.mass.chassis_offset[1]);
  for (int i = 0; i < n; ++i) {
    const double beta = params.geometry.beta[static_cast<std::size_t>(i)];
    first_moment +=
        m.module_mass * m.module_radius * Eigen::Vector2d(std::cos(beta), std::sin(beta));
  }
  const Eigen::Vector2d sprung_xy = out.sprung_mass > 0.0
                                        ? Eigen::Vector2d(first_moment / out.sprung_mass)
                                        : Eigen::Vector2d::Zero();
  out.sprung_com =
      Eigen::Vector3d(sprung_xy.x(), sprung_xy.y(), params.mass.com_height.value_or(r));

  // unsprung: the wheel over its contact point, fork and strut on the steer axis
  out.wheel_mass = m.wheel_mass;
  out.fork_mass = kForkMassFraction * m.wheel_mass;
  out.strut_mass = params.suspension.enabled ? kStrutMassFraction * m.wheel_mass : 0.0;
  out.unsprung_mass = out.wheel_mass + out.fork_mass + out.strut_mass;
  out.total_mass = out.sprung_mass + n * out.unsprung_mass;

  Eigen::Vector3d moment = out.sprung_mass * out.sprung_com;
  for (int i = 0; i < n; ++i) {
    const ModuleGeometry g = module_geometry(params, i);
    const Eigen::Vector2d wheel = contact_point(g, steer[i]);
    const Eigen::Vector2d axis = steer_axis(g);
    moment +=
        out.wheel_mass * Eigen::Vector3d(wheel.x(), wheel.y(), g.wheel_radius) +
        (out.fork_mass + out.strut_mass) * Eigen::Vector3d(axis.x(), axis.y(), g.wheel_radius);
  }
  out.center_of_mass =
      out.total_mass > 0.0 ? Eigen::Vector3d(moment / out.total_mass) : Eigen::Vector3d::Zero();
  return out;
}

}  // namespace omnicaster
