#include "core/analyses/design_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/base/check.hpp"
#include "core/math/golden_section.hpp"

namespace omnicaster {

DesignCandidate worst_over_headings(const RobotParams& params, InertiaMetric metric,
                                    double heading_step) {
  expect(heading_step > 0.0, "heading step must be positive");
  DesignCandidate worst{params.geometry.wheel_radius, params.geometry.caster_offset, 0.0, 0.0};
  for (double psi = 0.0; psi < 2.0 * std::numbers::pi - 1e-12; psi += heading_step) {
    const double cond = parallel_condition_numbers(params, psi).inertia(metric);
    if (!(cond <= worst.worst_condition)) {
      worst.worst_condition = cond;
      worst.worst_heading = psi;
    }
  }
  return worst;
}

DesignSearchResult design_search(const RobotParams& params, Interval caster_offset,
                                 std::optional<Interval> wheel_radius, InertiaMetric metric,
                                 int grid_points, double heading_step) {
  expect(caster_offset.lo > 0.0 && caster_offset.hi >= caster_offset.lo, "bad offset interval");
  expect(!wheel_radius || (wheel_radius->lo > 0.0 && wheel_radius->hi >= wheel_radius->lo),
         "bad radius interval");
  expect(grid_points >= 3, "need at least 3 grid points");
  const Range b_range{caster_offset.lo, caster_offset.hi, grid_points};
  const Range r_range = wheel_radius ? Range{wheel_radius->lo, wheel_radius->hi, grid_points}
                                     : Range{params.geometry.wheel_radius, 0.0, 1};
  auto evaluate = [&](double r, double b) {
    return worst_over_headings(with_wheel(params, r, b), metric, heading_step);
  };

  // coarse grid
  DesignSearchResult out;
  out.table.reserve(static_cast<std::size_t>(r_range.n * b_range.n));
  int best_i = 0, best_j = 0;
  for (int i = 0; i < r_range.n; ++i) {
    for (int j = 0; j < b_range.n; ++j) {
      out.table.push_back(evaluate(r_range.at(i), b_range.at(j)));
      if (out.table.back().worst_condition <
          out.table[static_cast<std::size_t>(best_i * b_range.n + best_j)].worst_condition) {
        best_i = i, best_j = j;
      }
    }
  }

  // refine: alternate golden-section searches on b and r inside the neighbouring grid cells
  double r = r_range.at(best_i), b = b_range.at(best_j);
  const double b_lo = b_range.at(std::max(best_j - 1, 0));
  const double b_hi = b_range.at(std::min(best_j + 1, b_range.n - 1));
  const double r_lo = r_range.at(std::max(best_i - 1, 0));
  const double r_hi = r_range.at(std::min(best_i + 1, r_range.n - 1));
  for (int round = 0; round < (wheel_radius ? 3 : 1); ++round) {
    b = golden_section([&](double x) { return evaluate(r, x).worst_condition; }, b_lo, b_hi);
    if (wheel_radius) {
      r = golden_section([&](double x) { return evaluate(x, b).worst_condition; }, r_lo, r_hi);
    }
  }
  out.best = evaluate(r, b);
  // never report worse than the best grid point
  const DesignCandidate& grid_best =
      out.table[static_cast<std::size_t>(best_i * b_range.n + best_j)];
  if (grid_best.worst_condition < out.best.worst_condition) out.best = grid_best;
  return out;
}

OptimalLine optimal_line(const RobotParams& params, Interval caster_offset, Interval wheel_radius,
                         InertiaMetric metric, int samples, int grid_points, double heading_step) {
  expect(samples >= 2, "need at least 2 radii");
  expect(wheel_radius.lo > 0.0 && wheel_radius.hi >= wheel_radius.lo, "bad radius interval");
  OptimalLine line;
  const Range radii{wheel_radius.lo, wheel_radius.hi, samples};
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k < samples; ++k) {
    RobotParams at = params;
    at.geometry.wheel_radius = radii.at(k);
    line.samples.push_back(
        design_search(at, caster_offset, std::nullopt, metric, grid_points, heading_step).best);
    least = std::min(least, line.samples.back().worst_condition);
  }
  // the samples on the optimum: the least worst κ, b inside the interval
  const double edge = 1e-3 * (caster_offset.hi - caster_offset.lo);
  std::vector<const DesignCandidate*> on;
  for (const DesignCandidate& c : line.samples) {
    if (c.worst_condition <= least + kLineConditionTolerance &&
        c.caster_offset > caster_offset.lo + edge && c.caster_offset < caster_offset.hi - edge) {
      on.push_back(&c);
    }
  }
  if (on.size() < 2) return line;
  line.radius = Interval{on.front()->wheel_radius, on.back()->wheel_radius};
  double mean = 0.0;
  for (const DesignCandidate* c : on) mean += c->caster_offset / c->wheel_radius;
  mean /= static_cast<double>(on.size());
  for (const DesignCandidate* c : on) {
    if (std::abs(c->caster_offset / c->wheel_radius - mean) > kLineRatioSpread * mean) return line;
  }
  line.ratio = mean;
  return line;
}

bool disc_wheel_threshold(const RobotParams& params) {
  const ModuleInertia m = resolve_module_inertia(params);
  return !params.mass.wheel_spin_inertia && !params.mass.wheel_yaw_inertia &&
         m.drive_rotor_inertia == 0.0 && m.steer_rotor_inertia == 0.0;
}

}  // namespace omnicaster
