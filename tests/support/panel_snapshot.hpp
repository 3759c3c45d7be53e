// A realistic snapshot for the panel tests: the paper robot driving along ψ = 30°, its design
// analyses on a small grid, its wheels and four seconds of time series.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "core/analyses/design_search.hpp"
#include "core/analyses/ellipses.hpp"
#include "core/analyses/sweeps.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "tests/support/robots_for_tests.hpp"
#include "ui/snapshot.hpp"

namespace omnicaster::testing {

// --- a realistic snapshot: the paper robot driving along ψ = 30°
// ----------------------------------

inline std::shared_ptr<const DesignAnalyses> paper_design(const RobotParams& params, double heading,
                                                          int grid_r, int grid_b,
                                                          double polar_step) {
  auto d = std::make_shared<DesignAnalyses>();
  const int counts[] = {3, 4, 5};
  d->polar_reference = polar_sweep(params, counts, polar_step);
  const int own[] = {params.geometry.count};
  d->polar_current = polar_sweep(params, own, polar_step);
  d->wheel_radius_range = {0.02, 0.10, grid_r};
  d->caster_offset_range = {0.004, 0.08, grid_b};
  d->design_grid = design_grid(params, d->wheel_radius_range, d->caster_offset_range, heading);
  d->best_for_radius =
      design_search(params, {0.004, 0.08}, std::nullopt, InertiaMetric::paper, 11, deg(5)).best;
  d->optimal_ratio = 1.0 / std::sqrt(6.0);  // disc wheels (core/README.md, Analyses)
  for (const double r : {0.02, 0.10}) d->optimal_curve.push_back({r, r / std::sqrt(6.0), 1.0, 0.0});
  return d;
}

inline Snapshot paper_snapshot(int grid_r = 9, int grid_b = 9, double polar_step = deg(3),
                               int count = 4) {
  Snapshot s;
  s.params = testing::paper_robot(count);
  const double psi = deg(30);
  s.design = paper_design(s.params, psi, grid_r, grid_b, polar_step);
  s.time = 12.345;
  s.real_time_factor = 1.0;
  s.frame_rate = 30.0;
  s.caption = "Driving along ψ = 30°: the inertia ellipse is nearly a circle";
  s.status_note = "headless (OSMesa)";
  s.common_heading = psi;

  // parallel wheels, twist along ψ
  const ModuleVector steer = parallel_steer(s.params, psi);
  s.reference_twist = Twist(0.5 * std::cos(psi), 0.5 * std::sin(psi), 0.0);
  s.twist = s.reference_twist + Twist(0.002, -0.001, 0.003);
  s.pose = Pose2(1.2, 0.7, deg(10));
  s.reference_pose = s.pose + Pose2(0.003, -0.002, deg(0.2));
  s.odometry_pose = s.pose + Pose2(0.001, 0.0005, 0.0);
  s.odometry_residual = 0.0012;
  const JointVector rates = inverse_kinematics(s.params, steer, s.reference_twist);
  for (int i = 0; i < s.params.geometry.count; ++i) {
    WheelSnapshot w;
    w.beta = s.params.geometry.beta[static_cast<std::size_t>(i)];
    w.steer = steer[i];
    w.steer_rate_cmd = rates[steer_index(i)];
    w.steer_rate = w.steer_rate_cmd + 0.01 * (i - 1.5);
    w.drive_rate_cmd = rates[drive_index(i)];
    w.drive_rate = w.drive_rate_cmd * 1.002;
    w.steer_torque = 0.4 * (i - 1.5);
    w.drive_torque = 1.1 + 0.1 * i;
    w.normal_force = 51.0 * 9.81 + 3.0 * i;
    w.friction_force = 2.0;
    w.slip = 0.0004 * (i + 1);
    s.wheels.push_back(w);
  }
  s.analysis = analyze_task_space(s.params, steer);

  // four seconds at 50 Hz: an acceleration to the cruise twist with a little tracking error
  for (int k = 0; k < 200; ++k) {
    const double t = s.time - 4.0 + 0.02 * k;
    const double ramp = std::min(1.0, 0.02 * k / 1.5);
    s.series.t.push_back(t);
    for (int c = 0; c < 3; ++c) {
      const double ref = ramp * s.reference_twist[c];
      s.series.reference[static_cast<std::size_t>(c)].push_back(ref);
      s.series.twist[static_cast<std::size_t>(c)].push_back(ref + 0.01 * std::sin(3.0 * t + c));
    }
  }
  const int n = s.params.geometry.count;
  s.series.steer_rate.resize(static_cast<std::size_t>(n));
  s.series.drive_rate.resize(static_cast<std::size_t>(n));
  s.series.steer_torque.resize(static_cast<std::size_t>(n));
  s.series.drive_torque.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto m = static_cast<std::size_t>(i);
    for (std::size_t k = 0; k < s.series.t.size(); ++k) {
      const double ramp = std::min(1.0, 0.02 * static_cast<double>(k) / 1.5);
      const double t = s.series.t[k];
      s.series.steer_rate[m].push_back(0.2 * std::sin(2.0 * t + i) * (1.0 - ramp));
      s.series.drive_rate[m].push_back(ramp * rates[drive_index(i)]);
      s.series.steer_torque[m].push_back(0.5 * std::cos(2.0 * t + i));
      s.series.drive_torque[m].push_back(2.0 * (1.0 - ramp) + 0.2 * i);
    }
  }
  return s;
}

inline PanelVisibility all_panels() {
  PanelVisibility v;
  v.wheels = v.ellipses = v.polar = v.design = v.controller = v.timeseries = v.status = true;
  return v;
}

}  // namespace omnicaster::testing
