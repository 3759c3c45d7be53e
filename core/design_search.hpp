// The paper's stated aim (core/README.md, Analyses): the caster offset b (and optionally wheel
// radius r) that minimises the worst condition number of the inertia ellipse over all common
// headings ψ.
#pragma once

#include <numbers>
#include <optional>
#include <vector>

#include "core/sweeps.hpp"

namespace omnicaster {

struct Interval {
  double lo;
  double hi;
};

struct DesignCandidate {
  double wheel_radius;     // r [m]
  double caster_offset;    // b [m]
  double worst_condition;  // max over headings of the chosen inertia condition number
  double worst_heading;    // ψ [rad] where that maximum occurs
};

struct DesignSearchResult {
  DesignCandidate best;
  std::vector<DesignCandidate> table;  // the coarse grid that seeded the refinement, r-major
};

// Worst condition number over headings 0, step, ... < 2π for one design.
DesignCandidate worst_over_headings(const RobotParams& params, InertiaMetric metric,
                                    double heading_step);

// Coarse grid over b (× r when given), then golden-section refinement around the best cell.
// Headings are sampled every `heading_step` radians.
DesignSearchResult design_search(const RobotParams& params, Interval caster_offset,
                                 std::optional<Interval> wheel_radius, InertiaMetric metric,
                                 int grid_points = 41,
                                 double heading_step = std::numbers::pi / 360.0);

}  // namespace omnicaster
