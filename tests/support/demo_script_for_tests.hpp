// What the demo-script tests share (tests/test_demo_script.cpp, tests/test_bad_scripts.cpp): a
// valid script whose bad variants change one thing, parsing and refusal helpers, a scratch
// folder, and comparisons of events and scripts.
#pragma once

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "app/files/demo_script.hpp"
#include "app/files/robot_file.hpp"
#include "tests/support/input_checks_for_tests.hpp"

namespace omnicaster::demo_script_tests {

inline constexpr double kPi = std::numbers::pi;

// A valid script; the comment is the line number that the bad cases below refer to.
inline constexpr std::string_view kBase =
    "robot = \"paper-4\"\n"                 // 1
    "duration = 20.0\n"                     // 2
    "physics_rate = 500\n"                  // 3
    "controller = \"kinematic\"\n"          // 4
    "[[event]]\n"                           // 5
    "t = 0.0\n"                             // 6
    "twist = [0.3, 0.0, 0.1]\n"             // 7
    "frame = \"world\"\n"                   // 8
    "[[event]]\n"                           // 9
    "t = 6.0\n"                             // 10
    "waypoint = [1.0, 0.5, 90.0]\n"         // 11
    "camera = \"top\"\n"                    // 12
    "[[event]]\n"                           // 13
    "t = 12.0\n"                            // 14
    "controller = \"operational_space\"\n"  // 15
    "set = { \"controller.kv\" = 50.0 }\n"  // 16
    "panels = [\"wheels\", \"polar\"]\n"    // 17
    "screenshot = \"shot.png\"\n"           // 18
    "caption = \"OSC\"\n";                  // 19

using testing_input::Match;
using testing_input::out_of_range;
using testing_input::replaced;

inline std::string with(std::string_view from, std::string_view to) {
  return replaced(std::string(kBase), from, to);
}

// kBase with `text` appended as a fourth event (its header on line 20) at t = 15.
inline std::string with_event(std::string_view text) {
  return std::string(kBase) + "[[event]]\nt = 15.0\n" + std::string(text) + "\n";
}

inline std::filesystem::path demos_dir() {
  return asset_dir() / "demos";
}

inline DemoScript parse(std::string_view text, const std::filesystem::path& dir = demos_dir()) {
  return parse_demo_script(text, "test.toml", dir);
}

// Parsing `text` throws one InputError at `file`:`line` whose message is `message` (or starts
// with it); what() is one line.
inline ::testing::AssertionResult Refuses(std::string_view text, int line, std::string_view message,
                                          Match match = Match::exact,
                                          const std::filesystem::path& dir = demos_dir(),
                                          const std::string& file = "test.toml") {
  return testing_input::refuses([&] { return parse(text, dir); }, file, line, message, match);
}

// A scratch folder for files, removed at the end of the test.
class TempDir {
 public:
  TempDir() : path_(std::filesystem::path(testing::TempDir()) / unique_name()) {
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, std::string_view text) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  static std::string unique_name() {
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    return std::string("omnicaster_demo_") + info->test_suite_name() + "_" + info->name();
  }
  std::filesystem::path path_;
};

inline std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every field but the line, exactly.
inline ::testing::AssertionResult SameEvent(const ScriptEvent& a, const ScriptEvent& b) {
  const auto same_vector = [](const std::optional<Eigen::Vector3d>& u,
                              const std::optional<Eigen::Vector3d>& v) {
    return u.has_value() == v.has_value() && (!u || *u == *v);
  };
  if (a.t != b.t) return testing::AssertionFailure() << "t " << a.t << " vs " << b.t;
  if (!same_vector(a.twist, b.twist)) return testing::AssertionFailure() << "twist at " << a.t;
  if (a.frame != b.frame) return testing::AssertionFailure() << "frame at " << a.t;
  if (!same_vector(a.waypoint, b.waypoint)) {
    return testing::AssertionFailure() << "waypoint at " << a.t;
  }
  if (a.controller != b.controller) return testing::AssertionFailure() << "controller at " << a.t;
  if (a.set != b.set) return testing::AssertionFailure() << "set at " << a.t;
  if (a.reset != b.reset) return testing::AssertionFailure() << "reset at " << a.t;
  if (a.camera != b.camera) return testing::AssertionFailure() << "camera at " << a.t;
  if (a.panels != b.panels) return testing::AssertionFailure() << "panels at " << a.t;
  if (a.screenshot != b.screenshot) return testing::AssertionFailure() << "screenshot at " << a.t;
  if (a.caption != b.caption) return testing::AssertionFailure() << "caption at " << a.t;
  const auto same_drive = [](const std::optional<DriveFault>& x,
                             const std::optional<DriveFault>& y) {
    return x.has_value() == y.has_value() &&
           (!x || (x->module == y->module && x->factor == y->factor));
  };
  const auto same_steer = [](const std::optional<SteerFault>& x,
                             const std::optional<SteerFault>& y) {
    return x.has_value() == y.has_value() &&
           (!x || (x->module == y->module && std::abs(x->offset - y->offset) < 1e-15));
  };
  if (!same_drive(a.drive_fault, b.drive_fault) || !same_steer(a.steer_fault, b.steer_fault))
    return testing::AssertionFailure() << "fault at " << a.t;
  return testing::AssertionSuccess();
}

inline ::testing::AssertionResult SameScript(const DemoScript& a, const DemoScript& b) {
  if (a.robot_path != b.robot_path) {
    return testing::AssertionFailure() << "robot " << a.robot_path << " vs " << b.robot_path;
  }
  if (a.duration != b.duration || a.physics_rate != b.physics_rate ||
      a.controller != b.controller) {
    return testing::AssertionFailure() << "duration, physics_rate or controller";
  }
  if (a.events.size() != b.events.size()) {
    return testing::AssertionFailure() << a.events.size() << " vs " << b.events.size() << " events";
  }
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    if (auto same = SameEvent(a.events[i], b.events[i]); !same) {
      return same << " (event " << i << ")";
    }
  }
  return testing::AssertionSuccess();
}

}  // namespace omnicaster::demo_script_tests
