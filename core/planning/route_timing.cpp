#include "core/planning/route_timing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Geometry>

#include "core/base/check.hpp"
#include "core/dynamics/motors.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "core/math/se2.hpp"
#include "core/model/module_geometry.hpp"
#include "core/planning/steer_along_path.hpp"

namespace omnicaster {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The floor under each wheel at a pose and steer angles.
PlanGround ground_at(const RobotParams& params, const World& world, const Pose2& pose,
                     const ModuleVector& steer, double rolling_resistance) {
  PlanGround g;
  g.rolling_resistance = rolling_resistance;
  g.friction.resize(params.geometry.count);
  const Eigen::Rotation2Dd rotation(pose[2]);
  for (int i = 0; i < params.geometry.count; ++i) {
    const Eigen::Vector2d contact = contact_point(module_geometry(params, i), steer[i]);
    g.friction[i] = friction_at(world, pose.head<2>() + rotation * contact);
  }
  return g;
}

// The most grid points a piece gets (a long piece is timed on a coarser grid, not for ever).
constexpr std::size_t kMaxGridPoints = 20000;

// The grid: every knot, and points between at most `step` apart (coarser on a long piece).
std::vector<double> uniform_grid(const PosePath& path, double step) {
  step = std::max(step, path.length() / (kMaxGridPoints / 4));
  std::vector<double> grid{0.0};
  const std::vector<double>& knots = path.knot_parameters();
  for (std::size_t k = 1; k < knots.size(); ++k) {
    const double span = knots[k] - knots[k - 1];
    const int pieces = std::max(1, static_cast<int>(std::ceil(span / step)));
    for (int j = 1; j <= pieces; ++j) grid.push_back(knots[k - 1] + span * j / pieces);
  }
  return grid;
}

// The largest w the speed and rate rows alone allow (the stall lines' first tangent point).
double speed_curve(const RobotParams& params, const PointModel& model) {
  double w = kInfinity;
  const double linear = model.tangent.head<2>().squaredNorm(),
               angular = model.tangent[2] * model.tangent[2];
  if (linear > 0.0)
    w = std::min(w, params.limits.linear_speed * params.limits.linear_speed / linear);
  if (angular > 0.0)
    w = std::min(w, params.limits.angular_speed * params.limits.angular_speed / angular);
  for (int j = 0; j < model.rate.size(); ++j) {
    const double a = model.rate[j] * model.rate[j];
    if (a > 0.0) w = std::min(w, joint_rate_limit(params, j) * joint_rate_limit(params, j) / a);
  }
  return std::isfinite(w) ? w : 1.0;
}

std::string limit_text(const RobotParams& params, std::int32_t code) {
  const int index = limit_index(code);
  std::ostringstream s;
  switch (limit_kind(code)) {
    case PlanLimit::motor_torque:
      s << "the torque of module " << index / 2 << "'s " << (index % 2 ? "steer" : "drive");
      if (joint_motor(params, index) == nullptr) s << " ([limits])";
      break;
    case PlanLimit::grip:
      s << "the grip of wheel " << index;
      break;
    case PlanLimit::wheel_lift:
      s << "wheel " << index << " lifting";
      break;
    case PlanLimit::joint_rate:
      s << "the rate of joint " << index;
      break;
    default:
      s << kPlanLimits.name(limit_kind(code));
  }
  return s.str();
}

}  // namespace

// The timing on `grid`, made finer first where the casters swing.
static RouteTiming time_on_grid(const RobotParams& params, const World& world, const PosePath& path,
                                const ModuleVector& start_steer,
                                const std::vector<double>& speed_limits_s,
                                const std::vector<double>& speed_limits,
                                const TimingOptions& options, std::vector<double> grid) {
  std::vector<ModuleVector> steer = steer_along_path(params, path, grid, start_steer);
  // finer where the casters swing: no angle moves more than steer_step between two points
  for (int round = 0; round < 10; ++round) {
    std::vector<double> finer{grid.front()};
    for (std::size_t k = 1; k < grid.size(); ++k) {
      const double change = (steer[k] - steer[k - 1]).cwiseAbs().maxCoeff();
      const int pieces = std::min(64, static_cast<int>(std::ceil(change / options.steer_step)));
      for (int j = 1; j < pieces; ++j)
        finer.push_back(grid[k - 1] + (grid[k] - grid[k - 1]) * j / pieces);
      finer.push_back(grid[k]);
    }
    if (finer.size() == grid.size() || finer.size() > kMaxGridPoints) break;
    grid = std::move(finer);
    steer = steer_along_path(params, path, grid, start_steer);
  }
  const std::size_t m = grid.size();
  std::vector<PathPoint> points(m);
  std::vector<PointModel> models;
  std::vector<PlanGround> grounds;
  std::vector<double> max_speed(m, kInfinity), tangent_w(m);
  models.reserve(m);
  grounds.reserve(m);
  for (std::size_t k = 0; k < m; ++k) {
    points[k] = path.point(grid[k]);
    points[k].steer = steer[k];
    grounds.push_back(
        ground_at(params, world, points[k].pose, steer[k], options.rolling_resistance));
    std::optional<PointModel> model = point_model(params, points[k], grounds.back(), options.model);
    if (!model) {
      return {std::nullopt, TimingProblem{grid[k], points[k].pose,
                                          "every wheel's contact at one place: the base cannot "
                                          "be driven there"}};
    }
    models.push_back(std::move(*model));
    tangent_w[k] = speed_curve(params, models.back());
    for (std::size_t j = 0; j < speed_limits_s.size(); ++j) {
      if (std::abs(speed_limits_s[j] - grid[k]) <= 1e-9 * std::max(1.0, path.length()))
        max_speed[k] = std::min(max_speed[k], speed_limits[j]);
    }
  }
  std::vector<PointRows> rows(m);
  std::vector<double> used_tangent;
  TimingResult result;
  for (int pass = 0; pass < std::max(1, options.passes); ++pass) {
    for (std::size_t k = 0; k < m; ++k) {
      rows[k] = point_rows(params, models[k], grounds[k], options.margins, tangent_w[k],
                           max_speed[k], options.model);
    }
    result = time_optimal_timing(grid, rows);
    if (!result.timing) break;
    used_tangent = tangent_w;
    for (std::size_t k = 0; k < m; ++k) {
      tangent_w[k] = std::max(result.timing->w[k], 1e-4 * speed_curve(params, models[k]));
    }
  }
  if (!result.timing) {
    // the rows that fail at rest: what the base cannot hold there at all
    const auto k = static_cast<std::size_t>(result.failure->point);
    std::int32_t worst = -1;
    double least = 0.0;
    for (const TimingRow& row : rows[k]) {
      if (row.c < least) {
        least = row.c;
        worst = row.limit;
      }
    }
    const std::string why =
        worst >= 0 ? limit_text(params, worst) + " cannot hold the base there even at rest"
                   : "no timing keeps every limit there";
    return {std::nullopt, TimingProblem{grid[k], points[k].pose, why}};
  }
  TimedPath out;
  out.points.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    TimedPoint& p = out.points[k];
    p.s = grid[k];
    p.t = result.timing->time[k];
    p.w = result.timing->w[k];
    p.u = result.timing->u[std::min(k, m - 2)];
    p.point = points[k];
    p.values = point_values(models[k], grounds[k], p.u, p.w);
    p.values_before =
        k == 0 ? p.values : point_values(models[k], grounds[k], result.timing->u[k - 1], p.w);
    p.binding = result.timing->binding[k];
    p.stall_tangent = used_tangent[k];
    p.max_speed = max_speed[k];
    const std::optional<SpeedSquaredRange> room = feasible_w(rows[k]);
    p.limit_w = room ? room->hi : 0.0;
  }
  out.time = result.timing->time.back();
  return {std::move(out), std::nullopt};
}

// The excess of each limit at `factor` points of the interval from `a` to `next_s` (u constant,
// w linear in s, φ integrated from a's), folded into `c`.
static void check_interval(const RobotParams& params, const World& world, const PosePath& path,
                           const TimedPoint& a, double next_s, double rolling_resistance,
                           int factor, TimingCheck& c) {
  const auto check_at = [&](const PathPoint& point, double u, double w) {
    const PlanGround ground = ground_at(params, world, point.pose, point.steer, rolling_resistance);
    const std::optional<PointModel> model = point_model(params, point, ground);
    if (!model) {
      c.grip = kInfinity;
      return;
    }
    c = worst(c, point_excess(params, point_values(*model, ground, u, w)));
  };
  const double span = next_s - a.s;
  ModuleVector steer = a.point.steer;
  double s_last = a.s;
  for (int j = 0; j < factor; ++j) {
    const double s = a.s + span * j / factor;
    if (j > 0) steer = steer_along_path(params, path, {s_last, s}, steer).back();
    s_last = s;
    PathPoint point = path.point(s);
    point.steer = steer;
    check_at(point, a.u, std::max(0.0, a.w + 2.0 * a.u * (s - a.s)));
  }
}

TimingCheck point_excess(const RobotParams& params, const PointValues& v) {
  const Limits& limits = params.limits;
  TimingCheck c;
  for (int j = 0; j < v.joint_rates.size(); ++j) {
    const double rate = v.joint_rates[j], torque = v.joint_torques[j];
    c.rate = std::max(c.rate, std::abs(rate) / joint_rate_limit(params, j) - 1.0);
    const TorqueBounds bounds = joint_torque_bounds(params, j, rate);
    const double cap = j % 2 == 1 ? limits.steer_torque : limits.drive_torque;
    const double upper = std::min(bounds.upper, cap), lower = std::max(bounds.lower, -cap);
    const double excess =
        torque > 0.0 ? (upper > 0.0 ? torque / upper - 1.0 : kInfinity)
                     : (lower < 0.0 ? torque / lower - 1.0 : (torque < 0.0 ? kInfinity : -1.0));
    c.torque = std::max(c.torque, excess);
  }
  c.grip = v.grip_use.maxCoeff() - 1.0;
  c.speed = std::max(v.twist.head<2>().norm() / limits.linear_speed - 1.0,
                     std::abs(v.twist[2]) / limits.angular_speed - 1.0);
  c.acceleration = std::max(v.acceleration.head<2>().norm() / limits.linear_acceleration - 1.0,
                            std::abs(v.acceleration[2]) / limits.angular_acceleration - 1.0);
  return c;
}

TimingCheck worst(const TimingCheck& a, const TimingCheck& b) {
  return {std::max(a.torque, b.torque), std::max(a.rate, b.rate), std::max(a.grip, b.grip),
          std::max(a.speed, b.speed), std::max(a.acceleration, b.acceleration)};
}

// How far past its limits an interval may go before the grid is made finer there: the [limits]
// speeds and accelerations (which have no margin) by 0.2%, the rest not at all (their rows keep
// a margin below the true bound).
static bool interval_too_far(const TimingCheck& c) {
  return c.acceleration > 2e-3 || c.speed > 2e-3 || c.rate > 2e-3 || c.torque > 0.0 || c.grip > 0.0;
}

RouteTiming time_path(const RobotParams& params, const World& world, const PosePath& path,
                      const ModuleVector& start_steer, const std::vector<double>& speed_limits_s,
                      const std::vector<double>& speed_limits, const TimingOptions& options) {
  expect(speed_limits_s.size() == speed_limits.size(), "a speed for each place");
  std::vector<double> grid = uniform_grid(path, options.grid_step);
  RouteTiming timed;
  // timed, checked between its points, and made finer where a limit is passed there
  for (int round = 0; round < 4; ++round) {
    timed =
        time_on_grid(params, world, path, start_steer, speed_limits_s, speed_limits, options, grid);
    // a rigid body's plan is checked by its own rows alone (the steer joints are not its)
    if (!timed.path || options.model == PlanModel::rigid_body) return timed;
    const std::vector<TimedPoint>& points = timed.path->points;
    std::vector<double> finer{points.front().s};
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      TimingCheck c;
      check_interval(params, world, path, points[k], points[k + 1].s, options.rolling_resistance, 4,
                     c);
      if (interval_too_far(c)) finer.push_back(0.5 * (points[k].s + points[k + 1].s));
      finer.push_back(points[k + 1].s);
    }
    if (finer.size() == points.size() || finer.size() > kMaxGridPoints) break;
    grid = std::move(finer);
  }
  return timed;
}

TimingCheck check_timing(const RobotParams& params, const World& world, const PosePath& path,
                         const TimedPath& timed, double rolling_resistance, int factor) {
  expect(factor >= 1 && timed.points.size() >= 2, "a timed path and a factor ≥ 1");
  TimingCheck c;
  for (std::size_t k = 0; k + 1 < timed.points.size(); ++k) {
    check_interval(params, world, path, timed.points[k], timed.points[k + 1].s, rolling_resistance,
                   factor, c);
  }
  const TimedPoint& end = timed.points.back();
  check_interval(params, world, path, end, end.s, rolling_resistance, 1, c);
  return c;
}

}  // namespace omnicaster
