// The inertia and maneuverability ellipsoids over the whole twist (vx, vy, ω), with the angular
// axis scaled by a characteristic length L so that metres and radians compare (core/README.md,
// Analyses). The planar ellipses (core/analyses/ellipses.hpp) are their w = 0 sections.
#pragma once

#include <Eigen/Core>

#include "core/analyses/ellipses.hpp"
#include "core/base/types.hpp"

namespace omnicaster {

// The ellipsoid {x : xᵀ Q x ≤ 1} in the scaled coordinates x = (vx, vy, L ω) (or the same for
// accelerations), Q symmetric positive definite.
struct Ellipsoid {
  Eigen::Matrix3d shape = Eigen::Matrix3d::Zero();      // Q
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Zero();  // 1/√λ_k(Q), largest first
  // column k: the unit eigenvector of Q along semi_axes[k]
  Eigen::Matrix3d directions = Eigen::Matrix3d::Identity();
  // the condition number of the matrix the ellipsoid is drawn from (Λ̃ or J̃⁻¹), comparable with
  // the planar κ of the same matrix: λmax/λmin(Λ̃) (the axes' ratio squared) for the inertia,
  // σmax/σmin(J̃⁻¹) (the axes' ratio) for the maneuverability
  double condition = 0.0;
};

// The ellipsoid of a symmetric positive definite Q: eigenvectors, 1/√eigenvalues.
// @pre Q symmetric positive definite.
Ellipsoid quadric_ellipsoid(const Eigen::Matrix3d& shape);

// Inertia ellipsoid: the twists of unit kinetic energy, ẋᵀ Λ_aug ẋ = 1 (Poinsot's ellipsoid),
// scaled: Q = S⁻¹ Λ_aug S⁻¹ with S = diag(1, 1, L). Its ω = 0 section is the ellipse of
// Λ_aug[0:2, 0:2] (the `locked` metric) and its shadow on the (vx, vy) plane the ellipse of
// ((Λ_aug⁻¹)[0:2, 0:2])⁻¹ (`free`), each with semi-axes 1/√λ: the Ellipses panel draws the same
// matrices with semi-axes 1/λ (unit force → acceleration), the same directions, κ the same.
// @pre L > 0, Λ_aug positive definite.
Ellipsoid inertia_ellipsoid(const Eigen::Matrix3d& task_space_inertia, double length);

// Maneuverability ellipsoid: the twists reachable with ‖q̇‖ ≤ 1, ẋᵀ J_aug⁻ᵀ J_aug⁻¹ ẋ ≤ 1, scaled:
// Q = S⁻¹ J_aug⁻ᵀ J_aug⁻¹ S⁻¹. Its ω = 0 section is maneuverability_ellipse exactly.
// @pre L > 0, J_aug⁻¹ of full column rank.
Ellipsoid maneuverability_ellipsoid(const InverseJacobian& inverse_jacobian, double length);

// The ω = 0 section {(vx, vy) : x_vᵀ Q[0:2, 0:2] x_v = 1}, semi-axes 1/√λ(Q[0:2, 0:2]).
Ellipse section_at_zero_rate(const Ellipsoid& e);
// The shadow of the ellipsoid on the (vx, vy) plane: the ellipse of ((Q⁻¹)[0:2, 0:2])⁻¹.
Ellipse shadow_on_plane(const Ellipsoid& e);

}  // namespace omnicaster
