// The timing of a fixed path (core/planning/path_timing, path_constraints, route_timing): the
// path's derivatives against finite differences, the trailing casters, a straight line against
// its closed form, and the timing's optimality and feasibility against independent checks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glpk.h>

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

// The two-variable LP against Fourier–Motzkin's elimination written out here: every pair of rows
// that bound u from either side gives a bound on w; random rows, feasible and not.
TEST(PathTiming, TheFeasibleRangeOfWIsEveryPairsBound) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0), offset(-0.2, 3.0);
  int empty = 0, bounded = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    PointRows rows;
    const int count = 2 + trial % 40;
    for (int k = 0; k < count; ++k)
      rows.push_back({coefficient(rng), coefficient(rng), offset(rng), k});
    rows.push_back({0.0, 1.0, 5.0, -1});  // w ≤ 5, as a speed limit would
    double lo = 0.0, hi = 5.0;
    for (const TimingRow& p : rows) {
      if (p.a == 0.0) continue;
      for (const TimingRow& n : rows) {
        if (!(p.a > 0.0 && n.a < 0.0)) continue;
        const double beta = p.b / p.a - n.b / n.a, gamma = p.c / p.a - n.c / n.a;
        if (beta > 0.0) hi = std::min(hi, gamma / beta);
        if (beta < 0.0) lo = std::max(lo, gamma / beta);
        if (beta == 0.0 && gamma < 0.0) hi = -1.0;
      }
    }
    const std::optional<SpeedSquaredRange> range = feasible_w(rows);
    if (lo > hi + 1e-9) {
      EXPECT_FALSE(range) << trial;
      ++empty;
      continue;
    }
    ASSERT_TRUE(range) << trial;
    EXPECT_NEAR(range->lo, lo, 1e-9 * (1.0 + lo)) << trial;
    EXPECT_NEAR(range->hi, hi, 1e-9 * (1.0 + hi)) << trial;
    ++bounded;
  }
  EXPECT_GT(empty, 100);
  EXPECT_GT(bounded, 100);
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

// An S-bend with a turn of the base on it, the [limits] raised so that the motors, the grip and
// the steer rates have their say, on a floor of μ 0.6 with rolling resistance: the casters swing.
struct Bend {
  RobotParams params = motor_base();
  World world;
  PosePath path{
      {Pose2(0, 0, 0), Pose2(1.2, 0.4, 0.6), Pose2(2.2, -0.3, -0.5), Pose2(3.0, 0.2, 1.2)}, 0.3};
  ModuleVector start;
  TimingOptions options;
  Bend() {
    params.limits.linear_acceleration = 3.0;
    params.limits.linear_speed = 1.5;
    world.ground.friction = 0.6;
    world.ground.rolling_resistance = 0.01;
    options.rolling_resistance = 0.01;
    start = trailing_steer(params, path.point(0.0).tangent, parallel_steer(params, 0.0));
  }
};

// The timing of the same rows on the same grid by GLPK: maximise Σ w_i subject to every row at
// every point, on (u_i, w_i) and, of the next point, on (u_i, w_{i+1}), and
// w_{i+1} = w_i + 2 Δ_i u_i (the largest profile is the time-optimal one, and a linear program
// finds it without the passes' order).
std::vector<double> glpk_profile(const std::vector<double>& s, const std::vector<PointRows>& rows) {
  const int m = static_cast<int>(s.size()) - 1;
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  // columns: w_0 … w_m, then u_0 … u_m (u_m is the last point's own, free)
  glp_add_cols(lp, 2 * (m + 1));
  for (int i = 0; i <= m; ++i) {
    glp_set_col_bnds(lp, 1 + i, i == 0 || i == m ? GLP_FX : GLP_LO, 0.0, 0.0);
    glp_set_obj_coef(lp, 1 + i, 1.0);
    glp_set_col_bnds(lp, 2 + m + i, GLP_FR, 0.0, 0.0);
  }
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  const auto entry = [&](int row, int col, double value) {
    ia.push_back(row);
    ja.push_back(col);
    ar.push_back(value);
  };
  for (int i = 0; i <= m; ++i) {
    const auto I = static_cast<std::size_t>(i);
    for (const TimingRow& r : rows[I]) {
      const int row = glp_add_rows(lp, 1);
      glp_set_row_bnds(lp, row, GLP_UP, 0.0, r.c);
      if (r.a != 0.0) entry(row, 2 + m + i, r.a);
      if (r.b != 0.0) entry(row, 1 + i, r.b);
    }
    if (i < m) {  // the next point's rows on (u_i, w_{i+1}): both ends of the interval hold
      for (const TimingRow& r : rows[I + 1]) {
        const int row = glp_add_rows(lp, 1);
        glp_set_row_bnds(lp, row, GLP_UP, 0.0, r.c);
        if (r.a != 0.0) entry(row, 2 + m + i, r.a);
        if (r.b != 0.0) entry(row, 2 + i, r.b);
      }
    }
    if (i < m) {  // w_{i+1} − w_i − 2 Δ u_i = 0
      const int row = glp_add_rows(lp, 1);
      glp_set_row_bnds(lp, row, GLP_FX, 0.0, 0.0);
      entry(row, 2 + i, 1.0);
      entry(row, 1 + i, -1.0);
      entry(row, 2 + m + i, -2.0 * (s[I + 1] - s[I]));
    }
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_ON;
  std::vector<double> w;
  if (glp_simplex(lp, &parm) == 0 && glp_get_status(lp) == GLP_OPT) {
    for (int i = 0; i <= m; ++i) w.push_back(std::max(0.0, glp_get_col_prim(lp, 1 + i)));
  }
  glp_delete_prob(lp);
  return w;
}

double profile_time(const std::vector<double>& s, const std::vector<double>& w) {
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    t += 2.0 * (s[i + 1] - s[i]) / (std::sqrt(w[i]) + std::sqrt(w[i + 1]));
  }
  return t;
}

// Acceptance 2: GLPK, on the plan's own grid and rows, is no faster than the plan by 1%.
TEST(RouteTiming, NoLinearProgramOnTheSameGridIsFaster) {
  const Bend bend;
  const RouteTiming timed =
      time_path(bend.params, bend.world, bend.path, bend.start, {}, {}, bend.options);
  ASSERT_TRUE(timed.path) << timed.problem->why;
  std::vector<double> s;
  std::vector<PointRows> rows;
  for (const TimedPoint& p : timed.path->points) {
    s.push_back(p.s);
    PlanGround ground;
    ground.friction = ModuleVector::Constant(4, bend.world.ground.friction);
    ground.rolling_resistance = bend.options.rolling_resistance;
    const std::optional<PointModel> model = point_model(bend.params, p.point, ground);
    ASSERT_TRUE(model);
    rows.push_back(point_rows(bend.params, *model, ground, bend.options.margins, p.stall_tangent,
                              p.max_speed));
  }
  const std::vector<double> w = glpk_profile(s, rows);
  ASSERT_EQ(w.size(), s.size()) << "GLPK found no optimum";
  const double lp_time = profile_time(s, w);
  EXPECT_GE(lp_time, timed.path->time * 0.99);
  EXPECT_LE(lp_time, timed.path->time * 1.01);  // and the plan is no slower than the LP
  RecordProperty("plan_s", std::to_string(timed.path->time));
  RecordProperty("glpk_s", std::to_string(lp_time));
  RecordProperty("grid_points", std::to_string(s.size()));
}

// Acceptance 3: resampled ten times more finely than its grid, every torque within its envelope
// (+1%), every rate within its limit, every wheel within its grip; and the joint rates the
// plan reports are the no-slip rates of its twist at its steer angles.
TEST(RouteTiming, EveryLimitHoldsBetweenTheGridPoints) {
  const Bend bend;
  const RouteTiming timed =
      time_path(bend.params, bend.world, bend.path, bend.start, {}, {}, bend.options);
  ASSERT_TRUE(timed.path) << timed.problem->why;
  const TimingCheck check = check_timing(bend.params, bend.world, bend.path, *timed.path,
                                         bend.options.rolling_resistance, 10);
  EXPECT_LE(check.torque, 0.01);
  EXPECT_LE(check.rate, 0.001);
  EXPECT_LE(check.grip, 0.0);
  EXPECT_LE(check.speed, 0.001);
  EXPECT_LE(check.acceleration, 0.01);
  double steer_peak = 0.0;
  for (const TimedPoint& p : timed.path->points) {
    const JointVector rates = inverse_kinematics(bend.params, p.point.steer, p.values.twist);
    EXPECT_LT((rates - p.values.joint_rates).norm(), 1e-9);
    for (int i = 0; i < 4; ++i) steer_peak = std::max(steer_peak, std::abs(rates[steer_index(i)]));
  }
  EXPECT_GT(steer_peak, 1.0) << "the casters steer on the bend";
  RecordProperty("time_s", std::to_string(timed.path->time));
  RecordProperty("torque_excess", std::to_string(check.torque));
  RecordProperty("grip_excess", std::to_string(check.grip));
  RecordProperty("steer_rate_peak", std::to_string(steer_peak));
}

}  // namespace
}  // namespace omnicaster
