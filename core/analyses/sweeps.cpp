#include "core/analyses/sweeps.hpp"

#include <cmath>
#include <numbers>

#include "core/base/check.hpp"
#include "core/kinematics/platform_kinematics.hpp"

namespace omnicaster {

double ConditionNumbers::inertia(InertiaMetric metric) const {
  return select_metric(metric, inertia_paper, inertia_locked, inertia_free);
}

ConditionNumbers condition_numbers(const TaskSpaceAnalysis& analysis) {
  return {analysis.inertia_paper.condition, analysis.inertia_locked.condition,
          analysis.inertia_free.condition, analysis.maneuverability.condition};
}

ConditionNumbers parallel_condition_numbers(const RobotParams& params, double common_heading) {
  return condition_numbers(analyze_task_space(params, parallel_steer(params, common_heading)));
}

std::vector<PolarSample> polar_sweep(const RobotParams& params, std::span<const int> counts,
                                     double heading_step) {
  expect(heading_step > 0.0, "heading step must be positive");
  const int steps = static_cast<int>(std::ceil(2.0 * std::numbers::pi / heading_step - 1e-9));
  std::vector<PolarSample> out;
  out.reserve(counts.size() * static_cast<std::size_t>(steps));
  for (const int count : counts) {
    const RobotParams robot = with_module_count(params, count);
    for (int k = 0; k < steps; ++k) {
      const double psi = k * heading_step;
      out.push_back({count, psi, parallel_condition_numbers(robot, psi)});
    }
  }
  return out;
}

RobotParams with_wheel(const RobotParams& params, double wheel_radius, double caster_offset) {
  RobotParams out = params;
  out.geometry.wheel_radius = wheel_radius;
  out.geometry.caster_offset = caster_offset;
  return out;
}

std::vector<DesignSample> design_grid(const RobotParams& params, const Range& wheel_radius,
                                      const Range& caster_offset, double common_heading) {
  expect(wheel_radius.n >= 1 && caster_offset.n >= 1, "ranges need at least one point");
  std::vector<DesignSample> out;
  out.reserve(static_cast<std::size_t>(wheel_radius.n) * static_cast<std::size_t>(caster_offset.n));
  for (int i = 0; i < wheel_radius.n; ++i) {
    for (int j = 0; j < caster_offset.n; ++j) {
      const double r = wheel_radius.at(i), b = caster_offset.at(j);
      out.push_back({r, b, parallel_condition_numbers(with_wheel(params, r, b), common_heading)});
    }
  }
  return out;
}

}  // namespace omnicaster
