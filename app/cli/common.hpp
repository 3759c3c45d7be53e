// What every command shares: the robot options, argument parsing with one-line errors, JSON and
// CSV output written atomically.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "app/files/demo_script.hpp"
#include "app/reports/json_output.hpp"
#include "app/reports/route_report.hpp"
#include "core/analyses/design_search.hpp"
#include "core/base/name_table.hpp"
#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// --robot FILE and --set K=V (repeatable), resolved and validated by load().
struct RobotOptions {
  std::string robot = "paper-4";
  std::vector<std::string> overrides;

  void add_to(CLI::App& command);
  // @throws InputError for a missing or bad robot file or override.
  RobotParams load() const;
};

// --perturb-drive MODULE,FACTOR and --perturb-steer MODULE,DEG: faults from t = 0.
struct FaultOptions {
  std::string perturb_drive;
  std::string perturb_steer;

  void add_to(CLI::App& command);
  // @throws InputError naming the option for a malformed pair (the module's existence is
  //   checked against the robot by Simulation).
  Faults parse() const;
};

// A frame size, "WIDTHxHEIGHT": even numbers from 64x64 to 7680x4320.
struct Size {
  int width = 1280;
  int height = 720;
};
// @throws InputError naming `option`.
Size parse_size(const std::string& text, const std::string& option = "--size");

// "a,b,c" → numbers. @throws InputError naming `option` on a malformed list.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);
// "lo:hi:n" (n ≥ 1, lo ≤ hi, both within the robot-file key `range_key`'s physical range).
// @throws InputError naming `option`.
Range parse_range(const std::string& text, const std::string& option, std::string_view range_key);
// "lo:hi" (lo ≤ hi, both within `range_key`'s range). @throws InputError naming `option`.
Interval parse_interval(const std::string& text, const std::string& option,
                        std::string_view range_key);

// The steer angles of --steer-deg a,b,... (one per module), else every wheel along
// --heading-deg ψ, else along `default_heading_deg`. @throws InputError for a bad list.
ModuleVector parse_steer(const std::string& steer_deg, std::optional<double> heading_deg,
                         const RobotParams& params, double default_heading_deg);

// The names of an enum's table, for CLI11's IsMember check.
template <typename Enum, std::size_t N>
std::vector<std::string> names_of(const NameTable<Enum, N>& table) {
  const auto names = table.names();
  return {names.begin(), names.end()};
}

// What `simulate` and `render` run: a demo script (`--script`, with `--robot` and `--world` in
// place of its own), or a route (`--route`) planned for them with `overrides` and its plan as the
// script; the route and its plan kept for the figures and the drawing.
struct ScriptToRun {
  DemoScript script;
  std::optional<RouteFile> route;
  std::optional<RoutePlanReport> plan;
};
// @throws InputError unless exactly one of `script` and `route` is given, and as their loaders.
ScriptToRun script_or_route(const std::string& script, const std::string& route,
                            const std::string& robot, const std::string& world,
                            const std::vector<std::string>& overrides);

// Writes `content` to `path` atomically; "-" means standard output.
void write_output(const std::string& path, const std::string& content, std::ostream& out);

}  // namespace omnicaster
