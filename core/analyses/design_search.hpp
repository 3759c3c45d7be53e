// The paper's stated aim (core/README.md, Analyses): the caster offset b (and optionally wheel
// radius r) that minimises the worst condition number of the inertia ellipse over all common
// headings ψ.
#pragma once

#include <numbers>
#include <optional>
#include <vector>

#include "core/analyses/sweeps.hpp"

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

// Whether the best offset follows b = r/√6 (core/README.md, Analyses): the wheels' inertias are the
// disc defaults, which grow with r², and no motor's rotor (a fixed G² J) weighs on the joints.
bool disc_wheel_threshold(const RobotParams& params);

// With the wheel radius free as well, the optimum is not one design: for the disc wheels of the
// mass model every design on b = r/√6 has worst κ = 1 (core/README.md, Analyses), and a 2-D
// search returns whichever it meets last. The best b for each of `samples` radii across
// `wheel_radius` (each by design_search with r fixed), and the line b = ratio · r through them:
struct OptimalLine {
  std::vector<DesignCandidate> samples;  // the best b per sampled r, r ascending
  // The r spanned by the samples on the optimum (the least worst κ within
  // kLineConditionTolerance, b not at an end of the offset interval), when two or more are: the
  // optimum is then a curve b*(r), not a design. Empty when it is one design (use design_search).
  std::optional<Interval> radius;
  // b/r when that curve is a line through the origin (b/r within kLineRatioSpread of its mean).
  std::optional<double> ratio;
};
inline constexpr double kLineConditionTolerance = 1e-6;
inline constexpr double kLineRatioSpread = 0.01;
// @pre valid intervals, samples >= 2.
OptimalLine optimal_line(const RobotParams& params, Interval caster_offset, Interval wheel_radius,
                         InertiaMetric metric, int samples = 9, int grid_points = 41,
                         double heading_step = std::numbers::pi / 360.0);

}  // namespace omnicaster
