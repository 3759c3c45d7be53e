#include "core/kinematics/module_kinematics.hpp"

#include <cmath>

#include "core/base/check.hpp"

namespace omnicaster {

Eigen::Vector2d contact_point(const ModuleGeometry& g, double steer) {
  const double psi = heading(g, steer);
  return steer_axis(g) - g.caster_offset * Eigen::Vector2d(std::cos(psi), std::sin(psi));
}

Eigen::Matrix3d module_jacobian(const ModuleGeometry& g, double steer) {
  const double h = g.base_radius, r = g.wheel_radius, b = g.caster_offset;
  const double sb = std::sin(g.beta), cb = std::cos(g.beta);
  const double psi = heading(g, steer);
  const double sp = std::sin(psi), cp = std::cos(psi);
  // columns (σ̇, ρ̇, φ̇): w = σ̇ − φ̇,  v = r ρ̇ u + b σ̇ u⊥ − w J2 S
  Eigen::Matrix3d J;
  J << h * sb - b * sp, r * cp, -h * sb,  //
      -h * cb + b * cp, r * sp, h * cb,   //
      1.0, 0.0, -1.0;
  return J;
}

Eigen::Matrix3d module_inverse_jacobian(const ModuleGeometry& g, double steer) {
  const double h = g.base_radius, r = g.wheel_radius, b = g.caster_offset;
  const double psi = heading(g, steer);
  const double sp = std::sin(psi), cp = std::cos(psi);
  const double sf = std::sin(steer), cf = std::cos(steer);
  // project the no-slip constraint on u⊥ (σ̇) and on u (ρ̇); φ̇ = σ̇ − w
  Eigen::Matrix3d Jinv;
  Jinv << -sp / b, cp / b, h * cf / b,  //
      cp / r, sp / r, h * sf / r,       //
      -sp / b, cp / b, h * cf / b - 1.0;
  return Jinv;
}

Eigen::Matrix<double, 2, 3> reduced_inverse_jacobian(const ModuleGeometry& g, double steer) {
  return module_inverse_jacobian(g, steer).bottomRows<2>();
}

ModuleRates module_rates(const ModuleGeometry& g, double steer, const Twist& twist) {
  // the rows of J_i⁻¹ applied directly: steer-axis velocity along u and u⊥
  const double psi = heading(g, steer);
  const double sp = std::sin(psi), cp = std::cos(psi);
  const double sf = std::sin(steer), cf = std::cos(steer);
  const double h = g.base_radius, w = twist[2];
  const double along = cp * twist[0] + sp * twist[1] + h * sf * w;
  const double across = -sp * twist[0] + cp * twist[1] + h * cf * w;
  const double twist_rate = across / g.caster_offset;
  return {
      .drive_rate = along / g.wheel_radius, .steer_rate = twist_rate - w, .twist_rate = twist_rate};
}

}  // namespace omnicaster
