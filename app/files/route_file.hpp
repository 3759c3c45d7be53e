// Route files (app/cli/README.md, Routes): TOML text → the robot, the world and the route a plan
// takes (core/planning/route_plan.hpp), with one precise error per problem. The keys are
// documented in the shipped assets/routes/*.toml.
//
//   robot = "paper-4-motors"         the robot file (a name in assets/robots/ or a path)
//   world = "flat"                   optional: the world it runs in
//   controller = "operational_space" optional: the mode `simulate --route` drives it in
//   clearance = 0.05                 optional: the least gap to an obstacle [m]
//   [[waypoint]]  pose = [x, y, theta_deg]; stop = true; max_speed = 0.5 [m/s];
//                 free_heading = true; on the first only: steer_deg = [φ_1, …] (the casters at
//                 the start; default: trailing the first motion). The first is the origin, at
//                 heading 0, where every run starts; the first and the last are stops.
//   [[obstacle]]  circle = [x, y, radius] or polygon = [[x, y], …] (convex, in order either way)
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
  Route route;
  double clearance = 0.05;
  std::vector<int> waypoint_lines;  // the line of each [[waypoint]] header
  std::vector<int> obstacle_lines;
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
[[nodiscard]] RouteFile load_route_file(const std::filesystem::path& path,
                                        const std::string& robot_override = "",
                                        const std::string& world_override = "");

}  // namespace omnicaster
