#include "app/python/inputs.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sstream>

#include "app/files/input_error.hpp"
#include "app/files/robot_file.hpp"
#include "app/python/to_python.hpp"
#include "core/base/units.hpp"

namespace omnicaster::python {

namespace py = pybind11;

std::string toml_value(const py::handle& value, const std::string& key) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value) || py::hasattr(value, "__float__")) {
    if (!py::isinstance<py::str>(value) && !py::isinstance<py::list>(value) &&
        !py::isinstance<py::tuple>(value) && !py::isinstance<py::array>(value)) {
      // Python's repr is the shortest text that reads back to the same double; inf and nan
      // reach the robot file's own check of non-finite numbers
      return py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
    }
  }
  if (py::isinstance<py::str>(value)) {
    std::ostringstream quoted;
    quoted << '"';
    for (const char c : value.cast<std::string>()) {
      if (c == '"' || c == '\\') quoted << '\\';
      quoted << c;
    }
    quoted << '"';
    return quoted.str();
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) ||
      py::isinstance<py::array>(value)) {
    std::string out = "[";
    bool first = true;
    for (const py::handle item : py::iter(value)) {
      out += (first ? "" : ", ") + toml_value(item, key);
      first = false;
    }
    return out + "]";
  }
  throw InputError("overrides[" + key + "]", 0,
                   "a " + py::str(py::type::of(value).attr("__name__")).cast<std::string>() +
                       " has no robot-file form (numbers, strings, booleans and lists do)");
}

std::vector<std::string> override_list(const py::handle& overrides) {
  std::vector<std::string> out;
  if (overrides.is_none()) return out;
  if (py::isinstance<py::dict>(overrides)) {
    for (const auto& [key, value] : overrides.cast<py::dict>()) {
      const std::string k = py::str(key).cast<std::string>();
      out.push_back(k + "=" + toml_value(value, k));
    }
    return out;
  }
  if (py::isinstance<py::str>(overrides)) {
    throw InputError("overrides", 0,
                     "expected a dict {\"section.key\": value} or a list of \"section.key=value\"");
  }
  for (const py::handle item : py::iter(overrides)) {
    if (!py::isinstance<py::str>(item)) {
      throw InputError("overrides", 0, "a list of overrides holds \"section.key=value\" strings");
    }
    out.push_back(item.cast<std::string>());
  }
  return out;
}

namespace {

RobotInput load_robot(const std::string& name_or_path, const py::handle& overrides) {
  RobotInput r;
  r.path = resolve_robot_path(name_or_path);
  r.text = read_robot_text(r.path);
  r.overrides = override_list(overrides);
  r.params = parse_robot_toml(r.text, r.path.string(), r.overrides);
  return r;
}

template <typename T>
py::object maybe(const std::optional<T>& v) {
  return v ? py::cast(*v) : py::none();
}

py::dict motor_fields(const Motor& m) {
  py::dict d;
  d["gear_ratio"] = m.gear_ratio;
  d["stall_torque"] = m.stall_torque;
  d["peak_torque"] = m.peak_torque;
  d["continuous_torque"] = m.continuous_torque;
  d["no_load_speed"] = m.no_load_speed * kRpmPerRadPerSecond;  // rpm, as in the file
  d["rotor_inertia"] = m.rotor_inertia;
  d["efficiency"] = m.efficiency;
  d["torque_constant"] = m.torque_constant;
  d["velocity_bandwidth"] = m.velocity_bandwidth;
  return d;
}

// The robot's fields by the robot file's tables and keys (SI; angles in degrees as in the file).
py::dict robot_fields(const RobotParams& p) {
  const Geometry& g = p.geometry;
  py::dict geometry;
  geometry["count"] = g.count;
  geometry["base_radius"] = g.base_radius;
  std::vector<double> beta_deg;
  for (int i = 0; i < g.count; ++i)
    beta_deg.push_back(rad_to_deg(g.beta[static_cast<std::size_t>(i)]));
  geometry["angles_deg"] = py::array(py::cast(beta_deg));
  geometry["wheel_radius"] = g.wheel_radius;
  geometry["caster_offset"] = g.caster_offset;
  const MassModel& m = p.mass;
  py::dict mass;
  mass["wheel"] = m.wheel;
  mass["module"] = m.module;
  mass["wheel_spin_inertia"] = maybe(m.wheel_spin_inertia);
  mass["wheel_yaw_inertia"] = maybe(m.wheel_yaw_inertia);
  mass["module_radius"] = maybe(m.module_radius);
  mass["module_yaw_inertia"] = maybe(m.module_yaw_inertia);
  mass["chassis"] = m.chassis;
  mass["chassis_yaw_inertia"] = m.chassis_yaw_inertia;
  mass["chassis_offset"] =
      py::array(py::cast(std::vector<double>(m.chassis_offset.begin(), m.chassis_offset.end())));
  mass["com_height"] = maybe(m.com_height);
  const Limits& l = p.limits;
  py::dict limits;
  limits["steer_rate"] = l.steer_rate;
  limits["drive_rate"] = l.drive_rate;
  limits["steer_torque"] = l.steer_torque;
  limits["drive_torque"] = l.drive_torque;
  limits["linear_speed"] = l.linear_speed;
  limits["angular_speed"] = l.angular_speed;
  limits["linear_acceleration"] = l.linear_acceleration;
  limits["angular_acceleration"] = l.angular_acceleration;
  limits["command_timeout"] = l.command_timeout;
  const ControllerGains& c = p.controller;
  py::dict controller;
  controller["mode"] = std::string(kControllerModes.name(c.mode));
  controller["kp"] = c.kp;
  controller["kv"] = c.kv;
  controller["pose_gain"] = c.pose_gain;
  controller["rolling_resistance"] = c.rolling_resistance;
  controller["torque_distribution"] = std::string(kTorqueDistributions.name(c.torque_distribution));
  controller["internal_damping"] = c.internal_damping;
  controller["truss_tensions"] = c.truss_tensions;
  py::dict suspension;
  suspension["enabled"] = p.suspension.enabled;
  suspension["stiffness"] = maybe(p.suspension.stiffness);
  suspension["damping"] = maybe(p.suspension.damping);
  suspension["travel"] = p.suspension.travel;
  py::dict sensors;
  sensors["steer_counts"] = p.sensors.steer_counts;
  sensors["drive_counts"] = p.sensors.drive_counts;
  py::dict motors;
  motors["enabled"] = p.motors.enabled;
  motors["drive"] = p.motors.drive ? py::object(motor_fields(*p.motors.drive)) : py::none();
  motors["steer"] = p.motors.steer ? py::object(motor_fields(*p.motors.steer)) : py::none();
  py::dict out;
  out["name"] = p.name;
  out["geometry"] = geometry;
  out["mass"] = mass;
  out["limits"] = limits;
  out["controller"] = controller;
  out["suspension"] = suspension;
  out["sensors"] = sensors;
  out["motors"] = motors;
  return out;
}

ScriptInput script_from_text(const std::string& text, const std::string& name,
                             const std::string& directory) {
  return {parse_demo_script(text, name, directory)};
}

}  // namespace

void bind_inputs(py::module_& m) {
  py::class_<RobotInput>(m, "Robot",
                         "A robot file with overrides (read-only: with_overrides gives another)")
      .def_static("load", &load_robot, py::arg("path_or_name"), py::arg("overrides") = py::none(),
                  "A robot file, or a name in assets/robots/, with overrides "
                  "{\"section.key\": value} applied and checked as --set does")
      .def(
          "with_overrides",
          [](const RobotInput& r, const py::handle& more) {
            RobotInput out = r;
            for (std::string& o : override_list(more)) out.overrides.push_back(std::move(o));
            out.params = parse_robot_toml(out.text, out.path.string(), out.overrides);
            return out;
          },
          py::arg("overrides"))
      .def_property_readonly("name", [](const RobotInput& r) { return r.params.name; })
      .def_property_readonly("count", [](const RobotInput& r) { return r.params.geometry.count; })
      .def_property_readonly("path", [](const RobotInput& r) { return r.path.string(); })
      .def_property_readonly("overrides", [](const RobotInput& r) { return r.overrides; })
      .def_property_readonly("fields", [](const RobotInput& r) { return robot_fields(r.params); })
      .def("__getattr__",
           [](const RobotInput& r, const std::string& table) -> py::object {
             py::dict fields = robot_fields(r.params);
             if (!fields.contains(table))
               throw py::attribute_error("Robot has no field '" + table + "'");
             return fields[py::str(table)];
           })
      .def(
          "to_toml",
          [](const RobotInput& r) {
            return robot_toml_with_overrides(r.text, r.path.string(), r.overrides);
          },
          "The robot file with its overrides applied, as TOML text that loads to the same robot")
      .def("__repr__", [](const RobotInput& r) {
        return "<omnicaster.Robot " + r.params.name + " (" + r.path.filename().string() + ", " +
               std::to_string(r.overrides.size()) + " overrides)>";
      });

  py::class_<WorldInput>(m, "World", "A world file: the floor, its friction and obstacles")
      .def_static(
          "load",
          [](const std::string& name_or_path) {
            return WorldInput{name_or_path, load_world(name_or_path, {}, "world", 0, "")};
          },
          py::arg("name_or_path"), "\"flat\", a name in assets/worlds/, or a path")
      .def_property_readonly("name", [](const WorldInput& w) { return w.file.world.name; })
      .def_property_readonly("friction",
                             [](const WorldInput& w) { return w.file.world.ground.friction; })
      .def_property_readonly("obstacles",
                             [](const WorldInput& w) { return w.file.world.obstacles.size(); })
      .def("__repr__",
           [](const WorldInput& w) { return "<omnicaster.World " + w.file.world.name + ">"; });

  py::class_<ScriptInput>(m, "Script", "A demo script: a robot, a duration and timed events")
      .def_static(
          "load", [](const std::string& path) { return ScriptInput{load_demo_script(path)}; },
          py::arg("path"))
      .def_static("parse", &script_from_text, py::arg("text"), py::arg("name") = "<python>",
                  py::arg("directory") = ".",
                  "A script from TOML text (a relative robot path is taken from `directory`)")
      .def_property_readonly("source", [](const ScriptInput& s) { return s.script.source; })
      .def_property_readonly("robot_path",
                             [](const ScriptInput& s) { return s.script.robot_path.string(); })
      .def_property_readonly("world", [](const ScriptInput& s) { return s.script.world_name; })
      .def_property_readonly("duration", [](const ScriptInput& s) { return s.script.duration; })
      .def_property_readonly("physics_rate",
                             [](const ScriptInput& s) { return s.script.physics_rate; })
      .def_property_readonly("controller",
                             [](const ScriptInput& s) {
                               return std::string(kControllerModes.name(s.script.controller));
                             })
      .def_property_readonly("event_times",
                             [](const ScriptInput& s) {
                               std::vector<double> t;
                               for (const ScriptEvent& e : s.script.events) t.push_back(e.t);
                               return t;
                             })
      .def(
          "to_toml",
          [](const ScriptInput& s) {
            return format_demo_script(s.script, s.script.robot_path.string());
          },
          "The script as TOML text that parses back to the same script")
      .def("__repr__", [](const ScriptInput& s) {
        return "<omnicaster.Script " + s.script.source + " (" + std::to_string(s.script.duration) +
               " s, " + std::to_string(s.script.events.size()) + " events)>";
      });
}

}  // namespace omnicaster::python
