// The package's inputs (app/python/README.md): a robot, a world and a demo script as loaded from
// their files (or built in Python), and the conversions of Python values to the files' overrides.
#pragma once

#include <pybind11/pybind11.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/files/demo_script.hpp"
#include "app/files/world_file.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster::python {

// A robot file with its overrides applied, and where it came from (a Simulation runs it).
struct RobotInput {
  std::filesystem::path path;
  std::string text;                    // the file's text as read
  std::vector<std::string> overrides;  // "section.key=value", in order
  RobotParams params;
};

struct WorldInput {
  std::string name_or_path;  // as given: Simulation puts the script in it by this
  WorldFile file;
};

struct ScriptInput {
  DemoScript script;
};

// {"section.key": value, ...} or ["section.key=value", ...] as overrides ("value" as TOML text).
// @throws InputError naming the key for a value that has no TOML form.
std::vector<std::string> override_list(const pybind11::handle& overrides);
// One Python value as TOML text (numbers exactly, strings quoted, lists bracketed).
std::string toml_value(const pybind11::handle& value, const std::string& key);

void bind_inputs(pybind11::module_& m);

}  // namespace omnicaster::python
