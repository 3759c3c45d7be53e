#include "app/reports/route_report.hpp"

#include <iomanip>
#include <map>
#include <ostream>

#include "app/files/input_error.hpp"
#include "app/files/robot_file.hpp"
#include "app/files/toml_helpers.hpp"
#include "app/files/trajectory_file.hpp"
#include "app/reports/json_output.hpp"
#include "app/run/duty.hpp"
#include "core/base/units.hpp"
#include "core/math/se2.hpp"

namespace omnicaster {

namespace {

// The seconds each kind of limit holds the plan at its largest speed (by the grid's intervals).
std::map<std::string, double> binding_seconds(const RoutePlan& plan) {
  std::map<std::string, double> out;
  for (const PlannedPiece& piece : plan.pieces) {
    const auto& points = piece.timed.points;
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const std::int32_t code = points[k].binding;
      const std::string name =
          code < 0 ? "braking ahead" : std::string(kPlanLimits.name(limit_kind(code)));
      out[name] += points[k + 1].t - points[k].t;
    }
  }
  return out;
}

std::string binding_name(std::int32_t code) {
  if (code < 0) return "none";
  const int index = limit_index(code);
  const PlanLimit kind = limit_kind(code);
  std::string name(kPlanLimits.name(kind));
  if (kind == PlanLimit::grip || kind == PlanLimit::wheel_lift)
    return name + "[" + std::to_string(index) + "]";
  if (kind == PlanLimit::joint_rate || kind == PlanLimit::motor_torque)
    return name + "[" + joint_name(index) + "]";
  return name;
}

}  // namespace

RoutePlanReport plan_route_file(const RouteFile& route, const std::vector<std::string>& overrides,
                                PlanModel model) {
  RoutePlanReport report;
  report.model = model;
  report.params = load_robot_file(route.robot_path, overrides);
  report.rolling_resistance = route.world.world.ground.rolling_resistance;
  PlanOptions options;
  options.clearance = route.clearance;
  options.objective = report.objective = route.objective;
  options.weight = report.weight = route.weight;
  options.timing.rolling_resistance = report.rolling_resistance;
  options.timing.model = model;
  RoutePlanning planning = plan_route(report.params, route.world.world, route.route, options);
  if (!planning.plan) {
    const RouteProblem& p = *planning.problem;
    const int line =
        p.waypoint >= 0 ? route.waypoint_lines[static_cast<std::size_t>(p.waypoint)] : 0;
    throw InputError(
        route.source, line,
        (p.waypoint >= 0 ? "waypoint[" + std::to_string(p.waypoint) + "]: " : "") + p.why);
  }
  report.plan = std::move(*planning.plan);
  return report;
}

std::string route_script(const RouteFile& route, const RoutePlanReport& report,
                         ControllerMode mode) {
  using toml_helpers::float_text;
  using toml_helpers::toml_string;
  std::string out = "# the plan of " + route.source + " (omnicaster plan), driven\n";
  out += "robot = " + toml_string(route.robot_path.string()) + "\n";
  if (route.world_name != "flat") out += "world = " + toml_string(route.world_name) + "\n";
  out += "duration = " + float_text(report.plan.time + kRouteSettleTime) + "\n";
  out += "physics_rate = 1000\n";
  out += "controller = " + toml_string(kControllerModes.name(mode)) + "\n";
  const ModuleVector& steer = report.plan.pieces.front().timed.points.front().point.steer;
  std::string angles;
  for (int i = 0; i < steer.size(); ++i) {
    angles += (i ? ", " : "") + float_text(rad_to_deg(steer[i]));
  }
  out += "steer_deg = [" + angles + "]\n";
  out += format_sample_tables(plan_trajectory(report.plan));
  return out;
}

DemoScript planned_script(const RouteFile& route, const RoutePlanReport& report) {
  const ControllerMode mode = route.controller ? *route.controller : report.params.controller.mode;
  return parse_demo_script(route_script(route, report, mode), route.source,
                           std::filesystem::path(route.source).parent_path());
}

nlohmann::json plan_json(const RoutePlanReport& report) {
  const RoutePlan& plan = report.plan;
  nlohmann::json samples = nlohmann::json::array(), pieces = nlohmann::json::array();
  for (const PlannedPiece& piece : plan.pieces) {
    pieces.push_back({{"from_waypoint", piece.first_waypoint},
                      {"to_waypoint", piece.last_waypoint},
                      {"start_time", piece.start_time},
                      {"time", piece.timed.time},
                      {"length", piece.path.length()},
                      {"grid_points", piece.timed.points.size()}});
    for (const TimedPoint& p : piece.timed.points) {
      samples.push_back({{"t", piece.start_time + p.t},
                         {"s", p.s},
                         {"pose", json_vector(p.point.pose)},
                         {"twist", json_vector(p.values.twist)},
                         {"acceleration", json_vector(p.values.acceleration)},
                         {"steer", json_vector(p.point.steer)},
                         {"joint_rates", json_vector(p.values.joint_rates)},
                         {"joint_torques", json_vector(p.values.joint_torques)},
                         {"grip_use", json_vector(p.values.grip_use)},
                         {"binding", binding_name(p.binding)}});
    }
  }
  nlohmann::json binding = nlohmann::json::object();
  for (const auto& [name, seconds] : binding_seconds(plan)) binding[name] = seconds;
  const bool energy = report.objective == PlanObjective::energy;
  return {{"time", plan.time},
          {"model", std::string(kPlanModels.name(report.model))},
          {"objective", std::string(kPlanObjectives.name(report.objective))},
          {"weight", energy ? nlohmann::json(report.weight) : nlohmann::json(nullptr)},
          {"energy", plan.energy},
          {"speed_scale", plan.speed_scale},
          {"min_clearance", json_number(plan.min_clearance)},
          {"footprint",
           [&] {
             nlohmann::json f = nlohmann::json::array();
             for (const Eigen::Vector2d& v : plan.footprint) f.push_back({v.x(), v.y()});
             return f;
           }()},
          {"pieces", pieces},
          {"binding", binding},
          {"samples", samples}};
}

RouteProgress::RouteProgress(const RouteFile& route, const RoutePlanReport& report)
    : goal_(route.route.waypoints.back().pose),
      footprint_(report.plan.footprint),
      obstacles_(route.route.obstacles),
      planned_(report.plan.time) {}

void RouteProgress::add(double t, const Pose2& pose, const Twist& twist) {
  const bool there = (pose.head<2>() - goal_.head<2>()).norm() < 0.01 &&
                     std::abs(wrap_angle(pose[2] - goal_[2])) < deg_to_rad(1.0);
  const bool still = twist.head<2>().norm() < 1e-3 && std::abs(twist[2]) < 1e-2;
  if (there && still) {
    if (!at_rest_since_) at_rest_since_ = t;
  } else {
    at_rest_since_.reset();
  }
  if (obstacles_.empty()) return;
  const Polygon at = placed(footprint_, pose);
  for (const KeepOut& o : obstacles_) min_clearance_ = std::min(min_clearance_, clearance(at, o));
}

nlohmann::json RouteProgress::json() const {
  return {{"planned_time", planned_},
          {"completion_time",
           at_rest_since_ ? nlohmann::json(*at_rest_since_) : nlohmann::json(nullptr)},
          {"min_clearance", json_number(min_clearance_)}};
}

void print_plan(std::ostream& out, const RouteFile& route, const RoutePlanReport& report) {
  const RoutePlan& plan = report.plan;
  std::size_t points = 0;
  double length = 0.0;
  for (const PlannedPiece& p : plan.pieces) {
    points += p.timed.points.size();
    length += p.path.length();
  }
  out << std::setprecision(4) << route.source << ": " << plan.time << " s for "
      << route.route.waypoints.size() << " waypoints, " << plan.pieces.size()
      << (plan.pieces.size() == 1 ? " piece" : " pieces") << " (" << length << " m of path, "
      << points << " grid points)\n";
  if (std::isfinite(plan.min_clearance))
    out << "  least clearance to an obstacle " << plan.min_clearance << " m (asked "
        << route.clearance << " m)\n";
  out << "  the motors' energy " << plan.energy << " J";
  if (report.objective == PlanObjective::energy) {
    out << " (objective: energy + " << report.weight
        << " W x time = " << plan.energy + report.weight * plan.time << " J, at "
        << plan.speed_scale << " of the [limits] speeds)";
  }
  out << "\n  binding:";
  for (const auto& [name, seconds] : binding_seconds(plan)) {
    out << " " << name << " " << std::setprecision(3) << seconds << " s ("
        << 100.0 * seconds / plan.time << "%)";
  }
  out << '\n';
}

}  // namespace omnicaster
