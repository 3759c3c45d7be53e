// Fig 5's contour lines on a grid that follows the valley (core/README.md, Analyses): each row of
// wheel radii has its own minimum of the condition number as a node, found by golden section,
// and its other nodes spaced ever closer toward it, so that a narrow valley (κ − 1 changes by
// decades within a millimetre of b = r/√6) is resolved wherever it runs; marching squares on
// that grid's quadrilaterals, the segments chained into lines. A uniform grid misses the dip
// between its nodes and draws the valley's contours as beads.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/analyses/design_search.hpp"
#include "core/analyses/sweeps.hpp"

namespace omnicaster {

// One contour line: points (b, r) [m] along it.
struct ContourLine {
  double kappa;
  std::vector<Eigen::Vector2d> points;
};

// For `rows` wheel radii across `wheel_radius` (its lo..hi; its own n is ignored) and offsets in
// `caster_offset`, every wheel along `common_heading`: on each row the minimum of κ (`metric`)
// among 64 offsets refined by golden section, then 48 nodes either side of it at squared
// spacing; the lines where κ equals each of `kappas`, their points where the level crosses the
// cells' edges found by bisection on κ along them (a saddle decided by the cell's mean).
// @pre rows ≥ 2, 0 < lo < hi on both ranges.
std::vector<ContourLine> design_contours(const RobotParams& params, const Range& wheel_radius,
                                         const Interval& caster_offset,
                                         std::span<const double> kappas, InertiaMetric metric,
                                         double common_heading, int rows);

}  // namespace omnicaster
