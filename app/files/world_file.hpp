// World files (README.md, World files): TOML text → World, the floor and its obstacles, with one
// precise error for bad input. The keys are documented in the shipped assets/worlds/*.toml.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "app/files/input_error.hpp"
#include "core/model/robot_params.hpp"
#include "core/model/world.hpp"
#include "core/planning/keep_out.hpp"

namespace omnicaster {

// A world as read from its file: where it came from, the line of each obstacle's [[obstacle]]
// header and its index among them (for errors found later, such as an obstacle under the start
// pose), and the areas routes keep out of (`kind = "keep_out"`: a pillar, a shelf, a no-go
// zone), which the planner goes around and the physics does not hold (nothing there to hit).
struct WorldFile {
  std::string source;  // the file's name in errors
  World world;
  std::vector<int> obstacle_lines;
  std::vector<std::size_t> obstacle_index;
  std::vector<KeepOut> keep_outs;
  std::vector<int> keep_out_lines;
};

// Parses the world file `text`; `source_name` names it in errors.
// @throws InputError for the first problem found, at its line: TOML syntax, an unknown table or
//   key (with the nearest known key; a key another kind of obstacle takes is named so), an
//   unknown obstacle kind, a wrong type or size, NaN/inf, a missing required key (the world's
//   `name`, an obstacle's `kind`, `position` or a size its kind needs), or the first problem
//   validate(World) finds (a non-positive size, height or μ).
[[nodiscard]] WorldFile parse_world_toml(std::string_view text, const std::string& source_name);

// A bare world name ("ramp") means asset_dir()/worlds/ramp.toml; anything with '/' or ending in
// ".toml" is a path, taken relative to `relative_to` when that is given and the path is relative.
std::filesystem::path resolve_world_path(const std::string& name_or_path,
                                         const std::filesystem::path& relative_to = {});

// Reads and parses the world named `name_or_path` (see resolve_world_path); `field` names where
// the name was given ("world"; empty when `field_source` already says, as "--world" does) in
// errors about the name itself.
// @throws InputError as parse_world_toml(); for a world that does not exist, naming the known
//   worlds (a bare name) or the missing file.
[[nodiscard]] WorldFile load_world(const std::string& name_or_path,
                                   const std::filesystem::path& relative_to,
                                   const std::string& field_source, int field_line,
                                   const std::string& field);

// The base starts at the origin: no solid obstacle may lie within reach of its wheels there
// (h + b + r from the base centre).
// @throws InputError at the obstacle's line in its world file.
void check_start_clear(const WorldFile& world, const RobotParams& params);

}  // namespace omnicaster
