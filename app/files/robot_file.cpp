#include "app/files/robot_file.hpp"

#include <sstream>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <utility>

#include <toml++/toml.h>

#include <Eigen/Cholesky>
#include "app/files/polygon_value.hpp"
#include "app/files/toml_helpers.hpp"
#include "core/base/units.hpp"

#include "core/dynamics/internal_forces.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/model/robot_ranges.hpp"

namespace omnicaster {
namespace {

using namespace toml_helpers;  // the parsers' shared helpers

// ---- the schema: every table and key a robot file may contain (documented in assets/robots/)

constexpr std::array<std::string_view, 10> kTableNames = {
    "geometry", "mass",   "limits",       "controller",   "suspension",
    "sensors",  "motors", "motors.drive", "motors.steer", "footprint"};
constexpr std::array<std::string_view, 10> kTopLevelKeys = {
    "name",       "geometry", "mass",   "limits", "controller",
    "suspension", "sensors",  "motors", "module", "footprint"};
// [[module]]: one table per module, in index order, for the base as built
constexpr std::array<std::string_view, 5> kModuleKeys = {"angle_deg", "radius", "wheel_radius",
                                                         "caster_offset", "steer_offset_deg"};
constexpr std::array<std::string_view, 5> kGeometryKeys = {"count", "radius", "angles_deg",
                                                           "wheel_radius", "caster_offset"};
constexpr std::array<std::string_view, 10> kMassKeys = {"wheel",
                                                        "module",
                                                        "wheel_spin_inertia",
                                                        "wheel_yaw_inertia",
                                                        "module_radius",
                                                        "module_yaw_inertia",
                                                        "chassis",
                                                        "chassis_yaw_inertia",
                                                        "chassis_offset",
                                                        "com_height"};
constexpr std::array<std::string_view, 9> kLimitsKeys = {
    "steer_rate",          "drive_rate",           "steer_torque",
    "drive_torque",        "linear_speed",         "angular_speed",
    "linear_acceleration", "angular_acceleration", "command_timeout"};
constexpr std::array<std::string_view, 8> kControllerKeys = {"mode",
                                                             "kp",
                                                             "kv",
                                                             "pose_gain",
                                                             "rolling_resistance",
                                                             "torque_distribution",
                                                             "internal_damping",
                                                             "truss_tensions"};
constexpr std::array<std::string_view, 4> kSuspensionKeys = {"enabled", "stiffness", "damping",
                                                             "travel"};
constexpr std::array<std::string_view, 2> kSensorsKeys = {"steer_counts", "drive_counts"};
constexpr std::array<std::string_view, 3> kMotorsKeys = {"enabled", "drive", "steer"};
constexpr std::array<std::string_view, 1> kFootprintKeys = {"polygon"};
constexpr std::array<std::string_view, 9> kMotorKeys = {
    "gear_ratio",    "stall_torque", "peak_torque",     "continuous_torque", "no_load_speed",
    "rotor_inertia", "efficiency",   "torque_constant", "velocity_bandwidth"};

// A table by its dotted name ("motors.drive" is [drive] inside [motors]).
struct TableSchema {
  std::string_view name;
  std::span<const std::string_view> keys;
};
constexpr std::array<TableSchema, 10> kTables = {{{kTableNames[0], kGeometryKeys},
                                                  {kTableNames[1], kMassKeys},
                                                  {kTableNames[2], kLimitsKeys},
                                                  {kTableNames[3], kControllerKeys},
                                                  {kTableNames[4], kSuspensionKeys},
                                                  {kTableNames[5], kSensorsKeys},
                                                  {kTableNames[6], kMotorsKeys},
                                                  {kTableNames[7], kMotorKeys},
                                                  {kTableNames[8], kMotorKeys},
                                                  {kTableNames[9], kFootprintKeys}}};

const TableSchema* find_schema(std::string_view table) {
  const auto it = std::ranges::find(kTables, table, &TableSchema::name);
  return it == kTables.end() ? nullptr : &*it;
}

// The node at a dotted path of tables and keys ("motors.drive.gear_ratio"), or null.
const toml::node* node_at(const toml::table& root, std::string_view path) {
  const toml::table* table = &root;
  for (;;) {
    const std::size_t dot = path.find('.');
    const toml::node* node = table->get(path.substr(0, dot));
    if (dot == std::string_view::npos || node == nullptr) return node;
    table = node->as_table();
    if (table == nullptr) return nullptr;
    path.remove_prefix(dot + 1);
  }
}

// ---- suggestions for misspelt names

// The table whose keys include `key`, for a key written in the wrong place.
std::optional<std::string_view> table_owning(std::string_view key) {
  for (const TableSchema& schema : kTables) {
    if (contains(schema.keys, key)) return schema.name;
  }
  return std::nullopt;
}

std::string unknown_table_message(std::string_view table) {
  if (const auto near = nearest(table, kTableNames)) {
    return "unknown table [" + printable(table) + "] (did you mean [" + std::string(*near) + "]?)";
  }
  return "unknown table [" + printable(table) + "] (known tables: " + join(kTableNames) + ")";
}

// An unknown key in `schema`'s table, or at the top level when `schema` is null.
std::string unknown_key_message(const TableSchema* schema, std::string_view key) {
  const std::span<const std::string_view> known =
      schema != nullptr ? schema->keys : std::span<const std::string_view>(kTopLevelKeys);
  std::string message = "unknown key " + in_quotes(key);
  if (schema != nullptr) message += " in [" + std::string(schema->name) + "]";
  if (const auto near = nearest(key, known)) {
    return message + " (did you mean '" + std::string(*near) + "'?)";
  }
  if (const auto owner = table_owning(key);
      owner && (schema == nullptr || *owner != schema->name)) {
    return message + " (it belongs in [" + std::string(*owner) + "])";
  }
  return message + " (known keys: " + join(known) + ")";
}

// ---- reading the document, table by table

// One table of the document (possibly absent), read key by key.
class TableReader {
 public:
  // `name` is dotted for a table inside a table ("motors.drive")
  TableReader(const toml::table& root, std::string_view name, const Locator& at)
      : name_(name),
        at_(at),
        node_(node_at(root, name)),
        table_(node_ ? node_->as_table() : nullptr) {
    if (node_ != nullptr && table_ == nullptr) {
      at_.fail(node_, name_ + ": expected a table, got " + type_name(*node_));
    }
  }

  const Locator& at() const { return at_; }
  bool present() const { return table_ != nullptr; }
  std::string dotted(std::string_view key) const { return name_ + "." + std::string(key); }

  const toml::node* find(std::string_view key) const {
    return table_ != nullptr ? table_->get(key) : nullptr;
  }

  // A required key: its absence is reported at the table header (line 1 without a table).
  const toml::node& require(std::string_view key) const {
    if (table_ == nullptr) at_.fail(nullptr, "missing required table [" + name_ + "]");
    const toml::node* node = table_->get(key);
    if (node == nullptr) {
      // a table that only --set made has no line of its own: name the override that made it
      const toml::node* where = node_;
      for (auto&& [k, value] : *table_) {
        if (!where->source().path && !where->source().begin) where = &value;
      }
      at_.fail(where, "missing required key " + in_quotes(key) + " in [" + name_ + "]");
    }
    return *node;
  }

  double number(std::string_view key) const { return to_number(require(key), dotted(key), at_); }

  double number(std::string_view key, double fallback) const {
    return optional_number(key).value_or(fallback);
  }

  std::optional<double> optional_number(std::string_view key) const {
    const toml::node* node = find(key);
    if (node == nullptr) return std::nullopt;
    return to_number(*node, dotted(key), at_);
  }

  bool boolean(std::string_view key, bool fallback) const {
    const toml::node* node = find(key);
    if (node == nullptr) return fallback;
    const auto* value = node->as_boolean();
    if (value == nullptr)
      at_.fail(node, dotted(key) + ": expected true or false, got " + type_name(*node));
    return value->get();
  }

  // A whole number, or `fallback` when the key is absent.
  int whole_number(std::string_view key, int fallback) const {
    const toml::node* node = find(key);
    if (node == nullptr) return fallback;
    const auto* value = node->as_integer();
    if (value == nullptr || value->get() < 0 || value->get() > (1 << 30)) {
      at_.fail(node, dotted(key) + ": expected a whole number from 0 to 2^30, got " +
                         (value ? std::to_string(value->get()) : type_name(*node)));
    }
    return static_cast<int>(value->get());
  }

  // One of the names of `table`, or `fallback` when the key is absent.
  template <typename Enum, std::size_t N>
  Enum choice(std::string_view key, std::string_view what, const NameTable<Enum, N>& table,
              Enum fallback) const {
    const toml::node* node = find(key);
    return node == nullptr ? fallback : choice_of(*node, dotted(key), what, table, at_);
  }

  // Any number of finite numbers in an array (empty when the key is absent).
  std::vector<double> number_list(std::string_view key) const {
    const toml::node* node = find(key);
    if (node == nullptr) return {};
    const toml::array* list = node->as_array();
    if (list == nullptr) {
      at_.fail(node, dotted(key) + ": expected an array of numbers, got " + type_name(*node));
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < list->size(); ++i) {
      out.push_back(to_number(*list->get(i), dotted(key) + "[" + std::to_string(i) + "]", at_));
    }
    return out;
  }

  // `size` numbers in an array, or `fallback` when the key is absent.
  template <std::size_t size>
  std::array<double, size> numbers(std::string_view key,
                                   const std::array<double, size>& fallback) const {
    const toml::node* node = find(key);
    if (node == nullptr) return fallback;
    const toml::array* list = node->as_array();
    if (list == nullptr || list->size() != size) {
      at_.fail(node, dotted(key) + ": expected an array of " + std::to_string(size) +
                         " numbers, got " +
                         (list ? std::to_string(list->size()) + " entries" : type_name(*node)));
    }
    std::array<double, size> out{};
    for (std::size_t i = 0; i < size; ++i) {
      out[i] = to_number(*list->get(i), dotted(key) + "[" + std::to_string(i) + "]", at_);
    }
    return out;
  }

 private:
  std::string name_;
  const Locator& at_;
  const toml::node* node_;    // the table itself, null when absent
  const toml::table* table_;  // the same, as a table
};

int read_count(const TableReader& geometry) {
  const toml::node& node = geometry.require("count");
  const auto* count = node.as_integer();
  if (count == nullptr) {
    geometry.at().fail(&node, "geometry.count: expected an integer, got " + type_name(node));
  }
  // the range itself is validate()'s; here only what does not even fit an int
  const std::int64_t n = count->get();
  if (n < std::numeric_limits<int>::min() || n > std::numeric_limits<int>::max()) {
    geometry.at().fail(&node, "geometry.count: must be between " + std::to_string(kMinModules) +
                                  " and " + std::to_string(kMaxModules) + " modules, got " +
                                  std::to_string(n));
  }
  return static_cast<int>(n);
}

// β_i in radians from angles_deg, or polar symmetric from 0 when absent.
std::array<double, kMaxModules> read_angles(const TableReader& geometry, int count) {
  const toml::node* node = geometry.find("angles_deg");
  // with a count out of range there is nothing to match (validate() reports the count)
  if (node == nullptr || count < kMinModules || count > kMaxModules) {
    return polar_symmetric_angles(count, 0.0);
  }
  const toml::array* list = node->as_array();
  if (list == nullptr) {
    geometry.at().fail(
        node, "geometry.angles_deg: expected an array of numbers, got " + type_name(*node));
  }
  const auto n = static_cast<std::size_t>(count);
  if (list->size() != n) {
    geometry.at().fail(node, "geometry.angles_deg: expected " + std::to_string(n) +
                                 " angles (one per module, geometry.count = " + std::to_string(n) +
                                 "), got " + std::to_string(list->size()));
  }
  std::array<double, kMaxModules> beta{};
  for (std::size_t i = 0; i < n; ++i) {
    const std::string key = "geometry.angles_deg[" + std::to_string(i) + "]";
    beta[i] = to_number(*list->get(i), key, geometry.at()) * kRadiansPerDegree;
  }
  return beta;
}

Geometry read_geometry(const TableReader& t) {
  Geometry g;
  g.count = read_count(t);
  g.base_radius = t.number("radius");
  g.beta = read_angles(t, g.count);
  g.wheel_radius = t.number("wheel_radius");
  g.caster_offset = t.number("caster_offset");
  return g;
}

MassModel read_mass(const TableReader& t) {
  MassModel m;
  m.wheel = t.number("wheel");
  m.module = t.number("module");
  m.wheel_spin_inertia = t.optional_number("wheel_spin_inertia");
  m.wheel_yaw_inertia = t.optional_number("wheel_yaw_inertia");
  m.module_radius = t.optional_number("module_radius");
  m.module_yaw_inertia = t.optional_number("module_yaw_inertia");
  m.chassis = t.number("chassis", m.chassis);
  m.chassis_yaw_inertia = t.number("chassis_yaw_inertia", m.chassis_yaw_inertia);
  m.chassis_offset = t.numbers("chassis_offset", m.chassis_offset);
  m.com_height = t.optional_number("com_height");
  return m;
}

Limits read_limits(const TableReader& t) {
  Limits l;
  l.steer_rate = t.number("steer_rate", l.steer_rate);
  l.drive_rate = t.number("drive_rate", l.drive_rate);
  l.steer_torque = t.number("steer_torque", l.steer_torque);
  l.drive_torque = t.number("drive_torque", l.drive_torque);
  l.linear_speed = t.number("linear_speed", l.linear_speed);
  l.angular_speed = t.number("angular_speed", l.angular_speed);
  l.linear_acceleration = t.number("linear_acceleration", l.linear_acceleration);
  l.angular_acceleration = t.number("angular_acceleration", l.angular_acceleration);
  l.command_timeout = t.number("command_timeout", l.command_timeout);
  return l;
}

ControllerMode read_mode(const TableReader& t, ControllerMode fallback) {
  const toml::node* node = t.find("mode");
  if (node == nullptr) return fallback;
  const auto* mode = node->as_string();
  if (mode == nullptr) {
    t.at().fail(node, "controller.mode: expected a string, got " + type_name(*node));
  }
  if (const auto known = kControllerModes.find(mode->get())) return *known;
  const std::string message = "controller.mode: unknown mode " + in_quotes(mode->get());
  if (const auto near = nearest(mode->get(), kControllerModes.names())) {
    t.at().fail(node, message + " (did you mean '" + std::string(*near) + "'?)");
  }
  t.at().fail(node, message + " (expected 'kinematic' or 'operational_space')");
}

ControllerGains read_controller(const TableReader& t) {
  ControllerGains c;
  c.mode = read_mode(t, c.mode);
  c.kp = t.number("kp", c.kp);
  c.kv = t.number("kv", c.kv);
  c.pose_gain = t.number("pose_gain", c.pose_gain);
  c.rolling_resistance = t.number("rolling_resistance", c.rolling_resistance);
  c.torque_distribution = t.choice("torque_distribution", "torque distribution",
                                   kTorqueDistributions, c.torque_distribution);
  c.internal_damping = t.number("internal_damping", c.internal_damping);
  c.truss_tensions = t.number_list("truss_tensions");
  return c;
}

// Every table and key of the document is one the schema knows.
void check_known_keys(const toml::table& root, const Locator& at) {
  for (auto&& [key, node] : root) {
    if (contains(kTopLevelKeys, key.str())) continue;
    at.fail(&node, node.is_table() ? unknown_table_message(key.str())
                                   : unknown_key_message(nullptr, key.str()));
  }
  for (const TableSchema& schema : kTables) {
    const toml::node* table_node = node_at(root, schema.name);
    const toml::table* table = table_node ? table_node->as_table() : nullptr;
    if (table == nullptr) continue;  // absent, or not a table (reported by its reader)
    for (auto&& [key, node] : *table) {
      if (!contains(schema.keys, key.str()))
        at.fail(&node, unknown_key_message(&schema, key.str()));
    }
  }
}

Suspension read_suspension(const TableReader& t) {
  Suspension s;
  s.enabled = t.boolean("enabled", s.enabled);
  s.stiffness = t.optional_number("stiffness");
  s.damping = t.optional_number("damping");
  s.travel = t.number("travel", s.travel);
  return s;
}

Sensors read_sensors(const TableReader& t) {
  Sensors s;
  s.steer_counts = t.whole_number("steer_counts", s.steer_counts);
  s.drive_counts = t.whole_number("drive_counts", s.drive_counts);
  return s;
}

// One motor table; a speed in rpm becomes rad/s.
Motor read_motor(const TableReader& t) {
  Motor m;
  m.gear_ratio = t.number("gear_ratio");
  m.stall_torque = t.number("stall_torque");
  m.peak_torque = t.number("peak_torque");
  m.continuous_torque = t.number("continuous_torque");
  m.no_load_speed = rpm_to_rad_per_second(t.number("no_load_speed"));
  m.rotor_inertia = t.number("rotor_inertia");
  m.efficiency = t.number("efficiency");
  m.torque_constant = t.number("torque_constant");
  m.velocity_bandwidth = t.number("velocity_bandwidth");
  return m;
}

// [footprint] polygon = [[x, y], …]: three or more corners in {B}, a convex polygon (either
// way round: kept counter-clockwise).
std::vector<Eigen::Vector2d> read_footprint(const toml::table& root, const Locator& at) {
  const toml::node* table = root.get("footprint");
  if (table == nullptr) return {};
  if (!table->is_table()) at.fail(table, "footprint: expected a table [footprint]");
  const toml::node* polygon = table->as_table()->get("polygon");
  if (polygon == nullptr) at.fail(table, "[footprint]: missing required key 'polygon'");
  return convex_polygon_of(*polygon, "footprint.polygon", robot_key_range("footprint.polygon"), at);
}

Motors read_motors(const toml::table& root, const Locator& at) {
  const TableReader motors(root, "motors", at);
  Motors m;
  m.enabled = motors.boolean("enabled", m.enabled);
  for (const auto& [name, motor] :
       {std::pair{"motors.drive", &m.drive}, std::pair{"motors.steer", &m.steer}}) {
    if (const TableReader t(root, name, at); t.present()) *motor = read_motor(t);
  }
  return m;
}

// [[module]] tables, in index order: each module as built (README.md, Robot files). An angle
// replaces the module's β; the rest are kept as overrides of the nominal h, r, b.
void read_modules(const toml::table& root, const Locator& at, Geometry& g) {
  const toml::node* node = root.get("module");
  // with a count out of range there is nothing to match (validate() reports the count)
  if (node == nullptr || g.count < kMinModules || g.count > kMaxModules) return;
  const toml::array* list = node->as_array();
  if (list == nullptr || !list->is_array_of_tables()) {
    at.fail(node, "module: expected [[module]] tables, one per module in index order, got " +
                      type_name(*node));
  }
  if (static_cast<int>(list->size()) > g.count) {
    at.fail(node, "module: " + std::to_string(list->size()) +
                      " [[module]] tables, but the robot has " + std::to_string(g.count) +
                      " modules (geometry.count)");
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::table& t = *list->get(i)->as_table();
    const std::string name = "module[" + std::to_string(i) + "]";
    ModuleOverride& o = g.modules[i];
    for (auto&& [key, value] : t) {
      const std::string k(key.str());
      if (!contains(kModuleKeys, k)) {
        std::string message = "unknown key " + in_quotes(k) + " in [[module]]";
        if (const auto near = nearest(k, kModuleKeys)) {
          message += " (did you mean '" + std::string(*near) + "'?)";
        } else {
          message += " (known keys: " + join(kModuleKeys) + ")";
        }
        at.fail(&value, message);
      }
      const double v = to_number(value, name + "." + k, at);
      if (const std::string problem = range_problem(v, robot_key_range("module." + k));
          !problem.empty()) {
        at.fail(&value, name + "." + k + ": " + problem);
      }
      if (k == "angle_deg") {
        g.beta[i] = v * kRadiansPerDegree;
      } else if (k == "radius") {
        o.base_radius = v;
      } else if (k == "wheel_radius") {
        o.wheel_radius = v;
      } else if (k == "caster_offset") {
        o.caster_offset = v;
      } else {
        o.steer_offset = v * kRadiansPerDegree;
      }
    }
  }
}

RobotParams to_params(const toml::table& root, const Locator& at) {
  RobotParams params;
  params.name = read_name(root, at);
  params.geometry = read_geometry(TableReader(root, "geometry", at));
  read_modules(root, at, params.geometry);
  params.mass = read_mass(TableReader(root, "mass", at));
  params.limits = read_limits(TableReader(root, "limits", at));
  params.controller = read_controller(TableReader(root, "controller", at));
  params.suspension = read_suspension(TableReader(root, "suspension", at));
  params.sensors = read_sensors(TableReader(root, "sensors", at));
  params.motors = read_motors(root, at);
  params.footprint = read_footprint(root, at);
  return params;
}

// The node a dotted key ("geometry.radius", "motors.drive.gear_ratio") names; else the
// innermost table on its path that exists; else null.
const toml::node* node_for_key(const toml::table& root, std::string_view key) {
  // "module[i].key": the key in the i-th [[module]] table, else that table
  if (key.starts_with("module[")) {
    const std::size_t close = key.find(']');
    const toml::node* list = root.get("module");
    const toml::array* tables = list ? list->as_array() : nullptr;
    std::size_t i = 0;
    const auto [end, error] = std::from_chars(key.data() + 7, key.data() + close, i);
    const toml::node* table = tables && error == std::errc() ? tables->get(i) : nullptr;
    if (table == nullptr) return list;
    if (close + 1 < key.size() && table->is_table()) {
      if (const toml::node* value = table->as_table()->get(key.substr(close + 2))) return value;
    }
    return table;
  }
  for (;;) {
    if (const toml::node* node = node_at(root, key)) return node;
    const std::size_t dot = key.rfind('.');
    if (dot == std::string_view::npos) return nullptr;
    key = key.substr(0, dot);
  }
}

// The first problem validate() (or the damping check) finds, at the line of the key it names.
void check_params(const RobotParams& params, const toml::table& root, const Locator& at) {
  std::vector<ParamProblem> problems = validate(params);
  // every number in range, the base's inertia must still be one a controller can invert (the
  // ranges' extremes together could make it singular)
  if (problems.empty()) {
    const Eigen::Matrix3d inertia = task_space_inertia(params, parallel_steer(params, 0.0));
    if (!inertia.allFinite() || Eigen::LLT<Eigen::Matrix3d>(inertia).info() != Eigen::Success ||
        inertia.diagonal().minCoeff() < 1e-9 * inertia.diagonal().maxCoeff()) {
      problems.push_back({"mass",
                          "the base's inertia (Λ_aug) cannot be inverted with these "
                          "masses and inertias: give the base some mass in every direction"});
    }
  }
  // the damping at the default physics rate (a script at another rate is checked when it runs)
  if (problems.empty()) {
    if (auto damping = internal_damping_problem(params, kDefaultPhysicsStep))
      problems.push_back(std::move(*damping));
  }
  if (problems.empty()) return;
  const ParamProblem& first = problems.front();
  // caused by modules: the last [[module]] table among them that moves or resizes its module
  const toml::array* tables = root.get("module") ? root.get("module")->as_array() : nullptr;
  for (auto i = first.modules.rbegin(); tables != nullptr && i != first.modules.rend(); ++i) {
    const toml::node* table = tables->get(static_cast<std::size_t>(*i));
    const toml::table* keys = table ? table->as_table() : nullptr;
    if (keys == nullptr) continue;
    for (const char* key : {"angle_deg", "radius", "wheel_radius", "caster_offset"}) {
      if (const toml::node* value = keys->get(key)) {
        at.fail(value, "module[" + std::to_string(*i) + "]." + key + ": " + first.message);
      }
    }
  }
  at.fail(node_for_key(root, first.key), first.key + ": " + first.message);
}

// ---- --set overrides

struct OverrideTarget {
  std::string table;  // empty for the top-level `name`
  std::string key;
};

// "section.key" (or "name", or "section.table.key" for a table inside a table) checked against
// the schema.
OverrideTarget parse_override_key(const std::string& path, const std::string& label) {
  if (path.empty()) throw InputError(label, 0, "expected section.key=value");
  const std::size_t dot = path.rfind('.');
  if (dot == std::string::npos) {
    if (path == "name") return {"", path};
    if (find_schema(path) != nullptr) {
      throw InputError(label, 0, "[" + path + "] is a table: use --set " + path + ".<key>=value");
    }
    throw InputError(label, 0, unknown_key_message(nullptr, path));
  }
  OverrideTarget target{path.substr(0, dot), path.substr(dot + 1)};
  const TableSchema* schema = find_schema(target.table);
  if (schema == nullptr) throw InputError(label, 0, unknown_table_message(target.table));
  if (find_schema(path) != nullptr) {
    throw InputError(label, 0, "[" + path + "] is a table: use --set " + path + ".<key>=value");
  }
  if (!contains(schema->keys, target.key)) {
    throw InputError(label, 0, unknown_key_message(schema, target.key));
  }
  return target;
}

// `key = value` parsed as TOML, so the value node carries `label` as its source. A bare word that
// is not a TOML value (operational_space) is taken as a string.
toml::table parse_override_value(const std::string& key, const std::string& value,
                                 const std::string& label) {
  toml::table parsed;
  try {
    parsed = toml::parse(key + " = " + value, label);
  } catch (const toml::parse_error& e) {
    if (is_bare_word(value)) return parse_override_value(key, "\"" + value + "\"", label);
    throw InputError(label, 0,
                     "invalid value " + in_quotes(value) + ": " + printable(e.description()));
  }
  if (parsed.size() != 1 || !parsed.contains(key)) {
    throw InputError(label, 0, "expected a single TOML value after '='");
  }
  return parsed;
}

// The document's table `name` (dotted for a table inside a table), created when absent.
toml::table& table_for_override(toml::table& root, const std::string& name, const Locator& at) {
  toml::table* table = &root;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = name.find('.', start);
    const std::string part = name.substr(start, dot - start);
    toml::node* node = table->get(part);
    if (node == nullptr) node = &table->insert(part, toml::table{}).first->second;
    table = node->as_table();
    if (table == nullptr) {
      at.fail(node, name.substr(0, dot) + ": expected a table, got " + type_name(*node));
    }
    if (dot == std::string::npos) return *table;
    start = dot + 1;
  }
}

void apply_override(toml::table& root, const std::string& text, const Locator& at) {
  const std::string label = "--set " + printable(text);
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) throw InputError(label, 0, "expected section.key=value");
  const OverrideTarget target = parse_override_key(trim(text.substr(0, eq)), label);
  toml::table parsed = parse_override_value(target.key, trim(text.substr(eq + 1)), label);
  toml::table& table = target.table.empty() ? root : table_for_override(root, target.table, at);
  // moving (not copying) keeps the node's source, i.e. the label
  table.insert_or_assign(target.key, std::move(*parsed.get(target.key)));
}

}  // namespace

RobotParams parse_robot_toml(std::string_view text, const std::string& source_name,
                             const std::vector<std::string>& overrides) {
  const Locator at(source_name);
  toml::table root = parse_document(text, source_name);
  for (const std::string& override_text : overrides) apply_override(root, override_text, at);
  check_known_keys(root, at);
  RobotParams params = to_params(root, at);
  check_params(params, root, at);
  return params;
}

std::string robot_toml_with_overrides(std::string_view text, const std::string& source_name,
                                      const std::vector<std::string>& overrides) {
  (void)parse_robot_toml(text, source_name, overrides);  // the same checks
  const Locator at(source_name);
  toml::table root = parse_document(text, source_name);
  for (const std::string& override_text : overrides) apply_override(root, override_text, at);
  std::ostringstream out;
  out << root << '\n';
  return out.str();
}

std::string read_robot_text(const std::filesystem::path& path) {
  return read_text_file(path, path.string(), "robot file");
}

RobotParams load_robot_file(const std::filesystem::path& path,
                            const std::vector<std::string>& overrides) {
  return parse_robot_toml(read_robot_text(path), path.string(), overrides);
}

std::filesystem::path resolve_robot_path(const std::string& name_or_path,
                                         const std::filesystem::path& relative_to) {
  return resolve_asset_path("robots", name_or_path, relative_to);
}

}  // namespace omnicaster
