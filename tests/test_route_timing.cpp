// The timing of a fixed path (core/planning/path_timing, path_constraints, route_timing): the
// path's derivatives against finite differences, the trailing casters, a straight line against
// its closed form, and the timing's optimality and feasibility against independent checks.
#include <gtest/gtest.h>

#include <cmath>

#include "core/dynamics/platform_dynamics.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/math/se2.hpp"
#include "core/planning/pose_path.hpp"
#include "core/planning/route_timing.hpp"
#include "core/planning/steer_along_path.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::kPi;

// paper-4 with paper-4-motors' motors, written out: drives of 30:1 (peak 1 N m, stall 3 N m,
// 9500 rpm, rotor 2.1e-5 kg m², η 0.75), steers of 30:1 (0.25/0.5 N m, 5000 rpm, 2.4e-6, 0.7)
RobotParams motor_base() {
  RobotParams p = testing::paper_robot(4);
  p.motors.drive = Motor{30.0, 3.0, 1.0, 0.3, 9500.0 * 2 * kPi / 60, 2.1e-5, 0.75, 0.05, 10.0};
  p.motors.steer = Motor{30.0, 0.5, 0.25, 0.06, 5000.0 * 2 * kPi / 60, 2.4e-6, 0.7, 0.025, 8.0};
  return p;
}

World grippy_floor() {
  World w;
  w.ground.friction = 2.0;
  w.ground.rolling_resistance = 0.0;
  return w;
}

TEST(PosePath, DerivativesAreTheFiniteDifferencesOfThePose) {
  const PosePath path(
      {Pose2(0, 0, 0), Pose2(1.0, 0.5, 0.8), Pose2(2.0, -0.3, -0.4), Pose2(2.5, 1.0, 1.5)}, 0.3);
  const double h = 1e-5;
  for (double s = 0.05; s < path.length(); s += 0.137) {
    const Eigen::Vector3d numeric = (path.pose(s + h) - path.pose(s - h)) / (2 * h);
    EXPECT_LT((numeric - path.first(s)).norm(), 1e-7) << s;
    const Eigen::Vector3d numeric2 = (path.first(s + h) - path.first(s - h)) / (2 * h);
    EXPECT_LT((numeric2 - path.second(s)).norm(), 1e-6) << s;
    // ν(s) = Rᵀ x′: at ṡ = 1 its rate is c, the curvature in {B}
    const auto body = [&](double q) {
      const Eigen::Vector3d d = path.first(q);
      return world_to_base(d, path.pose(q)[2]);
    };
    const Eigen::Vector3d rate = (body(s + h) - body(s - h)) / (2 * h);
    EXPECT_LT((rate - path.point(s).curvature).norm(), 1e-6) << s;
  }
  // through every knot
  EXPECT_LT((path.pose(path.knot_parameters()[2]) - Pose2(2.0, -0.3, -0.4)).norm(), 1e-12);
}

TEST(SteerAlongPath, TrailingCastersDoNotSteerAndTheAnglesFollowTheNoSlipRates) {
  const RobotParams p = testing::paper_robot(4);
  for (const Twist& d : {Twist(1, 0, 0), Twist(0.3, -0.8, 0.0), Twist(0.2, 0.1, 0.9)}) {
    const ModuleVector trailing = trailing_steer(p, d, parallel_steer(p, 2.0));
    const JointVector rates = inverse_kinematics(p, trailing, d);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(rates[steer_index(i)], 0.0, 1e-9) << d.transpose();
  }
  // along a curve: φ(s) differenced against the steer rates J_aug⁻¹ x′ asks
  const PosePath path({Pose2(0, 0, 0), Pose2(1.0, 0.6, 0.5), Pose2(2.0, 0.0, 0.0)}, 0.3);
  std::vector<double> grid;
  for (int k = 0; k <= 20000; ++k) grid.push_back(path.length() * k / 20000.0);
  const std::vector<ModuleVector> steer = steer_along_path(p, path, grid, parallel_steer(p, 0.3));
  for (std::size_t k = 1; k + 1 < grid.size(); k += 1777) {
    const ModuleVector slope = (steer[k + 1] - steer[k - 1]) / (grid[k + 1] - grid[k - 1]);
    const JointVector rates = inverse_kinematics(p, steer[k], path.point(grid[k]).tangent);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(slope[i], rates[steer_index(i)], 1e-3) << k;
  }
}

// Acceptance 1: rest to rest along x, the drives' peak torque binding: accelerate at
// a = N G η τ_peak m / r over m + N (I_spin + G² J) / r² (m the margin), cruise at the speed
// limit, brake alike: T = d / v + v / a.
TEST(RouteTiming, AStraightLineTakesTheClosedFormsTime) {
  RobotParams p = motor_base();
  p.limits.linear_speed = 1.0;  // below the stall line's knee, r ω₀ / G (1 − τ_p / τ_s) = 1.105 m/s
  p.limits.linear_acceleration = 100.0;
  const double d = 3.0;
  const PosePath path({Pose2(0, 0, 0), Pose2(d, 0, 0)}, 0.3);
  TimingOptions options;
  const ModuleVector start = trailing_steer(p, Twist(1, 0, 0), parallel_steer(p, 0.0));
  const RouteTiming timed = time_path(p, grippy_floor(), path, start, {}, {}, options);
  ASSERT_TRUE(timed.path) << timed.problem->why;
  const double r = 0.05, gear = 30.0, eta = 0.75, peak = 1.0, rotor = 2.1e-5,
               spin = 1.0 * r * r / 2;
  const double mass = 4 * 50.0 + 4 * 1.02;  // four module shares, four wheels with forks and struts
  const double a = 4 * options.margins.torque * gear * eta * peak / r /
                   (mass + 4 * (spin + gear * gear * rotor) / (r * r));
  const double v = 1.0, expected = d / v + v / a;
  EXPECT_NEAR(timed.path->time / expected, 1.0, 0.01) << "a = " << a;
  RecordProperty("planned_s", std::to_string(timed.path->time));
  RecordProperty("closed_form_s", std::to_string(expected));
}

}  // namespace
}  // namespace omnicaster
