// `plan` and `simulate --route` (app/cli/README.md, Routes): a route file planned, the plan as a
// script that drives it (its trajectory as [[sample]] tables, the casters where the plan starts
// them), as JSON and as text.
#pragma once

#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/files/demo_script.hpp"
#include "app/files/route_file.hpp"
#include "core/planning/route_plan.hpp"

namespace omnicaster {

// The seconds a driven route runs past its plan (time to settle, and to see it settle).
inline constexpr double kRouteSettleTime = 3.0;

struct RoutePlanReport {
  RobotParams params;
  PlanModel model = PlanModel::powered_caster;
  RoutePlan plan;
  double rolling_resistance = 0.0;
  PlanObjective objective = PlanObjective::time;
  double weight = 0.0;  // [W] of the energy objective
};

// The route's plan for its robot with `overrides` (--set).
// @throws InputError naming the route file and the line of the waypoint a problem concerns (one
//   inside an obstacle, no way around, a limit that cannot hold the base).
// `model` what the plan knows of the base (rigid_body: a swerve planner's, to compare).
RoutePlanReport plan_route_file(const RouteFile& route, const std::vector<std::string>& overrides,
                                PlanModel model = PlanModel::powered_caster);

// A demo script that drives the plan: the route's robot and world, `mode` (the route's, else the
// robot's), the casters' angles at the start, the trajectory, kRouteSettleTime past its end.
std::string route_script(const RouteFile& route, const RoutePlanReport& report,
                         ControllerMode mode);

// The plan's script, parsed: what `simulate --route` and `render --route` run (`mode` the route's
// controller, else the robot's).
DemoScript planned_script(const RouteFile& route, const RoutePlanReport& report);

// `plan --json`: time, objective, weight (null for time), energy, speed_scale, pieces,
// min_clearance, binding (the seconds each limit holds the plan) and
// the samples (t, pose, twist, acceleration, steer, joint_rates, joint_torques, grip_use, binding).
nlohmann::json plan_json(const RoutePlanReport& report);

// A driven route's figures, step by step: when the base came to rest within 1 cm (and 1°) of the
// last waypoint for good, and how close its footprint came to an obstacle.
class RouteProgress {
 public:
  RouteProgress(const RouteFile& route, const RoutePlanReport& report);
  void add(double t, const Pose2& pose, const Twist& twist);
  // the summary's planned_time, completion_time (null: never), min_clearance (null: no obstacle)
  nlohmann::json json() const;
  double planned_time() const { return planned_; }
  std::optional<double> completion_time() const { return at_rest_since_; }
  double min_clearance() const { return min_clearance_; }

 private:
  Pose2 goal_;
  Polygon footprint_;
  std::vector<KeepOut> obstacles_;
  double planned_;
  std::optional<double> at_rest_since_;
  double min_clearance_ = std::numeric_limits<double>::infinity();
};
void print_plan(std::ostream& out, const RouteFile& route, const RoutePlanReport& report);

}  // namespace omnicaster
