// Kinematics of one powered offset caster module, derived from the no-slip constraint
// (core/README.md, Kinematics)
//   v + w J2 S_i − b (w + φ̇_i) u⊥_i = r ρ̇_i u_i
// All vectors are in the base frame {B}; joint order (σ̇, ρ̇, φ̇) for the 3×3 forms.
#pragma once

#include <Eigen/Core>

#include "core/base/types.hpp"
#include "core/model/module_geometry.hpp"

namespace omnicaster {

// p_BC: contact point C_i = S_i − b u_i.
Eigen::Vector2d contact_point(const ModuleGeometry& g, double steer);

// J_i (Eq 7 corrected): twist = J_i (σ̇, ρ̇, φ̇). det J_i = r b.
Eigen::Matrix3d module_jacobian(const ModuleGeometry& g, double steer);
// J_i⁻¹ (Eq 8 corrected), rows (σ̇, ρ̇, φ̇), in closed form.
Eigen::Matrix3d module_inverse_jacobian(const ModuleGeometry& g, double steer);
// Rows 2–3 of J_i⁻¹: (ρ̇, φ̇) = reduced_inverse · twist (Eq 9–10 corrected; σ removed).
Eigen::Matrix<double, 2, 3> reduced_inverse_jacobian(const ModuleGeometry& g, double steer);

// The three joint rates one module needs to follow a twist of the base.
struct ModuleRates {
  double drive_rate;  // ρ̇ [rad/s]
  double steer_rate;  // φ̇ [rad/s]
  double twist_rate;  // σ̇ = w + φ̇ [rad/s], absolute yaw rate of wheel and fork
};
ModuleRates module_rates(const ModuleGeometry& g, double steer, const Twist& twist);

}  // namespace omnicaster
