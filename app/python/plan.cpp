// The package's plan() (app/python/README.md, Routes): a route file, or waypoints and obstacles
// given in Python, planned as `omnicaster plan` does, returned as arrays.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <string>

#include "app/files/input_error.hpp"
#include "app/files/robot_file.hpp"
#include "app/files/route_file.hpp"
#include "app/files/toml_helpers.hpp"
#include "app/python/arguments.hpp"
#include "app/python/inputs.hpp"
#include "app/python/to_python.hpp"
#include "app/reports/route_report.hpp"

namespace omnicaster::python {

namespace py = pybind11;

namespace {

using toml_helpers::float_text;
using toml_helpers::toml_string;

std::string numbers_text(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + float_text(v[i]);
  return out + "]";
}

// `[[table]]` tables from a Python sequence: each item a dict of the table's keys, or a sequence
// of three numbers that is the table's `key` (named `name`[k] in errors).
void append_tables(std::string& out, const py::handle& items, const std::string& table,
                   const std::string& name, const std::string& key, const std::string& what) {
  std::size_t k = 0;
  for (const py::handle item : items.cast<py::sequence>()) {
    const std::string item_name = name + "[" + std::to_string(k++) + "]";
    out += "\n[[" + table + "]]\n";
    if (!py::isinstance<py::dict>(item)) {
      out += key + " = " + numbers_text(vector_argument(item, item_name, 3, what)) + "\n";
      continue;
    }
    for (const auto& [field, value] : item.cast<py::dict>()) {
      const std::string field_text = py::str(field);
      out += field_text + " = " + toml_value(value, item_name + "." + field_text) + "\n";
    }
  }
}

// A route file's text from Python's waypoints ((x, y, theta_deg) or dicts of a [[waypoint]]'s
// keys) and obstacles ((x, y, radius) or dicts with `circle` or `polygon`): the file's own
// checks then apply to them, each named waypoint[k] or obstacle[k].
std::string route_text(const std::filesystem::path& robot, const py::handle& waypoints,
                       const py::handle& obstacles) {
  std::string out = "robot = " + toml_string(robot.string()) + "\n";
  if (!py::isinstance<py::sequence>(waypoints) || py::isinstance<py::str>(waypoints)) {
    throw InputError("route", 0, "a route file's path, or a list of waypoints");
  }
  append_tables(out, waypoints, "waypoint", "route", "pose", "x, y, theta_deg");
  if (!obstacles.is_none())
    append_tables(out, obstacles, "obstacle", "obstacles", "circle", "x, y, radius");
  return out;
}

// plan --json with its samples as columns (each a 1-D or 2-D array, `binding` a list).
py::object plan_arrays(const RoutePlanReport& report) {
  nlohmann::json j = plan_json(report);
  nlohmann::json columns = nlohmann::json::object();
  for (const char* key : {"t", "s", "pose", "twist", "acceleration", "steer", "joint_rates",
                          "joint_torques", "grip_use", "binding"}) {
    nlohmann::json column = nlohmann::json::array();
    for (const nlohmann::json& sample : j["samples"]) column.push_back(sample[key]);
    columns[key] = std::move(column);
  }
  j["samples"] = std::move(columns);
  return to_python(j);
}

py::object plan_py(const py::handle& route, const py::handle& robot, const py::handle& world,
                   const py::handle& obstacles, const py::handle& objective,
                   const py::handle& weight) {
  std::string robot_name, world_name;
  std::vector<std::string> overrides;
  std::filesystem::path robot_path;
  if (py::isinstance<RobotInput>(robot)) {
    const RobotInput& r = robot.cast<const RobotInput&>();
    robot_path = r.path;
    robot_name = r.path.string();
    overrides = r.overrides;
  } else if (!robot.is_none()) {
    robot_name = py::str(robot);
  }
  if (py::isinstance<WorldInput>(world)) {
    world_name = world.cast<const WorldInput&>().name_or_path;
  } else if (!world.is_none()) {
    world_name = py::str(world);
  }
  RouteFile file;
  if (py::isinstance<py::str>(route) || py::hasattr(route, "__fspath__")) {
    if (!obstacles.is_none())
      throw InputError("obstacles", 0, "a route file has its own [[obstacle]] tables");
    file = load_route_file(py::str(route).cast<std::string>(), robot_name, world_name);
  } else {
    if (robot_name.empty()) throw InputError("robot", 0, "waypoints need a robot to plan for");
    if (robot_path.empty()) robot_path = resolve_robot_path(robot_name);
    file = parse_route_toml(route_text(robot_path, route, obstacles), "route",
                            std::filesystem::current_path(), robot_name, world_name);
  }
  if (!objective.is_none()) {
    const std::string name = py::str(objective);
    const std::optional<PlanObjective> o = kPlanObjectives.find(name);
    if (!o) throw InputError("objective", 0, "must be 'time' or 'energy', got '" + name + "'");
    file.objective = *o;
  }
  if (!weight.is_none()) {
    if (file.objective != PlanObjective::energy)
      throw InputError("weight", 0, "only the energy objective has one (objective='energy')");
    const double w = number_argument(weight, "weight");
    if (!(w >= 0.0 && w <= 1e6)) throw InputError("weight", 0, "must be from 0 to 1e6 W");
    file.weight = w;
  }
  RoutePlanReport report;
  {
    py::gil_scoped_release release;
    report = plan_route_file(file, overrides);
  }
  return plan_arrays(report);
}

}  // namespace

void bind_plan(py::module_& m) {
  m.def("plan", &plan_py, py::arg("route"), py::kw_only(), py::arg("robot") = py::none(),
        py::arg("world") = py::none(), py::arg("obstacles") = py::none(),
        py::arg("objective") = py::none(), py::arg("weight") = py::none(),
        "The keys of `plan --json`, the samples as arrays: a route file's path, or waypoints "
        "((x, y, theta_deg) or dicts of a [[waypoint]]'s keys) for `robot`, with `obstacles` "
        "((x, y, radius) or dicts with circle or polygon); `objective` 'time' or 'energy' with "
        "its `weight` [W] (default: the route's)");
}

}  // namespace omnicaster::python
