#include "app/frames/design_analyses.hpp"
#include "core/base/units.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace omnicaster {

std::shared_ptr<const DesignAnalyses> compute_design_analyses(const RobotParams& params,
                                                              bool figure) {
  auto out = std::make_shared<DesignAnalyses>();
  constexpr double degree = kRadiansPerDegree;

  // Fig 6: the paper's three layouts, and this robot as it is
  const std::array<int, 3> counts{3, 4, 5};
  out->polar_reference = polar_sweep(params, counts, degree);
  for (int k = 0; k < 360; ++k) {
    out->polar_current.push_back(
        {params.geometry.count, k * degree, parallel_condition_numbers(params, k * degree)});
  }

  // Fig 5 around the current wheel, and the design search's optimum inside the same box
  const double r = params.geometry.wheel_radius;
  // a figure's grid finer, so that its shading resolves the valley where κ − 1 changes by decades
  // within a millimetre
  const int nodes = figure ? 200 : 48;
  out->wheel_radius_range = Range{0.4 * r, 2.5 * r, nodes};
  out->caster_offset_range = Range{0.05 * r, 2.0 * r, nodes};
  out->design_grid = design_grid(params, out->wheel_radius_range, out->caster_offset_range, 0.0);
  const Interval offsets{out->caster_offset_range.lo, out->caster_offset_range.hi};
  const Interval radii{out->wheel_radius_range.lo, out->wheel_radius_range.hi};
  constexpr int kGrid = 11;
  out->best_for_radius =
      design_search(params, offsets, std::nullopt, InertiaMetric::paper, kGrid, 2.0 * degree).best;
  const OptimalLine line =
      optimal_line(params, offsets, radii, InertiaMetric::paper, 7, kGrid, 2.0 * degree);
  out->optimal_ratio = line.ratio;
  if (line.radius) {
    for (const DesignCandidate& c : line.samples) {
      if (c.wheel_radius >= line.radius->lo && c.wheel_radius <= line.radius->hi) {
        out->optimal_curve.push_back(c);
      }
    }
  } else {
    out->optimal_curve.push_back(
        design_search(params, offsets, radii, InertiaMetric::paper, kGrid, 2.0 * degree).best);
  }
  if (!figure) return out;

  // Fig 5's contours at κ − 1 = 10^k and 3 × 10^k, from 1e-5 to 30
  std::vector<double> kappas;
  for (int k = -5; k <= 1; ++k) {
    for (const double m : {1.0, 3.0}) kappas.push_back(1.0 + m * std::pow(10.0, k));
  }
  out->contours = design_contours(params, out->wheel_radius_range, offsets, kappas,
                                  InertiaMetric::paper, 0.0, 120);
  // the same robot on ideal joints, beside a robot whose rotors weigh on its joints
  const ModuleInertia m = resolve_module_inertia(params);
  if (m.drive_rotor_inertia > 0.0 || m.steer_rotor_inertia > 0.0) {
    RobotParams ideal = params;
    ideal.motors.enabled = false;
    out->ideal_optimal_ratio =
        optimal_line(ideal, offsets, radii, InertiaMetric::paper, 7, kGrid, 2.0 * degree).ratio;
    out->polar_reference_ideal = polar_sweep(ideal, counts, degree);
  }
  return out;
}

}  // namespace omnicaster
