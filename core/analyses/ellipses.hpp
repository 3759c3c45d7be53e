// Inertia and maneuverability ellipses and their condition numbers (core/README.md, Analyses, Fig
// 4).
#pragma once

#include <Eigen/Core>

#include "core/base/name_table.hpp"
#include "core/base/types.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// A planar ellipse centred on the base origin, in {B}.
struct Ellipse {
  Eigen::Vector2d semi_axes;   // largest first
  Eigen::Matrix2d directions;  // column k: unit direction of semi_axes[k]
  double condition;  // semi_axes[0] / semi_axes[1] ≥ 1 (1 = isotropic; inf if degenerate)
};

// Inertia ellipse of a translational inertia Λ_v (kg): semi-axes are the singular values of Λ_v⁻¹
// (1/kg), so the major axis is the easiest direction to accelerate.
Ellipse inertia_ellipse(const Eigen::Matrix2d& translational_inertia);

// Translational section (w = 0) of the maneuverability ellipsoid ẋᵀ J_aug⁻ᵀ J_aug⁻¹ ẋ ≤ 1:
// semi-axes 1/σ_k(J_aug⁻¹[:, 0:2]) in m/s per unit joint-rate norm (rad/s).
Ellipse maneuverability_ellipse(const InverseJacobian& inverse_jacobian);

enum class InertiaMetric { paper, locked, free };
inline constexpr NameTable<InertiaMetric, 3> kInertiaMetrics{{{
    {InertiaMetric::paper, "paper"},
    {InertiaMetric::locked, "locked"},
    {InertiaMetric::free, "free"},
}}};

// The one of three values that `metric` names.
template <typename T>
const T& select_metric(InertiaMetric metric, const T& paper, const T& locked, const T& free) {
  switch (metric) {
    case InertiaMetric::locked:
      return locked;
    case InertiaMetric::free:
      return free;
    case InertiaMetric::paper:
      break;
  }
  return paper;
}

// Everything the analyses and panels show for one configuration.
struct TaskSpaceAnalysis {
  PlatformInertias inertias;
  Ellipse inertia_paper;
  Ellipse inertia_locked;
  Ellipse inertia_free;
  Ellipse maneuverability;

  const Ellipse& inertia(InertiaMetric metric) const;
};
TaskSpaceAnalysis analyze_task_space(const RobotParams& params, const ModuleVector& steer);

}  // namespace omnicaster
