#include "app/files/demo_script.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <span>
#include <stdexcept>
#include <system_error>
#include <tuple>
#include <utility>

#include <toml++/toml.h>

#include "app/files/robot_file.hpp"
#include "app/files/toml_helpers.hpp"
#include "app/files/trajectory_file.hpp"
#include "core/base/units.hpp"
#include "core/model/motion_ranges.hpp"

namespace omnicaster {
namespace {

using namespace toml_helpers;  // the parsers' shared helpers

// ---- the schema (documented in assets/demos/tour.toml)

constexpr std::array<std::string_view, 10> kTopLevelKeys = {
    "robot",      "plant", "world",      "duration", "physics_rate",
    "controller", "event", "trajectory", "sample",   "steer_deg"};
constexpr std::array<std::string_view, 12> kEventKeys = {
    "t",     "twist",  "frame",  "waypoint",   "controller", "set",
    "reset", "camera", "panels", "screenshot", "caption",    "fault"};
// the event keys that do something (`t` says when, `frame` qualifies `twist`)
constexpr std::array<std::string_view, 10> kActionKeys = {
    "twist",  "waypoint", "controller", "set",     "reset",
    "camera", "panels",   "screenshot", "caption", "fault"};
constexpr std::array<std::string_view, 2> kFaultKeys = {"drive", "steer"};
constexpr std::int64_t kMinPhysicsRate = 100;    // [Hz]
constexpr std::int64_t kMaxPhysicsRate = 10000;  // [Hz]
constexpr std::size_t kMaxCaptionLength = 200;   // characters (UTF-8 code points)
constexpr std::size_t kMaxFileNameLength = 255;  // bytes, the usual file-system limit

// ---- message text

// "'a' or 'b'", "'a', 'b' or 'c'".
std::string unknown_top_level_key_message(std::string_view key) {
  const std::string message = "unknown key " + in_quotes(key);
  std::string hint = " (known keys: " + join(kTopLevelKeys) + ")";
  if (contains(kEventKeys, key)) hint = " (it belongs in an [[event]])";
  return message + did_you_mean_or(key, kTopLevelKeys, hint);
}

std::string unknown_event_key_message(std::string_view key) {
  const std::string message = "unknown key " + in_quotes(key) + " in [[event]]";
  std::string hint = " (known keys: " + join(kEventKeys) + ")";
  if (contains(kTopLevelKeys, key)) hint = " (top-level keys go before the first [[event]])";
  return message + did_you_mean_or(key, kEventKeys, hint);
}

bool has_control_character(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (u < 0x20 || u == 0x7f) return true;
    // C1 controls U+0080..U+009F, in UTF-8 0xc2 0x80..0x9f
    if (u == 0xc2 && i + 1 < text.size()) {
      const auto next = static_cast<unsigned char>(text[i + 1]);
      if (next >= 0x80 && next <= 0x9f) return true;
    }
  }
  return false;
}

// UTF-8 code points (every byte that does not continue a sequence).
std::size_t character_count(std::string_view text) {
  return static_cast<std::size_t>(std::ranges::count_if(
      text, [](char c) { return (static_cast<unsigned char>(c) & 0xc0) != 0x80; }));
}

// ---- TOML text, written exactly

// A `set` value as TOML text; none for what a robot file cannot hold (tables, dates, times).
std::optional<std::string> value_text(const toml::node& node) {
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return float_text(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* s = node.as_string()) return toml_string(s->get());
  if (const auto* list = node.as_array()) {
    std::string out = "[";
    for (const toml::node& element : *list) {
      const std::optional<std::string> text = value_text(element);
      if (!text) return std::nullopt;
      out += (out.size() > 1 ? ", " : "") + *text;
    }
    return out + "]";
  }
  return std::nullopt;
}

// ---- reading values

// The keys of `table` in the order of the file (toml++ keeps them sorted by name).
struct Entry {
  std::string_view key;
  const toml::node* node;
};
std::vector<Entry> in_file_order(const toml::table& table) {
  std::vector<std::tuple<std::uint32_t, std::uint32_t, Entry>> placed;
  for (auto&& [key, node] : table) {
    placed.emplace_back(key.source().begin.line, key.source().begin.column,
                        Entry{key.str(), &node});
  }
  std::ranges::stable_sort(placed, [](const auto& a, const auto& b) {
    return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
  });
  std::vector<Entry> entries;
  for (const auto& p : placed) entries.push_back(std::get<2>(p));
  return entries;
}

// Three numbers, each within its physical range; `names` lists them for messages ("vx, vy, w").
Eigen::Vector3d triple_of(const toml::node& node, const std::string& key, std::string_view names,
                          const std::array<PhysicalRange, 3>& ranges, const Locator& at) {
  const toml::array* list = node.as_array();
  const std::string expected = "3 numbers (" + std::string(names) + ")";
  if (list == nullptr) {
    at.fail(&node, key + ": expected an array of " + expected + ", got " + type_name(node));
  }
  if (list->size() != 3) {
    at.fail(&node, key + ": expected " + expected + ", got " + std::to_string(list->size()));
  }
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string name = key + "[" + std::to_string(i) + "]";
    v[static_cast<Eigen::Index>(i)] = to_number(*list->get(i), name, at);
    if (const std::string problem = range_problem(v[static_cast<Eigen::Index>(i)], ranges[i]);
        !problem.empty()) {
      at.fail(list->get(i), name + ": " + problem);
    }
  }
  return v;
}

// What is wrong with a screenshot file name, if anything. Scripts may come from someone else:
// only a plain name inside the output folder is allowed.
std::optional<std::string> screenshot_problem(const std::string& name) {
  if (name.empty()) return "the file name is empty";
  if (has_control_character(name)) return "must not contain control characters";
  if (name.front() == '/' || std::filesystem::path(name).is_absolute()) {
    return "must be a plain file name, not an absolute path";
  }
  if (name.find_first_of("/\\") != std::string::npos) {
    return "must be a plain file name, without '/' or '\\'";
  }
  if (name.find("..") != std::string::npos) return "must not contain '..'";
  if (!name.ends_with(".png")) return "must end in '.png'";
  if (name == ".png") return "needs a name before '.png'";
  if (name.size() > kMaxFileNameLength) {
    return "must be at most " + std::to_string(kMaxFileNameLength) + " bytes long";
  }
  return std::nullopt;
}

// ---- events

// What the events read so far leave for the next one.
struct EventContext {
  EventContext(const Locator& locator, const DemoScript& demo)
      : at(locator), script(demo), duration(demo.duration) {}

  const Locator& at;
  const DemoScript& script;  // its robot file's text checks every `set`
  double duration;
  std::optional<double> previous_t;
  std::vector<std::string> overrides;           // every `set` so far, in order
  std::map<std::string, int> screenshot_lines;  // name → line of the event writing it
};

double read_time(const toml::table& event, const EventContext& ctx) {
  const toml::node* node = event.get("t");
  if (node == nullptr) ctx.at.fail(&event, "missing required key 't' in [[event]]");
  const double t = to_number(*node, "t", ctx.at);
  if (t < 0) ctx.at.fail(node, "t: must be >= 0, got " + exact_text(t));
  if (t > ctx.duration) {
    ctx.at.fail(node, "t: " + exact_text(t) + " is past the end of the script (duration = " +
                          exact_text(ctx.duration) + ")");
  }
  if (ctx.previous_t && t < *ctx.previous_t) {
    ctx.at.fail(node, "t: " + exact_text(t) + " is before the previous event's t = " +
                          exact_text(*ctx.previous_t) + " (events must be in time order)");
  }
  return t;
}

// One `set` entry: its dotted key and value node.
struct SetEntry {
  std::string key;
  const toml::node* value;
};

// Inline tables nested in `set` ({ controller = { kv = 5 } }) name dotted keys.
void flatten_set(const toml::table& table, const std::string& prefix, std::vector<SetEntry>& out) {
  for (const Entry& e : in_file_order(table)) {
    const std::string key = prefix.empty() ? std::string(e.key) : prefix + "." + std::string(e.key);
    if (const toml::table* nested = e.node->as_table()) {
      flatten_set(*nested, key, out);
    } else {
      out.push_back({key, e.node});
    }
  }
}

// The overrides "section.key=value" of a `set`, checked by loading the robot file with them.
std::vector<std::string> read_set(const toml::node& node, EventContext& ctx) {
  const Locator& at = ctx.at;
  const toml::table* table = node.as_table();
  if (table == nullptr) {
    at.fail(&node,
            "set: expected an inline table of \"section.key\" = value, got " + type_name(node));
  }
  std::vector<SetEntry> entries;
  flatten_set(*table, "", entries);
  if (entries.empty()) at.fail(&node, "set: expected at least one \"section.key\" = value");

  std::vector<std::string> overrides;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const SetEntry& e = entries[i];
    const bool plain = !e.key.empty() && std::ranges::none_of(e.key, [](char c) {
      return c == '=' || static_cast<unsigned char>(c) <= ' ' || c == 0x7f;
    });
    if (!plain) at.fail(e.value, "set: " + in_quotes(e.key) + " is not a section.key name");
    for (std::size_t j = 0; j < i; ++j) {
      if (entries[j].key == e.key) at.fail(e.value, "set: " + in_quotes(e.key) + " is given twice");
    }
    const std::optional<std::string> text = value_text(*e.value);
    if (!text) {
      at.fail(e.value, "set: " + e.key + ": expected a number, string, boolean or array, got " +
                           type_name(*e.value));
    }
    overrides.push_back(e.key + "=" + *text);
  }

  // the robot file with every override so far must still load
  std::vector<std::string> all = ctx.overrides;
  all.insert(all.end(), overrides.begin(), overrides.end());
  try {
    (void)script_robot(ctx.script, all);
  } catch (const InputError& e) {
    for (std::size_t i = 0; i < entries.size(); ++i) {
      if (e.file() == "--set " + printable(overrides[i])) {
        at.fail(entries[i].value, "set: " + e.message());
      }
    }
    at.fail(&node, "set: the robot file no longer loads: " + std::string(e.what()));
  }

  ctx.overrides = std::move(all);
  return overrides;
}

PanelVisibility read_panels(const toml::node& node, const Locator& at) {
  const toml::array* list = node.as_array();
  if (list == nullptr) {
    at.fail(&node, "panels: expected an array of panel names, got " + type_name(node));
  }
  std::array<std::string_view, kPanels.size()> names{};
  std::ranges::transform(kPanels, names.begin(), &PanelName::name);
  PanelVisibility panels = PanelVisibility::none();
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::node& element = *list->get(i);
    const std::string key = "panels[" + std::to_string(i) + "]";
    const PanelName& panel = *find_panel(choice_of(element, key, "panel", names, at));
    if (panels.*panel.shown) {
      at.fail(&element, key + ": " + in_quotes(panel.name) + " is listed twice");
    }
    panels.*panel.shown = true;
  }
  return panels;
}

std::string read_screenshot(const toml::node& node, EventContext& ctx, int event_line) {
  const std::string& name = string_of(node, "screenshot", ctx.at);
  if (const auto problem = screenshot_problem(name)) {
    ctx.at.fail(&node, "screenshot: " + *problem + ", got " + in_quotes(name));
  }
  const auto [it, inserted] = ctx.screenshot_lines.emplace(name, event_line);
  if (!inserted) {
    ctx.at.fail(&node, "screenshot: " + in_quotes(name) + " is written twice (also at line " +
                           std::to_string(it->second) + ")");
  }
  return name;
}

std::string read_caption(const toml::node& node, const Locator& at) {
  const std::string& caption = string_of(node, "caption", at);
  if (has_control_character(caption)) {
    at.fail(&node, "caption: must not contain control characters (one line of text)");
  }
  if (const std::size_t n = character_count(caption); n > kMaxCaptionLength) {
    at.fail(&node, "caption: longer than " + std::to_string(kMaxCaptionLength) +
                       " characters (got " + std::to_string(n) + ")");
  }
  return caption;
}

// `fault = { drive = [MODULE, FACTOR], steer = [MODULE, DEG] }`; the module must exist (the
// robot's count is checked when the run starts, since a `set` may change it).
void read_fault(const toml::node& node, ScriptEvent& event, const Locator& at) {
  const toml::table* table = node.as_table();
  if (table == nullptr) {
    at.fail(&node,
            "fault: expected a table { drive = [MODULE, FACTOR], steer = [MODULE, DEG] }, "
            "got " +
                type_name(node));
  }
  if (table->empty())
    at.fail(&node, "fault: give drive = [MODULE, FACTOR] or steer = [MODULE, DEG]");
  for (auto&& [key, value] : *table) {
    if (!contains(kFaultKeys, key.str())) {
      at.fail(&value, "fault: unknown key " + in_quotes(key.str()) +
                          did_you_mean_or(key.str(), kFaultKeys, " (expected 'drive' or 'steer')"));
    }
    const std::string name = "fault." + std::string(key.str());
    const toml::array* pair = value.as_array();
    if (pair == nullptr || pair->size() != 2) {
      at.fail(&value, name + ": expected [MODULE, " + (key.str() == "drive" ? "FACTOR" : "DEG") +
                          "], got " +
                          (pair ? std::to_string(pair->size()) + " entries" : type_name(value)));
    }
    const toml::value<std::int64_t>* module = pair->get(0)->as_integer();
    if (module == nullptr || module->get() < 0 || module->get() >= kMaxModules) {
      at.fail(pair->get(0),
              name + "[0]: expected a module index from 0 to " + std::to_string(kMaxModules - 1));
    }
    const double amount = to_number(*pair->get(1), name + "[1]", at);
    const std::string range =
        key.str() == "drive" ? drive_fault_problem(amount) : steer_fault_problem(amount);
    if (!range.empty()) at.fail(pair->get(1), name + "[1]: " + range);
    const int k = static_cast<int>(module->get());
    if (key.str() == "drive") {
      event.drive_fault = DriveFault{k, amount};
    } else {
      event.steer_fault = SteerFault{k, deg_to_rad(amount)};
    }
  }
}

ScriptEvent read_event(const toml::table& table, EventContext& ctx) {
  const Locator& at = ctx.at;
  for (const Entry& e : in_file_order(table)) {
    if (!contains(kEventKeys, e.key)) at.fail(e.node, unknown_event_key_message(e.key));
  }
  ScriptEvent event;
  event.line = line_of(table);
  event.t = read_time(table, ctx);

  // motion: a twist (in either frame) or a waypoint
  const toml::node* twist = table.get("twist");
  const toml::node* waypoint = table.get("waypoint");
  if (twist != nullptr)
    event.twist = triple_of(*twist, "twist", "vx, vy, w",
                            {kLinearSpeedRange, kLinearSpeedRange, kAngularSpeedRange}, at);
  if (const toml::node* frame = table.get("frame")) {
    if (twist == nullptr) at.fail(frame, "frame: only allowed together with 'twist'");
    event.frame = choice_of(*frame, "frame", "frame", kTwistFrames, at);
  }
  if (waypoint != nullptr) {
    const Eigen::Vector3d w = triple_of(*waypoint, "waypoint", "x, y, theta_deg",
                                        {kPositionRange, kPositionRange, kHeadingRange}, at);
    event.waypoint = Pose2(w.x(), w.y(), deg_to_rad(w.z()));
  }
  if (twist != nullptr && waypoint != nullptr) {
    const bool waypoint_later = line_of(*waypoint) >= line_of(*twist);
    at.fail(waypoint_later ? waypoint : twist,
            "twist and waypoint in one event: both command the motion, give each its own event");
  }

  // the rest
  if (const toml::node* mode = table.get("controller")) {
    event.controller = choice_of(*mode, "controller", "mode", kControllerModes, at);
  }
  if (const toml::node* set = table.get("set")) event.set = read_set(*set, ctx);
  if (const toml::node* reset = table.get("reset")) {
    const toml::value<bool>* value = reset->as_boolean();
    if (value == nullptr) at.fail(reset, "reset: expected true, got " + type_name(*reset));
    if (!value->get()) at.fail(reset, "reset: only 'true' means something (leave the key out)");
    event.reset = true;
  }
  if (const toml::node* camera = table.get("camera")) {
    event.camera = choice_of(*camera, "camera", "camera", kCameraModes, at);
  }
  if (const toml::node* panels = table.get("panels")) event.panels = read_panels(*panels, at);
  if (const toml::node* shot = table.get("screenshot")) {
    event.screenshot = read_screenshot(*shot, ctx, event.line);
  }
  if (const toml::node* caption = table.get("caption")) event.caption = read_caption(*caption, at);
  if (const toml::node* fault = table.get("fault")) read_fault(*fault, event, at);

  if (std::ranges::none_of(kActionKeys,
                           [&](std::string_view key) { return table.contains(key); })) {
    at.fail(&table, "[[event]] without an action (give one of: " + join(kActionKeys) + ")");
  }
  return event;
}

std::vector<ScriptEvent> read_events(const toml::table& root, EventContext& ctx) {
  const toml::node* node = root.get("event");
  if (node == nullptr) return {};
  const toml::array* list = node->as_array();
  if (list == nullptr) {
    ctx.at.fail(node, "event: expected an array of tables ([[event]]), got " + type_name(*node));
  }
  std::vector<ScriptEvent> events;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::node& element = *list->get(i);
    const toml::table* table = element.as_table();
    if (table == nullptr) {
      ctx.at.fail(&element,
                  "event[" + std::to_string(i) + "]: expected a table, got " + type_name(element));
    }
    events.push_back(read_event(*table, ctx));
    ctx.previous_t = events.back().t;
  }
  return events;
}

// ---- the trajectory

// [[sample]] tables or a `trajectory` file, instead of motion events.
void read_trajectory(const toml::table& root, const Locator& at,
                     const std::filesystem::path& script_dir, DemoScript& script) {
  const toml::node* file = root.get("trajectory");
  const toml::node* tables = root.get("sample");
  if (file == nullptr && tables == nullptr) return;
  if (file != nullptr && tables != nullptr) {
    at.fail(line_of(*tables) > line_of(*file) ? tables : file,
            "a trajectory as [[sample]] tables and as a file: give one");
  }
  for (const ScriptEvent& e : script.events) {
    if (e.twist || e.waypoint || e.reset) {
      throw InputError(script.source, e.line,
                       std::string(e.twist      ? "twist"
                                   : e.waypoint ? "waypoint"
                                                : "reset") +
                           ": the script has a trajectory, which is the motion (give motion "
                           "events or a trajectory)");
    }
  }
  if (tables != nullptr) {
    script.trajectory = read_sample_tables(*tables, at, script.duration);
    return;
  }
  const std::string& name = string_of(*file, "trajectory", at);
  const std::filesystem::path path =
      std::filesystem::absolute(script_dir / name).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    at.fail(file, "trajectory: no file " + in_quotes(path.string()));
  }
  script.trajectory = load_trajectory_csv(path, script.duration);
  script.trajectory_path = path;
}

// ---- the top level

double read_duration(const toml::table& root, const Locator& at) {
  const toml::node* node = root.get("duration");
  if (node == nullptr) at.fail(nullptr, "missing required key 'duration'");
  const double duration = to_number(*node, "duration", at);
  if (!(duration > 0 && duration <= kMaxScriptDuration)) {
    at.fail(node, "duration: must be > 0 and <= " + exact_text(kMaxScriptDuration) + " s, got " +
                      exact_text(duration));
  }
  return duration;
}

int read_physics_rate(const toml::table& root, int fallback, const Locator& at) {
  const toml::node* node = root.get("physics_rate");
  if (node == nullptr) return fallback;
  const auto* rate = node->as_integer();
  if (rate == nullptr) {
    at.fail(node, "physics_rate: expected an integer, got " + type_name(*node));
  }
  if (rate->get() < kMinPhysicsRate || rate->get() > kMaxPhysicsRate) {
    at.fail(node, "physics_rate: must be between " + std::to_string(kMinPhysicsRate) + " and " +
                      std::to_string(kMaxPhysicsRate) + " Hz, got " + std::to_string(rate->get()));
  }
  return static_cast<int>(rate->get());
}

// ---- writing

std::string triple_text(double a, double b, double c) {
  return "[" + float_text(a) + ", " + float_text(b) + ", " + float_text(c) + "]";
}

// "section.key=value" → `"section.key" = <canonical value>`.
std::string set_entry_text(const std::string& entry) {
  const std::size_t eq = entry.find('=');
  if (eq == std::string::npos || trim(entry.substr(0, eq)).empty()) {
    throw std::invalid_argument("format_demo_script: set entry " + in_quotes(entry) +
                                " is not section.key=value");
  }
  const std::string key = trim(entry.substr(0, eq));
  const std::string value = trim(entry.substr(eq + 1));
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    // a bare word (operational_space) is a string, as for --set
    if (is_bare_word(value)) parsed = toml::table{{"v", value}};
  }
  const toml::node* node = parsed.get("v");
  const std::optional<std::string> text =
      node != nullptr && parsed.size() == 1 ? value_text(*node) : std::nullopt;
  if (!text) {
    throw std::invalid_argument("format_demo_script: set entry " + in_quotes(entry) +
                                " has no single TOML value");
  }
  return toml_string(key) + " = " + *text;
}

}  // namespace

// The robot file named by the script exists and is a file (a device such as /dev/zero would
// never finish reading); its own problems are load_robot_file()'s.
void check_robot_exists(const std::string& robot, const std::filesystem::path& path,
                        const std::string& source, int line, const std::string& key) {
  using namespace toml_helpers;
  const auto fail = [&](const std::string& message) { throw InputError(source, line, message); };
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status)) {
    if (std::filesystem::is_regular_file(status)) return;
    fail(key + ": " + in_quotes(path.string()) + " is not a file");
  }
  if (!is_asset_name(robot)) fail(key + ": no robot file " + in_quotes(path.string()));
  // a bare name: suggest one of the shipped robots
  const std::vector<std::string> names = asset_names(path.parent_path());
  const std::vector<std::string_view> known(names.begin(), names.end());
  fail(key + ": unknown robot " + in_quotes(robot) +
       did_you_mean_or(robot, known, " (known robots: " + join(known) + ")"));
}

DemoScript parse_demo_script(std::string_view text, const std::string& source_name,
                             const std::filesystem::path& script_dir,
                             const std::string& robot_override) {
  const Locator at(source_name);
  const toml::table root = parse_document(text, source_name);
  for (const Entry& e : in_file_order(root)) {
    if (!contains(kTopLevelKeys, e.key)) at.fail(e.node, unknown_top_level_key_message(e.key));
  }

  DemoScript script;
  script.source = source_name;
  // the robot, which must load
  const toml::node* robot_node = root.get("robot");
  if (robot_node == nullptr) at.fail(nullptr, "missing required key 'robot'");
  const std::string& robot = string_of(*robot_node, "robot", at);
  script.robot_path = resolve_robot_path(robot, script_dir);
  if (!robot_override.empty()) {
    script.robot_path = resolve_robot_path(robot_override);
    if (!std::filesystem::is_regular_file(script.robot_path)) {
      const std::vector<std::string> names = asset_names(script.robot_path.parent_path());
      const std::vector<std::string_view> known(names.begin(), names.end());
      throw InputError(
          "--robot", 0,
          is_asset_name(robot_override)
              ? "unknown robot " + in_quotes(robot_override) +
                    did_you_mean_or(robot_override, known, " (known robots: " + join(known) + ")")
              : "no robot file " + in_quotes(script.robot_path.string()));
    }
  }
  script.duration = read_duration(root, at);
  script.physics_rate = read_physics_rate(root, script.physics_rate, at);
  const toml::node* mode = root.get("controller");
  if (mode != nullptr)
    script.controller = choice_of(*mode, "controller", "mode", kControllerModes, at);
  if (robot_override.empty())
    check_robot_exists(robot, script.robot_path, source_name, line_of(*robot_node), "robot");
  script.robot_text = read_robot_text(script.robot_path);
  const RobotParams params = script_robot(script, {});
  // the base as built, when it is not what the robot file says
  if (const toml::node* plant_node = root.get("plant")) {
    const std::string& plant = string_of(*plant_node, "plant", at);
    const std::filesystem::path path = resolve_robot_path(plant, script_dir);
    check_robot_exists(plant, path, source_name, line_of(*plant_node), "plant");
    use_plant_file(script, path, source_name, line_of(*plant_node), "plant");
  }
  if (mode == nullptr) script.controller = params.controller.mode;
  // the world, which must load and leave the start pose clear
  const toml::node* world_node = root.get("world");
  if (world_node != nullptr) script.world_name = string_of(*world_node, "world", at);
  script.world = load_world(script.world_name, script_dir, source_name,
                            world_node ? line_of(*world_node) : 0, "world");
  if (script.world_name.find('/') != std::string::npos || script.world_name.ends_with(".toml")) {
    // a path: kept absolute, so that a recording of this run names the same file from anywhere
    script.world_name = std::filesystem::absolute(resolve_world_path(script.world_name, script_dir))
                            .lexically_normal()
                            .string();
  }
  check_start_clear(script.world, params);
  if (const toml::node* steer = root.get("steer_deg")) {
    for (const double angle :
         numbers_of(*steer, "steer_deg", static_cast<std::size_t>(params.geometry.count),
                    "one steer angle per module [deg]", kSteerAngleRange, at)) {
      script.start_steer.push_back(deg_to_rad(angle));
    }
  }

  EventContext ctx(at, script);
  script.events = read_events(root, ctx);
  read_trajectory(root, at, script_dir, script);
  return script;
}

RobotParams script_robot(const DemoScript& script, const std::vector<std::string>& overrides) {
  return parse_robot_toml(script.robot_text, script.robot_path.string(), overrides);
}

void use_plant_file(DemoScript& script, const std::filesystem::path& path,
                    const std::string& source, int line, const std::string& field) {
  script.plant_path = std::filesystem::absolute(path).lexically_normal();
  script.plant_text = read_robot_text(script.plant_path);
  const RobotParams plant = script_plant(script, {});
  const int modules = script_robot(script, {}).geometry.count;
  if (plant.geometry.count != modules) {
    throw InputError(source, line,
                     (field.empty() ? "" : field + ": ") + "the plant " +
                         script.plant_path.string() + " has " +
                         std::to_string(plant.geometry.count) + " modules, the robot " +
                         std::to_string(modules) + " (one base, two descriptions)");
  }
}

void use_plant(DemoScript& script, const std::string& name_or_path) {
  const std::filesystem::path path = resolve_robot_path(name_or_path);
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError("--plant", 0, "no robot file " + path.string());
  }
  use_plant_file(script, path, "--plant", 0, "");
  check_start_clear(script.world, script_plant(script, {}));
}

RobotParams script_plant(const DemoScript& script, const std::vector<std::string>& overrides) {
  if (script.plant_text.empty()) return script_robot(script, overrides);
  return parse_robot_toml(script.plant_text, script.plant_path.string(), overrides);
}

void use_world(DemoScript& script, const std::string& name_or_path) {
  script.world = load_world(name_or_path, {}, "--world", 0, "");
  const bool is_path =
      name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".toml");
  script.world_name =
      is_path ? std::filesystem::absolute(name_or_path).lexically_normal().string() : name_or_path;
  check_start_clear(script.world, script_robot(script, {}));
}

DemoScript load_demo_script(const std::filesystem::path& path, const std::string& robot_override) {
  const std::string name = path.string();
  return parse_demo_script(read_text_file(path, name, "demo script"), name, path.parent_path(),
                           robot_override);
}

std::string format_demo_script(const DemoScript& script, const std::string& robot_field) {
  std::string out;
  out += "robot = " + toml_string(robot_field) + "\n";
  if (!script.plant_text.empty())
    out += "plant = " + toml_string(script.plant_path.string()) + "\n";
  if (script.world_name != "flat") out += "world = " + toml_string(script.world_name) + "\n";
  out += "duration = " + float_text(script.duration) + "\n";
  out += "physics_rate = " + std::to_string(script.physics_rate) + "\n";
  out += "controller = " + toml_string(kControllerModes.name(script.controller)) + "\n";
  if (!script.start_steer.empty()) {
    std::string angles;
    for (const double a : script.start_steer) {
      angles += (angles.empty() ? "" : ", ") + float_text(degrees_for(a));
    }
    out += "steer_deg = [" + angles + "]\n";
  }
  if (!script.trajectory_path.empty()) {
    out += "trajectory = " + toml_string(script.trajectory_path.string()) + "\n";
  }
  for (const ScriptEvent& e : script.events) {
    out += "\n[[event]]\nt = " + float_text(e.t) + "\n";
    if (e.twist) {
      out += "twist = " + triple_text(e.twist->x(), e.twist->y(), e.twist->z()) + "\n";
      out += "frame = " + toml_string(kTwistFrames.name(e.frame)) + "\n";
    }
    if (e.waypoint) {
      out += "waypoint = " +
             triple_text(e.waypoint->x(), e.waypoint->y(), degrees_for(e.waypoint->z())) + "\n";
    }
    if (e.controller)
      out += "controller = " + toml_string(kControllerModes.name(*e.controller)) + "\n";
    if (!e.set.empty()) {
      std::string entries;
      for (const std::string& s : e.set)
        entries += (entries.empty() ? "" : ", ") + set_entry_text(s);
      out += "set = { " + entries + " }\n";
    }
    if (e.reset) out += "reset = true\n";
    if (e.camera) out += "camera = " + toml_string(kCameraModes.name(*e.camera)) + "\n";
    if (e.panels) {
      std::string names;
      for (const PanelName& p : kPanels) {
        if ((*e.panels).*p.shown) names += (names.empty() ? "" : ", ") + toml_string(p.name);
      }
      out += "panels = [" + names + "]\n";
    }
    if (e.screenshot) out += "screenshot = " + toml_string(*e.screenshot) + "\n";
    if (e.caption) out += "caption = " + toml_string(*e.caption) + "\n";
    if (e.drive_fault || e.steer_fault) {
      std::string entries;
      if (e.drive_fault) {
        entries += "drive = [" + std::to_string(e.drive_fault->module) + ", " +
                   float_text(e.drive_fault->factor) + "]";
      }
      if (e.steer_fault) {
        entries += std::string(entries.empty() ? "" : ", ") + "steer = [" +
                   std::to_string(e.steer_fault->module) + ", " +
                   float_text(degrees_for(e.steer_fault->offset)) + "]";
      }
      out += "fault = { " + entries + " }\n";
    }
  }
  if (script.trajectory_path.empty()) out += format_sample_tables(script.trajectory);
  return out;
}

std::string drive_fault_problem(double factor) {
  if (factor >= 0.0 && factor <= kMaxDriveFaultFactor) return {};
  return "the factor must be from 0 to " + float_text(kMaxDriveFaultFactor) +
         " (the command scaled), got " + float_text(factor);
}

std::string steer_fault_problem(double degrees) {
  if (std::abs(degrees) <= kMaxSteerFaultDegrees) return {};
  return "the offset must be within ±" + float_text(kMaxSteerFaultDegrees) +
         " degrees (half a turn), got " + float_text(degrees);
}

}  // namespace omnicaster
