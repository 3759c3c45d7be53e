// Route files (app/cli/README.md, Routes): TOML text → the robot, the world and the route a plan
// takes (core/planning/route_plan.hpp), with one precise error per problem. The keys are
// documented in the shipped assets/routes/*.toml.
//
//   robot = "paper-4-motors"         the robot file (a name in assets/robots/ or a path)
//   world = "flat"                   optional: the world it runs in
//   controller = "operational_space" optional: the mode `simulate --route` drives it in
//   clearance = 0.05                 optional: the least gap to an obstacle [m]
//   objective = "time"               optional: "time", or "energy" (the motors' energy plus
//   weight = 20.0                      weight [W] × the time), core/planning/route_plan.hpp
//   [[waypoint]]  pose = [x, y, theta_deg]; stop = true; max_speed = 0.5 [m/s];
//                 free_heading = true; on the first only: steer_deg = [φ_1, …] (the casters at
//                 the start; default: trailing the first motion). The first is the origin, at
//                 heading 0, where every run starts; the first and the last are stops.
//   [[obstacle]]  circle = [x, y, radius] or polygon = [[x, y], …] (convex, in order either way);
//                 the world file's keep_out obstacles are kept out of as well
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/files/world_file.hpp"
#include "core/model/robot_params.hpp"
#include "core/planning/route_plan.hpp"

namespace omnicaster {

struct RouteFile {
  std::string source;                // the file's name in errors
  std::filesystem::path robot_path;  // resolved
  std::string world_name = "flat";   // as given (a name, or an absolute path)
  WorldFile world;
  std::optional<ControllerMode> controller;
  Route route;  // its obstacles: the route's own [[obstacle]] tables, then the world's keep-outs
  double clearance = 0.05;
  PlanObjective objective = PlanObjective::time;
  double weight = 20.0;             // [W], of the energy objective
  std::vector<int> waypoint_lines;  // the line of each [[waypoint]] header
  std::vector<int> obstacle_lines;  // of the route's own
};

// Parses the route file `text`; `source_name` names it in errors, `route_dir` is the folder a
// relative robot or world path is taken from; `robot_override` and `world_override` (the command
// line's --robot and --world) replace the file's.
// @throws InputError for the first problem, at its line: TOML syntax, an unknown key (with the
//   nearest known one), a wrong type or size, a number outside its physical range, fewer than two
//   waypoints, a first waypoint away from the origin, a waypoint that repeats the one before it,
//   steer_deg after the first waypoint or not one angle per module, an obstacle that is not one
//   circle or one convex polygon, a robot or world that does not load.
[[nodiscard]] RouteFile parse_route_toml(std::string_view text, const std::string& source_name,
                                         const std::filesystem::path& route_dir,
                                         const std::string& robot_override = "",
                                         const std::string& world_override = "");
// The route as a route file that parse_route_toml reads back: `robot_field` its robot (a name or
// a path), its world, controller and clearance, every waypoint (positions to 0.1 mm, headings to
// 0.01°), the first one's steer_deg, and the route's own obstacles (not the world's keep-outs,
// which the world file keeps). `comment` opens it (each line as a # comment).
std::string format_route_toml(const RouteFile& route, const std::string& robot_field,
                              const std::string& comment = "");

[[nodiscard]] RouteFile load_route_file(const std::filesystem::path& path,
                                        const std::string& robot_override = "",
                                        const std::string& world_override = "");

}  // namespace omnicaster
