// Robot files (README.md, Robot files): TOML text → RobotParams, with `--set section.key=value`
// overrides and one precise error for bad input. The keys are documented in the shipped
// assets/robots/*.toml.
#pragma once

#include "app/files/asset_path.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "app/files/input_error.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// Parses the robot file `text`; `source_name` names it in errors. Each override is
// "section.key=value" or "name=value", the value being a TOML value ("0.1", "3", "\"x\"",
// "[0, 90, 180]"; a bare word such as operational_space is taken as a string). Overrides are
// applied in order onto the file before conversion and are checked exactly like the file.
// The result has passed omnicaster::validate().
// @throws InputError for the first problem found: TOML syntax, unknown table or key (with the
//   nearest known key), wrong type, missing required key, NaN/inf, an angle list whose length is
//   not geometry.count, or the first problem reported by validate(). Its file and line point at
//   the offending value: the line of the key, else of its table header, else 1; a problem coming
//   from an override names the file "--set <override>" with line 0.
[[nodiscard]] RobotParams parse_robot_toml(std::string_view text, const std::string& source_name,
                                           const std::vector<std::string>& overrides = {});

// The robot file `text` with `overrides` applied, as TOML text that parses to the same robot
// (comments are not kept). @throws InputError as parse_robot_toml().
[[nodiscard]] std::string robot_toml_with_overrides(std::string_view text,
                                                    const std::string& source_name,
                                                    const std::vector<std::string>& overrides);
// The text of the robot file at `path`, for parse_robot_toml(text, path.string(), ...).
// @throws InputError naming the file when it cannot be read.
[[nodiscard]] std::string read_robot_text(const std::filesystem::path& path);

// Reads and parses the robot file at `path` (named by path.string() in errors).
// @throws InputError as parse_robot_toml(), or naming the file when it cannot be read.
[[nodiscard]] RobotParams load_robot_file(const std::filesystem::path& path,
                                          const std::vector<std::string>& overrides = {});

// A bare robot name ("paper-4") means asset_dir()/robots/paper-4.toml; a path is taken relative
// to `relative_to` (resolve_asset_path). Does not check that the file exists.
std::filesystem::path resolve_robot_path(const std::string& name_or_path,
                                         const std::filesystem::path& relative_to = {});

}  // namespace omnicaster
