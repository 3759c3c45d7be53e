#include "app/cli/common.hpp"

#include <cstdio>

#include <charconv>
#include <cmath>
#include <sstream>

#include "app/files/input_error.hpp"
#include "app/files/output_file.hpp"
#include "app/files/robot_file.hpp"
#include "core/base/units.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/model/motion_ranges.hpp"
#include "core/model/robot_ranges.hpp"

namespace omnicaster {

void RobotOptions::add_to(CLI::App& command) {
  command.add_option("--robot", robot, "robot file, or a name in assets/robots/")
      ->capture_default_str();
  command.add_option("--set", overrides, "override a robot-file key: section.key=value")
      ->take_all();
}

RobotParams RobotOptions::load() const {
  return load_robot_file(resolve_robot_path(robot), overrides);
}

namespace {

double parse_number(std::string_view text, const std::string& option, const std::string& whole) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    throw InputError(option, 0,
                     "'" + std::string(text) + "' is not a finite number (in '" + whole + "')");
  }
  return value;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == separator) {
      parts.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  return parts;
}

}  // namespace

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> values;
  for (const std::string_view part : split(text, ','))
    values.push_back(parse_number(part, option, text));
  return values;
}

namespace {

// lo ≤ hi, both within the range of `range_key`.
void check_bounds(double lo, double hi, const std::string& text, const std::string& option,
                  std::string_view range_key) {
  const PhysicalRange& range = robot_key_range(range_key);
  for (const double v : {lo, hi}) {
    if (const std::string problem = range_problem(v, range); !problem.empty()) {
      throw InputError(option, 0, "each bound " + problem + " (in '" + text + "')");
    }
  }
  if (!(hi >= lo)) throw InputError(option, 0, "needs lo <= hi, got '" + text + "'");
}

}  // namespace

Range parse_range(const std::string& text, const std::string& option, std::string_view range_key) {
  const auto parts = split(text, ':');
  if (parts.size() != 3) throw InputError(option, 0, "expected lo:hi:n, got '" + text + "'");
  const double lo = parse_number(parts[0], option, text), hi = parse_number(parts[1], option, text);
  const double n = parse_number(parts[2], option, text);
  check_bounds(lo, hi, text, option, range_key);
  if (!(n >= 1 && n <= 10000 && n == std::floor(n))) {
    throw InputError(option, 0, "n must be a whole number from 1 to 10000, got '" + text + "'");
  }
  return {lo, hi, static_cast<int>(n)};
}

Interval parse_interval(const std::string& text, const std::string& option,
                        std::string_view range_key) {
  const auto parts = split(text, ':');
  if (parts.size() != 2) throw InputError(option, 0, "expected lo:hi, got '" + text + "'");
  const double lo = parse_number(parts[0], option, text), hi = parse_number(parts[1], option, text);
  check_bounds(lo, hi, text, option, range_key);
  return {lo, hi};
}

ModuleVector parse_steer(const std::string& steer_deg, std::optional<double> heading_deg,
                         const RobotParams& params, double default_heading_deg) {
  const int n = params.geometry.count;
  if (steer_deg.empty()) {
    const double heading = heading_deg.value_or(default_heading_deg);
    if (const std::string problem = range_problem(heading, kSteerAngleRange); !problem.empty()) {
      throw InputError("--heading-deg", 0, problem);
    }
    return parallel_steer(params, deg_to_rad(heading));
  }
  const std::vector<double> deg = parse_number_list(steer_deg, "--steer-deg");
  for (const double angle : deg) {
    if (const std::string problem = range_problem(angle, kSteerAngleRange); !problem.empty()) {
      throw InputError("--steer-deg", 0, "each angle " + problem);
    }
  }
  if (static_cast<int>(deg.size()) != n) {
    throw InputError("--steer-deg", 0,
                     "needs " + std::to_string(n) + " angles (one per module), got " +
                         std::to_string(deg.size()));
  }
  ModuleVector steer(n);
  for (int i = 0; i < n; ++i) steer[i] = deg_to_rad(deg[static_cast<std::size_t>(i)]);
  return steer;
}

ScriptToRun script_or_route(const std::string& script, const std::string& route,
                            const std::string& robot, const std::string& world,
                            const std::vector<std::string>& overrides) {
  if (script.empty() == route.empty()) {
    throw InputError("--script", 0,
                     "give a demo script (--script) or a route (--route), one of them");
  }
  ScriptToRun out;
  if (route.empty()) {
    out.script = load_demo_script(script, robot);
    if (!world.empty()) use_world(out.script, world);
    return out;
  }
  out.route = load_route_file(route, robot, world);
  out.plan = plan_route_file(*out.route, overrides);
  out.script = planned_script(*out.route, *out.plan);
  return out;
}

void write_output(const std::string& path, const std::string& content, std::ostream& out) {
  write_output_file(path, content, &out);
}

void FaultOptions::add_to(CLI::App& command) {
  command.add_option(
      "--perturb-drive", perturb_drive,
      "fault injection: scale module MODULE's drive command by FACTOR (MODULE,FACTOR)");
  command.add_option("--perturb-steer", perturb_steer,
                     "fault injection: offset the steer angle that the controller and the odometry "
                     "read for module MODULE by DEG degrees (MODULE,DEG)");
}

Faults FaultOptions::parse() const {
  // "MODULE,AMOUNT", the module a whole number >= 0
  const auto pair = [](const std::string& text, const char* option, const char* example) {
    const std::vector<double> v = parse_number_list(text, option);
    if (v.size() != 2 || v[0] != std::floor(v[0]) || v[0] < 0 || v[0] > kMaxModules) {
      throw InputError(option, 0,
                       std::string("expected MODULE,") + example + ", got '" + text + "'");
    }
    return std::pair<int, double>(static_cast<int>(v[0]), v[1]);
  };
  Faults faults;
  if (!perturb_drive.empty()) {
    const auto [module, factor] = pair(perturb_drive, "--perturb-drive", "FACTOR (e.g. 0,1.05)");
    if (const std::string problem = drive_fault_problem(factor); !problem.empty()) {
      throw InputError("--perturb-drive", 0, problem);
    }
    faults.drive = DriveFault{module, factor};
  }
  if (!perturb_steer.empty()) {
    const auto [module, degrees] = pair(perturb_steer, "--perturb-steer", "DEG (e.g. 0,2)");
    if (const std::string problem = steer_fault_problem(degrees); !problem.empty()) {
      throw InputError("--perturb-steer", 0, problem);
    }
    faults.steer = SteerFault{module, deg_to_rad(degrees)};
  }
  return faults;
}

Size parse_size(const std::string& text, const std::string& option) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 64 ||
      h < 64 || w > 7680 || h > 4320 || w % 2 || h % 2) {
    throw InputError(
        option, 0,
        "expected WIDTHxHEIGHT, even numbers from 64x64 to 7680x4320, got '" + text + "'");
  }
  return {w, h};
}

}  // namespace omnicaster
