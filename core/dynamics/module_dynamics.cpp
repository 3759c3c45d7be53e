#include "core/dynamics/module_dynamics.hpp"

#include <cmath>

#include <Eigen/LU>

namespace omnicaster {

Eigen::Matrix3d joint_space_inertia(const ModuleGeometry& g, const ModuleInertia& m, double steer) {
  // body Jacobians in the module's rolling frame (u, u⊥), columns (σ̇, ρ̇, φ̇) (Eq 16):
  // wheel centre moves at r ρ̇ u; the chassis point P2 = S + e moves at r ρ̇ u + b σ̇ u⊥ + w J2 e
  // with w = σ̇ − φ̇ and J2 e = (d2 − h)(sin φ, cos φ) in (u, u⊥).
  const double r = g.wheel_radius, b = g.caster_offset;
  const double e = m.module_radius - g.base_radius;
  const double ju = e * std::sin(steer), jp = e * std::cos(steer);
  Eigen::Matrix<double, 2, 3> Jv_wheel;
  Jv_wheel << 0.0, r, 0.0,  //
      0.0, 0.0, 0.0;
  Eigen::Matrix<double, 2, 3> Jv_module;
  Jv_module << ju, r, -ju,  //
      b + jp, 0.0, -jp;
  const Eigen::RowVector3d wheel_yaw(1.0, 0.0, 0.0);   // σ̇
  const Eigen::RowVector3d wheel_spin(0.0, 1.0, 0.0);  // ρ̇
  const Eigen::RowVector3d base_yaw(1.0, 0.0, -1.0);   // w = σ̇ − φ̇

  // A = Σ m Jvᵀ Jv + Jωᵀ I Jω, and the motors' rotors G² J on their joints' own coordinates
  Eigen::Matrix3d a = m.wheel_mass * Jv_wheel.transpose() * Jv_wheel +
                      m.wheel_yaw_inertia * wheel_yaw.transpose() * wheel_yaw +
                      m.wheel_spin_inertia * wheel_spin.transpose() * wheel_spin +
                      m.module_mass * Jv_module.transpose() * Jv_module +
                      m.module_yaw_inertia * base_yaw.transpose() * base_yaw;
  a(1, 1) += m.drive_rotor_inertia;
  a(2, 2) += m.steer_rotor_inertia;
  return a;
}

Eigen::Matrix3d module_task_space_inertia(const ModuleGeometry& g, const ModuleInertia& m,
                                          double steer) {
  const Eigen::Matrix3d Jinv = module_inverse_jacobian(g, steer);
  return Jinv.transpose() * joint_space_inertia(g, m, steer) * Jinv;
}

Eigen::Matrix2d translational_inertia_yaw_free(const Eigen::Matrix3d& lambda) {
  const double l_ww = lambda(2, 2);
  // a PSD Λ with Λ_ωω = 0 has Λ_vω = 0: nothing to eliminate
  if (!(l_ww > 1e-300)) return lambda.topLeftCorner<2, 2>();
  const Eigen::Vector2d l_vw = lambda.topRightCorner<2, 1>();
  return lambda.topLeftCorner<2, 2>() - l_vw * l_vw.transpose() / l_ww;
}

double rotational_inertia_translation_free(const Eigen::Matrix3d& lambda) {
  const Eigen::Matrix2d l_vv = lambda.topLeftCorner<2, 2>();
  const Eigen::Vector2d l_vw = lambda.topRightCorner<2, 1>();
  const double det = l_vv.determinant();
  if (!(std::abs(det) > 1e-300)) return lambda(2, 2);
  return lambda(2, 2) - l_vw.dot(l_vv.inverse() * l_vw);
}

}  // namespace omnicaster
