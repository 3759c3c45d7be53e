#include "app/files/route_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "app/files/demo_script.hpp"
#include "app/files/polygon_value.hpp"
#include "app/files/robot_file.hpp"
#include "app/files/toml_helpers.hpp"
#include "core/base/units.hpp"
#include "core/model/motion_ranges.hpp"

namespace omnicaster {

namespace {

using namespace toml_helpers;

constexpr std::array<std::string_view, 8> kTopLevelKeys = {
    "robot", "world", "controller", "clearance", "objective", "weight", "waypoint", "obstacle"};
constexpr std::array<std::string_view, 5> kWaypointKeys = {"pose", "stop", "max_speed",
                                                           "free_heading", "steer_deg"};
constexpr std::array<std::string_view, 2> kObstacleKeys = {"circle", "polygon"};

// The physical ranges of a route's own numbers.
constexpr PhysicalRange kClearanceRange{0.0, 10.0, "m"};
constexpr PhysicalRange kWeightRange{0.0, 1e6, "W"};
constexpr PhysicalRange kWaypointSpeedRange{0.0, 100.0, "m/s", true};

void check_keys(const toml::table& table, std::span<const std::string_view> known,
                const std::string& where, const Locator& at) {
  for (auto&& [key, node] : table) {
    if (contains(known, key.str())) continue;
    at.fail(&node, "unknown key " + in_quotes(key.str()) + where +
                       did_you_mean_or(key.str(), known, " (known keys: " + join(known) + ")"));
  }
}

bool boolean_of(const toml::node& node, const std::string& key, const Locator& at) {
  const auto* b = node.as_boolean();
  if (b == nullptr) at.fail(&node, key + ": expected true or false, got " + type_name(node));
  return b->get();
}

const toml::array& tables_of(const toml::node& node, const std::string& key, const Locator& at) {
  const toml::array* list = node.as_array();
  if (list == nullptr || !list->is_array_of_tables()) {
    at.fail(&node, key + ": expected [[" + key + "]] tables, got " + type_name(node));
  }
  return *list;
}

RouteWaypoint read_waypoint(const toml::table& t, std::size_t k, int modules, Route& route,
                            const Locator& at) {
  const std::string name = "waypoint[" + std::to_string(k) + "]";
  check_keys(t, kWaypointKeys, " in [[waypoint]]", at);
  RouteWaypoint w;
  const toml::node* pose = t.get("pose");
  if (pose == nullptr) at.fail(&t, name + ": missing required key 'pose' = [x, y, theta_deg]");
  const std::vector<double> p = [&] {
    const toml::array* list = pose->as_array();
    if (list == nullptr || list->size() != 3)
      at.fail(pose, name + ".pose: expected 3 numbers (x, y, theta_deg)");
    return std::vector<double>{number_in(*list->get(0), name + ".pose[0]", kPositionRange, at),
                               number_in(*list->get(1), name + ".pose[1]", kPositionRange, at),
                               number_in(*list->get(2), name + ".pose[2]", kHeadingRange, at)};
  }();
  w.pose = Pose2(p[0], p[1], deg_to_rad(p[2]));
  if (const toml::node* stop = t.get("stop")) w.stop = boolean_of(*stop, name + ".stop", at);
  if (const toml::node* speed = t.get("max_speed"))
    w.max_speed = number_in(*speed, name + ".max_speed", kWaypointSpeedRange, at);
  if (const toml::node* free = t.get("free_heading"))
    w.free_heading = boolean_of(*free, name + ".free_heading", at);
  if (const toml::node* steer = t.get("steer_deg")) {
    if (k != 0) {
      at.fail(steer, name +
                         ".steer_deg: only the first waypoint sets the casters' angles (they "
                         "follow the motion from there)");
    }
    const std::vector<double> angles =
        numbers_of(*steer, name + ".steer_deg", static_cast<std::size_t>(modules),
                   "one steer angle per module [deg]", kSteerAngleRange, at);
    route.start_steer.resize(modules);
    for (int i = 0; i < modules; ++i)
      route.start_steer[i] = deg_to_rad(angles[static_cast<std::size_t>(i)]);
  }
  return w;
}

}  // namespace

RouteFile parse_route_toml(std::string_view text, const std::string& source_name,
                           const std::filesystem::path& route_dir,
                           const std::string& robot_override, const std::string& world_override) {
  const toml::table root = parse_document(text, source_name);
  const Locator at(source_name);
  check_keys(root, kTopLevelKeys, "", at);
  RouteFile rf;
  rf.source = source_name;
  // the robot and the world, which must load
  const toml::node* robot_node = root.get("robot");
  if (robot_override.empty()) {
    if (robot_node == nullptr) at.fail(nullptr, "missing required key 'robot'");
    const std::string& robot = string_of(*robot_node, "robot", at);
    rf.robot_path = resolve_robot_path(robot, route_dir);
    check_robot_exists(robot, rf.robot_path, source_name, line_of(*robot_node), "robot");
  } else {
    rf.robot_path = resolve_robot_path(robot_override);
    check_robot_exists(robot_override, rf.robot_path, "--robot", 0, "--robot");
  }
  rf.robot_path = std::filesystem::absolute(rf.robot_path).lexically_normal();
  const RobotParams params = load_robot_file(rf.robot_path, {});
  const toml::node* world_node = root.get("world");
  if (!world_override.empty()) {
    rf.world = load_world(world_override, {}, "--world", 0, "");
    rf.world_name = world_override;
  } else if (world_node != nullptr) {
    rf.world_name = string_of(*world_node, "world", at);
    rf.world = load_world(rf.world_name, route_dir, source_name, line_of(*world_node), "world");
  } else {
    rf.world = load_world(rf.world_name, route_dir, source_name, 0, "world");
  }
  if (rf.world_name.find('/') != std::string::npos || rf.world_name.ends_with(".toml")) {
    const std::filesystem::path base = world_override.empty() ? route_dir : std::filesystem::path();
    rf.world_name = std::filesystem::absolute(resolve_world_path(rf.world_name, base))
                        .lexically_normal()
                        .string();
  }
  if (const toml::node* mode = root.get("controller"))
    rf.controller = choice_of(*mode, "controller", "mode", kControllerModes, at);
  if (const toml::node* clearance = root.get("clearance"))
    rf.clearance = number_in(*clearance, "clearance", kClearanceRange, at);
  if (const toml::node* objective = root.get("objective"))
    rf.objective = choice_of(*objective, "objective", "objective", kPlanObjectives, at);
  if (const toml::node* weight = root.get("weight")) {
    rf.weight = number_in(*weight, "weight", kWeightRange, at);
    if (rf.objective != PlanObjective::energy)
      at.fail(weight, "weight: only the energy objective has one (objective = \"energy\")");
  }
  // the waypoints
  const toml::node* waypoints = root.get("waypoint");
  if (waypoints == nullptr)
    at.fail(nullptr, "missing [[waypoint]] tables: a route needs two or more");
  const toml::array& list = tables_of(*waypoints, "waypoint", at);
  if (list.size() < 2) {
    at.fail(waypoints,
            "a route needs two [[waypoint]] tables or more, got " + std::to_string(list.size()));
  }
  for (std::size_t k = 0; k < list.size(); ++k) {
    const toml::table& t = *list.get(k)->as_table();
    rf.route.waypoints.push_back(read_waypoint(t, k, params.geometry.count, rf.route, at));
    rf.waypoint_lines.push_back(line_of(t));
    const Pose2& pose = rf.route.waypoints.back().pose;
    if (k == 0 && (pose.norm() > 0.0)) {
      at.fail(t.get("pose"),
              "waypoint[0].pose: the first waypoint is where every run starts, the "
              "origin at heading 0: [0, 0, 0]");
    }
    if (k > 0 && (pose - rf.route.waypoints[k - 1].pose).norm() < 1e-9) {
      at.fail(t.get("pose"), "waypoint[" + std::to_string(k) + "].pose: repeats waypoint[" +
                                 std::to_string(k - 1) + "] (remove one of them)");
    }
  }
  // the obstacles
  if (const toml::node* obstacles = root.get("obstacle")) {
    const toml::array& os = tables_of(*obstacles, "obstacle", at);
    for (std::size_t k = 0; k < os.size(); ++k) {
      const toml::table& t = *os.get(k)->as_table();
      check_keys(t, kObstacleKeys, " in [[obstacle]]", at);
      rf.route.obstacles.push_back(keep_out_of(t, "obstacle[" + std::to_string(k) + "]", at));
      rf.obstacle_lines.push_back(line_of(t));
    }
  }
  // and the world's keep-out areas after the route's own
  rf.route.obstacles.insert(rf.route.obstacles.end(), rf.world.keep_outs.begin(),
                            rf.world.keep_outs.end());
  return rf;
}

std::string format_route_toml(const RouteFile& route, const std::string& robot_field,
                              const std::string& comment) {
  const auto rounded = [](double v, double unit) { return std::round(v / unit) * unit; };
  const auto metres = [&](double v) { return float_text(rounded(v, 1e-4)); };
  const auto degrees = [&](double radians) {
    return float_text(rounded(rad_to_deg(radians), 0.01));
  };
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << '\n';
  out << "robot = " << toml_string(robot_field) << '\n';
  out << "world = " << toml_string(route.world_name) << '\n';
  if (route.controller)
    out << "controller = \"" << kControllerModes.name(*route.controller) << "\"\n";
  out << "clearance = " << float_text(route.clearance) << '\n';
  if (route.objective == PlanObjective::energy)
    out << "objective = \"energy\"\nweight = " << float_text(route.weight) << '\n';
  for (std::size_t k = 0; k < route.route.waypoints.size(); ++k) {
    const RouteWaypoint& w = route.route.waypoints[k];
    out << "\n[[waypoint]]\npose = [" << metres(w.pose.x()) << ", " << metres(w.pose.y()) << ", "
        << degrees(w.pose.z()) << "]\n";
    if (w.stop && k > 0 && k + 1 < route.route.waypoints.size()) out << "stop = true\n";
    if (std::isfinite(w.max_speed)) out << "max_speed = " << float_text(w.max_speed) << '\n';
    if (w.free_heading) out << "free_heading = true\n";
    if (k == 0 && route.route.start_steer.size() > 0) {
      out << "steer_deg = [";
      for (int i = 0; i < route.route.start_steer.size(); ++i)
        out << (i ? ", " : "") << degrees(route.route.start_steer[i]);
      out << "]\n";
    }
  }
  for (std::size_t k = 0; k < route.obstacle_lines.size(); ++k) {
    const KeepOut& o = route.route.obstacles[k];
    out << "\n[[obstacle]]\n";
    if (o.polygon.empty()) {
      out << "circle = [" << metres(o.centre.x()) << ", " << metres(o.centre.y()) << ", "
          << metres(o.radius) << "]\n";
      continue;
    }
    out << "polygon = [";
    for (std::size_t j = 0; j < o.polygon.size(); ++j)
      out << (j ? ", " : "") << "[" << metres(o.polygon[j].x()) << ", " << metres(o.polygon[j].y())
          << "]";
    out << "]\n";
  }
  return out.str();
}

RouteFile load_route_file(const std::filesystem::path& path, const std::string& robot_override,
                          const std::string& world_override) {
  const std::string name = path.string();
  return parse_route_toml(read_text_file(path, name, "route file"), name, path.parent_path(),
                          robot_override, world_override);
}

}  // namespace omnicaster
