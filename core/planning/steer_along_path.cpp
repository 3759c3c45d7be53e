#include "core/planning/steer_along_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/check.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/model/module_geometry.hpp"

namespace omnicaster {

namespace {

double smallest_offset(const RobotParams& params) {
  double b = std::numeric_limits<double>::infinity();
  for (int i = 0; i < params.geometry.count; ++i)
    b = std::min(b, module_geometry(params, i).caster_offset);
  return b;
}

// dφ/ds at φ for the path's tangent x′
ModuleVector steer_slope(const RobotParams& params, const ModuleVector& steer,
                         const Twist& tangent) {
  const JointVector rates = inverse_kinematics(params, steer, tangent);
  ModuleVector out(steer.size());
  for (int i = 0; i < steer.size(); ++i) out[i] = rates[steer_index(i)];
  return out;
}

template <class Tangent>
ModuleVector integrate(const RobotParams& params, ModuleVector steer, double from, double to,
                       const Tangent& tangent_at) {
  const double h_max = 0.2 * smallest_offset(params);
  const int steps = std::max(1, static_cast<int>(std::ceil((to - from) / h_max)));
  const double h = (to - from) / steps;
  for (int k = 0; k < steps; ++k) {
    const double s = from + k * h;
    const Twist t0 = tangent_at(s), t1 = tangent_at(s + 0.5 * h), t2 = tangent_at(s + h);
    const ModuleVector k1 = steer_slope(params, steer, t0);
    const ModuleVector k2 = steer_slope(params, steer + 0.5 * h * k1, t1);
    const ModuleVector k3 = steer_slope(params, steer + 0.5 * h * k2, t1);
    const ModuleVector k4 = steer_slope(params, steer + h * k3, t2);
    steer += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return steer;
}

}  // namespace

std::vector<ModuleVector> steer_along_path(const RobotParams& params, const PosePath& path,
                                           const std::vector<double>& grid,
                                           const ModuleVector& start) {
  expect(start.size() == params.geometry.count && !grid.empty(), "one angle per module, a grid");
  std::vector<ModuleVector> out;
  out.reserve(grid.size());
  out.push_back(start);
  const auto tangent_at = [&](double s) { return path.point(s).tangent; };
  for (std::size_t k = 1; k < grid.size(); ++k) {
    out.push_back(integrate(params, out.back(), grid[k - 1], grid[k], tangent_at));
  }
  return out;
}

ModuleVector trailing_steer(const RobotParams& params, const Twist& direction,
                            const ModuleVector& guess) {
  expect(guess.size() == params.geometry.count, "one angle per module");
  const double norm = direction.head<2>().norm() + std::abs(direction[2]);
  if (!(norm > 0.0)) return guess;
  const Twist unit = direction / norm;
  double span = 0.0;
  for (int i = 0; i < params.geometry.count; ++i) {
    span = std::max(span, module_geometry(params, i).caster_offset);
  }
  ModuleVector steer = integrate(params, guess, 0.0, 50.0 * span, [&](double) { return unit; });
  // then Newton on each caster's own rate (it depends on its own angle alone) from near its root
  for (int i = 0; i < params.geometry.count; ++i) {
    const auto rate = [&](double angle) {
      ModuleVector at = steer;
      at[i] = angle;
      return steer_slope(params, at, unit)[i];
    };
    double angle = steer[i];
    for (int k = 0; k < 20; ++k) {
      const double f = rate(angle), h = 1e-7;
      const double slope = (rate(angle + h) - rate(angle - h)) / (2.0 * h);
      if (!(slope < 0.0)) break;  // not at a stable (trailing) root: keep the integration's angle
      const double step = f / slope;
      angle -= std::clamp(step, -0.1, 0.1);
      if (std::abs(step) < 1e-14) break;
    }
    if (std::abs(rate(angle)) <= std::abs(rate(steer[i]))) steer[i] = angle;
  }
  return steer;
}

}  // namespace omnicaster
