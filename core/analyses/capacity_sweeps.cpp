#include "core/analyses/capacity_sweeps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/base/check.hpp"
#include "core/dynamics/wheel_loads.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/math/golden_section.hpp"

namespace omnicaster {

Isotropic isotropic_acceleration(const RobotParams& params, const ModuleVector& steer,
                                 double friction, ForceSet set) {
  expect(friction > 0.0, "friction must be positive");
  const ModuleVector grip = friction * wheel_loads(params, steer);
  const auto problem =
      capacity_problem(params, steer, capacity_limits(params, steer, Twist::Zero(), grip));
  if (!problem) return {0.0, 0.0};
  const auto extent = [&](double theta) {
    return acceleration_extent(*problem, set, TwistRate(std::cos(theta), std::sin(theta), 0.0));
  };
  constexpr int kDirections = 72;
  constexpr double step = 2.0 * std::numbers::pi / kDirections;
  int least = 0;
  double least_value = extent(0.0);
  for (int k = 1; k < kDirections; ++k) {
    const double value = extent(k * step);
    if (value < least_value) least = k, least_value = value;
  }
  const double theta = golden_section(extent, (least - 1) * step, (least + 1) * step, 30);
  const double value = extent(theta);
  if (!(value < least_value)) return {least_value, least * step};
  const double turn = 2.0 * std::numbers::pi;
  return {value, theta < 0.0 ? theta + turn : std::fmod(theta, turn)};
}

std::vector<CapacityPolarSample> capacity_polar_sweep(const RobotParams& params,
                                                      std::span<const int> counts,
                                                      double heading_step, double friction) {
  expect(heading_step > 0.0, "heading step must be positive");
  const int steps = static_cast<int>(std::ceil(2.0 * std::numbers::pi / heading_step - 1e-9));
  std::vector<CapacityPolarSample> out;
  out.reserve(counts.size() * static_cast<std::size_t>(steps));
  for (const int count : counts) {
    const RobotParams robot = with_module_count(params, count);
    for (int k = 0; k < steps; ++k) {
      const double psi = k * heading_step;
      const ModuleVector steer = parallel_steer(robot, psi);
      out.push_back({count, psi,
                     isotropic_acceleration(robot, steer, friction, ForceSet::actuators),
                     isotropic_acceleration(robot, steer, friction, ForceSet::grip),
                     isotropic_acceleration(robot, steer, friction, ForceSet::achievable)});
    }
  }
  return out;
}

AccelerationCandidate worst_acceleration_over_headings(const RobotParams& params, double friction,
                                                       double heading_step) {
  expect(heading_step > 0.0, "heading step must be positive");
  AccelerationCandidate worst{params.geometry.wheel_radius, params.geometry.caster_offset,
                              std::numeric_limits<double>::infinity(), 0.0};
  for (double psi = 0.0; psi < 2.0 * std::numbers::pi - 1e-12; psi += heading_step) {
    const double a =
        isotropic_acceleration(params, parallel_steer(params, psi), friction, ForceSet::achievable)
            .value;
    if (a < worst.worst_acceleration) worst.worst_acceleration = a, worst.worst_heading = psi;
  }
  return worst;
}

AccelerationSearchResult acceleration_design_search(const RobotParams& params,
                                                    Interval caster_offset,
                                                    std::optional<Interval> wheel_radius,
                                                    double friction, int grid_points,
                                                    double heading_step) {
  expect(caster_offset.lo > 0.0 && caster_offset.hi >= caster_offset.lo, "bad offset interval");
  expect(!wheel_radius || (wheel_radius->lo > 0.0 && wheel_radius->hi >= wheel_radius->lo),
         "bad radius interval");
  expect(grid_points >= 3, "need at least 3 grid points");
  const Range b_range{caster_offset.lo, caster_offset.hi, grid_points};
  const Range r_range = wheel_radius ? Range{wheel_radius->lo, wheel_radius->hi, grid_points}
                                     : Range{params.geometry.wheel_radius, 0.0, 1};
  const auto evaluate = [&](double r, double b) {
    return worst_acceleration_over_headings(with_wheel(params, r, b), friction, heading_step);
  };
  AccelerationSearchResult out;
  std::size_t best = 0;
  for (int i = 0; i < r_range.n; ++i) {
    for (int j = 0; j < b_range.n; ++j) {
      out.table.push_back(evaluate(r_range.at(i), b_range.at(j)));
      if (out.table.back().worst_acceleration > out.table[best].worst_acceleration) {
        best = out.table.size() - 1;
      }
    }
  }
  const int best_i = static_cast<int>(best) / b_range.n,
            best_j = static_cast<int>(best) % b_range.n;
  double r = r_range.at(best_i), b = b_range.at(best_j);
  const double b_lo = b_range.at(std::max(best_j - 1, 0));
  const double b_hi = b_range.at(std::min(best_j + 1, b_range.n - 1));
  const double r_lo = r_range.at(std::max(best_i - 1, 0));
  const double r_hi = r_range.at(std::min(best_i + 1, r_range.n - 1));
  // maximise: golden section minimises the negated figure
  for (int round = 0; round < (wheel_radius ? 3 : 1); ++round) {
    b = golden_section([&](double x) { return -evaluate(r, x).worst_acceleration; }, b_lo, b_hi,
                       30);
    if (wheel_radius) {
      r = golden_section([&](double x) { return -evaluate(x, b).worst_acceleration; }, r_lo, r_hi,
                         30);
    }
  }
  out.best = evaluate(r, b);
  if (out.table[best].worst_acceleration > out.best.worst_acceleration) out.best = out.table[best];
  if (wheel_radius) return out;
  // the plateau: from the best b outwards, doubling the step while the figure holds, then
  // bisecting the last step
  const double level = out.best.worst_acceleration * (1.0 - kPlateauTolerance);
  const auto on = [&](double x) { return evaluate(r, x).worst_acceleration >= level; };
  const double width = caster_offset.hi - caster_offset.lo, first_step = 1e-4 * width;
  const auto edge = [&](double sign, double end) {
    double inside = out.best.caster_offset, step = first_step;
    for (;;) {
      const double x = inside + sign * step;
      if (sign * (x - end) >= 0.0) {
        if (on(end)) return end;
        break;
      }
      if (!on(x)) break;
      inside = x, step *= 2.0;
    }
    double outside = std::clamp(inside + sign * step, caster_offset.lo, caster_offset.hi);
    while (std::abs(outside - inside) > 1e-6 * width) {
      const double mid = 0.5 * (inside + outside);
      (on(mid) ? inside : outside) = mid;
    }
    return inside;
  };
  const Interval plateau{edge(-1.0, caster_offset.lo), edge(1.0, caster_offset.hi)};
  if (plateau.hi - plateau.lo > 2.0 * first_step) out.plateau = plateau;
  return out;
}

}  // namespace omnicaster
