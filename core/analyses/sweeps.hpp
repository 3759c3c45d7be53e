// Condition numbers over headings (Fig 6) and over wheel radius × caster offset (Fig 5).
#pragma once

#include <span>
#include <vector>

#include "core/analyses/ellipses.hpp"

namespace omnicaster {

// The four condition numbers every sweep reports.
struct ConditionNumbers {
  double inertia_paper;
  double inertia_locked;
  double inertia_free;
  double maneuverability;

  double inertia(InertiaMetric metric) const;
};
ConditionNumbers condition_numbers(const TaskSpaceAnalysis& analysis);

// Condition numbers with every wheel rolling along the common heading ψ (φ_i = ψ − β_i).
ConditionNumbers parallel_condition_numbers(const RobotParams& params, double common_heading);

struct PolarSample {
  int count;       // N
  double heading;  // ψ [rad]
  ConditionNumbers cond;
};
// For each N in `counts`, modules in polar symmetry (β_0 and everything else from `params`),
// headings 0, step, 2·step, ... < 2π (Fig 6).
std::vector<PolarSample> polar_sweep(const RobotParams& params, std::span<const int> counts,
                                     double heading_step);

// lo, lo + (hi − lo)/(n − 1), ..., hi; a single point lo when n = 1.
struct Range {
  double lo;
  double hi;
  int n;
  double at(int k) const { return n == 1 ? lo : lo + (hi - lo) * k / (n - 1); }
};

struct DesignSample {
  double wheel_radius;   // r [m]
  double caster_offset;  // b [m]
  ConditionNumbers cond;
};
// Condition numbers over r × b at the common heading ψ, r-major (Fig 5). Inertias that the robot
// file leaves at their defaults scale with r.
std::vector<DesignSample> design_grid(const RobotParams& params, const Range& wheel_radius,
                                      const Range& caster_offset, double common_heading);

// The robot with another wheel radius and caster offset.
RobotParams with_wheel(const RobotParams& params, double wheel_radius, double caster_offset);

}  // namespace omnicaster
