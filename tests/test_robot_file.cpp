// Robot files (README.md, Robot files): the shipped files, --set overrides, and every bad input
// refused with its message and line. Each bad case is the valid kBase with one thing changed.
#include "app/files/robot_file.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "tests/support/input_checks_for_tests.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace omnicaster {
namespace {

constexpr double kPi = std::numbers::pi;

// A valid robot; the comment is the line number that the bad cases below refer to.
constexpr std::string_view kBase =
    "name = \"test\"\n"                 // 1
    "[geometry]\n"                      // 2
    "count = 4\n"                       // 3
    "radius = 0.325\n"                  // 4
    "angles_deg = [0, 90, 180, 270]\n"  // 5
    "wheel_radius = 0.05\n"             // 6
    "caster_offset = 0.02\n"            // 7
    "[mass]\n"                          // 8
    "wheel = 1\n"                       // 9
    "module = 50.0\n"                   // 10
    "[limits]\n"                        // 11
    "steer_rate = 12.0\n"               // 12
    "[controller]\n"                    // 13
    "mode = \"kinematic\"\n";           // 14

using testing_input::Match;
using testing_input::out_of_range;
using testing_input::replaced;

std::string with(std::string_view from, std::string_view to) {
  return replaced(std::string(kBase), from, to);
}

constexpr std::string_view kBaseAngles = "angles_deg = [0, 90, 180, 270]";

// kBase with `limits = 3` on line 1 instead of the [limits] table.
std::string with_scalar_limits() {
  return "limits = 3\n" + with("[limits]\nsteer_rate = 12.0\n", "");
}

RobotParams parse(std::string_view text, const std::vector<std::string>& overrides = {}) {
  return parse_robot_toml(text, "test.toml", overrides);
}

struct Where {
  std::string file;
  int line;
};
Where at_line(int line) {
  return {"test.toml", line};
}
Where at_override(std::string_view text) {
  return {"--set " + std::string(text), 0};
}

// Parsing `text` with `overrides` throws one InputError at `where` whose message is `message`
// (or starts with it); what() is one line.
testing::AssertionResult Refuses(std::string_view text, const std::vector<std::string>& overrides,
                                 const Where& where, std::string_view message,
                                 Match match = Match::exact) {
  return testing_input::refuses([&] { return parse(text, overrides); }, where.file, where.line,
                                message, match);
}

testing::AssertionResult Refuses(std::string_view text, const Where& where,
                                 std::string_view message, Match match = Match::exact) {
  return Refuses(text, {}, where, message, match);
}

// ---- InputError

TEST(InputError, FormatsFileLineAndMessage) {
  const InputError e("robots/x.toml", 7, "unknown key 'k'");
  EXPECT_STREQ(e.what(), "robots/x.toml:7: unknown key 'k'");
  EXPECT_EQ(e.file(), "robots/x.toml");
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.message(), "unknown key 'k'");
}

TEST(InputError, OmitsAnUnknownLine) {
  const InputError e("--set a.b=1", 0, "bad");
  EXPECT_STREQ(e.what(), "--set a.b=1: bad");
  EXPECT_EQ(e.line(), 0);
}

// ---- valid files

TEST(RobotFile, ParsesTheBase) {
  const RobotParams p = parse(kBase);
  EXPECT_EQ(p.name, "test");
  EXPECT_EQ(p.geometry.count, 4);
  EXPECT_DOUBLE_EQ(p.geometry.base_radius, 0.325);
  EXPECT_DOUBLE_EQ(p.geometry.beta[1], kPi / 2);
  EXPECT_DOUBLE_EQ(p.geometry.beta[3], 3 * kPi / 2);
  EXPECT_DOUBLE_EQ(p.geometry.wheel_radius, 0.05);
  EXPECT_DOUBLE_EQ(p.geometry.caster_offset, 0.02);
  EXPECT_DOUBLE_EQ(p.mass.wheel, 1.0);  // an integer where a float is expected
  EXPECT_DOUBLE_EQ(p.mass.module, 50.0);
  EXPECT_FALSE(p.mass.wheel_spin_inertia.has_value());
  EXPECT_FALSE(p.mass.module_radius.has_value());
  EXPECT_EQ(p.controller.mode, ControllerMode::kinematic);
  // absent optional keys keep the struct's defaults
  EXPECT_DOUBLE_EQ(p.limits.drive_rate, Limits{}.drive_rate);
  EXPECT_DOUBLE_EQ(p.controller.kp, ControllerGains{}.kp);
}

TEST(RobotFile, DefaultAnglesArePolarSymmetricFromZero) {
  const RobotParams p = parse(replaced(with("count = 4", "count = 5"), kBaseAngles, ""));
  ASSERT_EQ(p.geometry.count, 5);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(p.geometry.beta[static_cast<std::size_t>(i)], 2 * kPi * i / 5, 1e-12);
  }
}

TEST(RobotFile, ReadsEveryKey) {
  const std::string text =
      "name = \"full\"\n"
      "[geometry]\ncount = 3\nradius = 0.4\nangles_deg = [10, 130, 250]\n"
      "wheel_radius = 0.06\ncaster_offset = 0.03\n"
      "[mass]\nwheel = 2\nmodule = 30\nwheel_spin_inertia = 0.01\nwheel_yaw_inertia = 0.02\n"
      "module_radius = 0.35\nmodule_yaw_inertia = 0.4\nchassis = 20\nchassis_yaw_inertia = 1.5\n"
      "[limits]\nsteer_rate = 11\ndrive_rate = 39\nsteer_torque = 29\ndrive_torque = 28\n"
      "linear_speed = 0.9\nangular_speed = 1.9\nlinear_acceleration = 1.4\n"
      "angular_acceleration = 3.9\ncommand_timeout = 0.4\n"
      "[controller]\nmode = \"operational_space\"\nkp = 15\nkv = 7\npose_gain = 1.5\n";
  const RobotParams p = parse(text);
  EXPECT_EQ(p.name, "full");
  const Geometry& g = p.geometry;
  EXPECT_EQ(g.count, 3);
  EXPECT_DOUBLE_EQ(g.base_radius, 0.4);
  EXPECT_DOUBLE_EQ(g.beta[0], 10 * kPi / 180);
  EXPECT_DOUBLE_EQ(g.beta[1], 130 * kPi / 180);
  EXPECT_DOUBLE_EQ(g.beta[2], 250 * kPi / 180);
  EXPECT_DOUBLE_EQ(g.wheel_radius, 0.06);
  EXPECT_DOUBLE_EQ(g.caster_offset, 0.03);
  const MassModel& m = p.mass;
  EXPECT_DOUBLE_EQ(m.wheel, 2);
  EXPECT_DOUBLE_EQ(m.module, 30);
  EXPECT_EQ(m.wheel_spin_inertia, 0.01);
  EXPECT_EQ(m.wheel_yaw_inertia, 0.02);
  EXPECT_EQ(m.module_radius, 0.35);
  EXPECT_EQ(m.module_yaw_inertia, 0.4);
  EXPECT_DOUBLE_EQ(m.chassis, 20);
  EXPECT_DOUBLE_EQ(m.chassis_yaw_inertia, 1.5);
  const Limits& l = p.limits;
  EXPECT_DOUBLE_EQ(l.steer_rate, 11);
  EXPECT_DOUBLE_EQ(l.drive_rate, 39);
  EXPECT_DOUBLE_EQ(l.steer_torque, 29);
  EXPECT_DOUBLE_EQ(l.drive_torque, 28);
  EXPECT_DOUBLE_EQ(l.linear_speed, 0.9);
  EXPECT_DOUBLE_EQ(l.angular_speed, 1.9);
  EXPECT_DOUBLE_EQ(l.linear_acceleration, 1.4);
  EXPECT_DOUBLE_EQ(l.angular_acceleration, 3.9);
  EXPECT_DOUBLE_EQ(l.command_timeout, 0.4);
  const ControllerGains& c = p.controller;
  EXPECT_EQ(c.mode, ControllerMode::operational_space);
  EXPECT_DOUBLE_EQ(c.kp, 15);
  EXPECT_DOUBLE_EQ(c.kv, 7);
  EXPECT_DOUBLE_EQ(c.pose_gain, 1.5);
}

// ---- the shipped files

// "key = value" or its commented-out form "# key = value".
bool is_key_line(std::string_view line) {
  if (line.starts_with("# ")) line.remove_prefix(2);
  const std::size_t end = line.find_first_not_of("abcdefghijklmnopqrstuvwxyz_");
  return end != 0 && end != std::string_view::npos && line.substr(end).starts_with(" = ");
}

std::vector<std::string> lines_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(ShippedRobots, AllLoadAndValidate) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(asset_dir() / "robots")) {
    if (entry.path().extension() != ".toml") continue;
    const std::string stem = entry.path().stem().string();
    SCOPED_TRACE(stem);
    names.insert(stem);
    RobotParams p;
    EXPECT_NO_THROW(p = load_robot_file(resolve_robot_path(stem)));
    EXPECT_EQ(p.name, stem);
    EXPECT_TRUE(validate(p).empty());
  }
  EXPECT_EQ(names, (std::set<std::string>{"paper-3", "paper-4", "paper-4-motors", "paper-5",
                                          "small-offset", "xr4000"}));
}

TEST(ShippedRobots, PaperBaseHasThePapersValues) {
  for (const int count : {3, 4, 5}) {
    SCOPED_TRACE(count);
    const RobotParams p = load_robot_file(resolve_robot_path("paper-" + std::to_string(count)));
    EXPECT_EQ(p.geometry.count, count);
    EXPECT_DOUBLE_EQ(p.geometry.base_radius, 0.325);
    EXPECT_DOUBLE_EQ(p.geometry.wheel_radius, 0.05);
    EXPECT_DOUBLE_EQ(p.geometry.caster_offset, 0.02);
    EXPECT_DOUBLE_EQ(p.mass.wheel, 1.0);
    EXPECT_DOUBLE_EQ(p.mass.module, 50.0);
    for (int i = 0; i < count; ++i) {
      EXPECT_NEAR(p.geometry.beta[static_cast<std::size_t>(i)], 2 * kPi * i / count, 1e-12);
    }
  }
}

TEST(ShippedRobots, Xr4000) {
  const RobotParams p = load_robot_file(resolve_robot_path("xr4000"));
  EXPECT_EQ(p.geometry.count, 4);
  EXPECT_DOUBLE_EQ(p.geometry.base_radius, 0.2159);
  EXPECT_DOUBLE_EQ(p.geometry.wheel_radius, 0.055);
  EXPECT_DOUBLE_EQ(p.geometry.caster_offset, 0.020);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(p.geometry.beta[i], kPi / 4 + static_cast<double>(i) * kPi / 2, 1e-12);
  }
  // the documented split of about 160 kg
  EXPECT_NEAR(4 * (p.mass.wheel + p.mass.module) + p.mass.chassis, 160.0, 1e-9);
}

// Every key of the format appears in every shipped file (commented out if optional and left at
// its default), right after a comment line that documents it.
TEST(ShippedRobots, DocumentEveryKey) {
  const std::vector<std::string> keys = {"name",
                                         "count",
                                         "radius",
                                         "angles_deg",
                                         "wheel_radius",
                                         "caster_offset",
                                         "wheel",
                                         "module",
                                         "wheel_spin_inertia",
                                         "wheel_yaw_inertia",
                                         "module_radius",
                                         "module_yaw_inertia",
                                         "chassis",
                                         "chassis_yaw_inertia",
                                         "chassis_offset",
                                         "com_height",
                                         "enabled",
                                         "stiffness",
                                         "damping",
                                         "travel",
                                         "steer_rate",
                                         "drive_rate",
                                         "steer_torque",
                                         "drive_torque",
                                         "linear_speed",
                                         "angular_speed",
                                         "linear_acceleration",
                                         "angular_acceleration",
                                         "command_timeout",
                                         "mode",
                                         "kp",
                                         "kv",
                                         "pose_gain",
                                         "rolling_resistance",
                                         "torque_distribution",
                                         "internal_damping",
                                         "truss_tensions",
                                         "steer_counts",
                                         "drive_counts"};
  for (const auto& entry : std::filesystem::directory_iterator(asset_dir() / "robots")) {
    if (entry.path().extension() != ".toml") continue;
    const std::vector<std::string> lines = lines_of(entry.path());
    for (const std::string& key : keys) {
      SCOPED_TRACE(entry.path().filename().string() + ": " + key);
      std::optional<std::size_t> found;
      for (std::size_t i = 1; i < lines.size(); ++i) {
        if (lines[i].starts_with(key + " = ") || lines[i].starts_with("# " + key + " = ")) {
          found = i;
        }
      }
      ASSERT_TRUE(found.has_value());
      const std::string& doc = lines[*found - 1];
      EXPECT_TRUE(doc.starts_with("# ") && !is_key_line(doc)) << doc;
    }
  }
}

// ---- --set overrides

TEST(Overrides, ChangeAValue) {
  EXPECT_DOUBLE_EQ(parse(kBase, {"geometry.caster_offset=0.03"}).geometry.caster_offset, 0.03);
  EXPECT_DOUBLE_EQ(parse(kBase, {"mass.wheel = 2"}).mass.wheel, 2.0);
  EXPECT_EQ(parse(kBase, {"name=\"other\""}).name, "other");
  EXPECT_DOUBLE_EQ(
      parse(kBase, {"geometry.radius=0.3", "geometry.radius=0.4"}).geometry.base_radius,
      0.4);  // the last one wins
}

TEST(Overrides, AddKeysAbsentFromTheFile) {
  const RobotParams p = parse(kBase, {"controller.kp=3", "mass.module_radius=0.3"});
  EXPECT_DOUBLE_EQ(p.controller.kp, 3.0);
  EXPECT_EQ(p.mass.module_radius, 0.3);
  const std::string no_limits = with("[limits]\nsteer_rate = 12.0\n", "");
  EXPECT_DOUBLE_EQ(parse(no_limits, {"limits.drive_rate=20"}).limits.drive_rate, 20.0);
}

TEST(Overrides, TakeABareWordAsAString) {
  EXPECT_EQ(parse(kBase, {"controller.mode=operational_space"}).controller.mode,
            ControllerMode::operational_space);
  EXPECT_EQ(parse(kBase, {"controller.mode=\"operational_space\""}).controller.mode,
            ControllerMode::operational_space);
}

TEST(Overrides, ReplaceTheAngleList) {
  const RobotParams p = parse(kBase, {"geometry.count=3", "geometry.angles_deg=[0, 120, 240]"});
  EXPECT_EQ(p.geometry.count, 3);
  EXPECT_NEAR(p.geometry.beta[1], 2 * kPi / 3, 1e-12);
  EXPECT_NEAR(p.geometry.beta[2], 4 * kPi / 3, 1e-12);
}

TEST(Overrides, RefuseMalformedOnes) {
  EXPECT_TRUE(Refuses(kBase, {"geometry.caster_offset"}, at_override("geometry.caster_offset"),
                      "expected section.key=value"));
  EXPECT_TRUE(Refuses(kBase, {"=3"}, at_override("=3"), "expected section.key=value"));
  EXPECT_TRUE(Refuses(kBase, {"geometry.caster_ofset=0.03"},
                      at_override("geometry.caster_ofset=0.03"),
                      "unknown key 'caster_ofset' in [geometry] (did you mean 'caster_offset'?)"));
  EXPECT_TRUE(Refuses(kBase, {"geometri.count=3"}, at_override("geometri.count=3"),
                      "unknown table [geometri] (did you mean [geometry]?)"));
  EXPECT_TRUE(Refuses(kBase, {"nmae=x"}, at_override("nmae=x"),
                      "unknown key 'nmae' (did you mean 'name'?)"));
  EXPECT_TRUE(Refuses(kBase, {"limits.kp=3"}, at_override("limits.kp=3"),
                      "unknown key 'kp' in [limits] (it belongs in [controller])"));
  EXPECT_TRUE(Refuses(kBase, {"geometry=3"}, at_override("geometry=3"),
                      "[geometry] is a table: use --set geometry.<key>=value"));
  EXPECT_TRUE(Refuses(kBase, {"geometry.angles_deg=[0, 90"},
                      at_override("geometry.angles_deg=[0, 90"),
                      "invalid value '[0, 90': ", Match::prefix));
  EXPECT_TRUE(Refuses(kBase, {"geometry.count=3\nwheel = 4"},
                      at_override("geometry.count=3\\x0awheel = 4"),
                      "expected a single TOML value after '='"));
}

TEST(Overrides, AreValidatedLikeTheFile) {
  EXPECT_TRUE(Refuses(kBase, {"geometry.count=3.5"}, at_override("geometry.count=3.5"),
                      "geometry.count: expected an integer, got a float"));
  EXPECT_TRUE(Refuses(kBase, {"geometry.radius=nan"}, at_override("geometry.radius=nan"),
                      "geometry.radius: must be a finite number, got nan"));
  EXPECT_TRUE(Refuses(kBase, {"controller.mode=fast"}, at_override("controller.mode=fast"),
                      "controller.mode: unknown mode 'fast' (expected 'kinematic' or "
                      "'operational_space')"));
  EXPECT_TRUE(Refuses(kBase, {"geometry.caster_offset=-0.01"},
                      at_override("geometry.caster_offset=-0.01"),
                      "geometry.caster_offset: must be within", Match::prefix));
  EXPECT_TRUE(Refuses(kBase, {"geometry.angles_deg=[0, 120, 240]"},
                      at_override("geometry.angles_deg=[0, 120, 240]"),
                      "geometry.angles_deg: expected 4 angles (one per module, geometry.count = "
                      "4), got 3"));
  // the count changed, the file's list no longer matches: the list is what is wrong
  EXPECT_TRUE(Refuses(kBase, {"geometry.count=3"}, at_line(5),
                      "geometry.angles_deg: expected 3 angles (one per module, geometry.count = "
                      "3), got 4"));
  // a section that is not a table in the file is the file's error
  EXPECT_TRUE(Refuses(with_scalar_limits(), {"limits.drive_rate=20"}, at_line(1),
                      "limits: expected a table, got an integer"));
}

// ---- bad input, each by its message and line

TEST(BadInput, SyntaxError) {
  EXPECT_TRUE(Refuses(with("radius = 0.325", "radius = 0.325 0.1"), at_line(4),
                      "TOML syntax error: ", Match::prefix));
  EXPECT_TRUE(
      Refuses(with("wheel = 1", "wheel = "), at_line(9), "TOML syntax error: ", Match::prefix));
  EXPECT_TRUE(Refuses(with("name = \"test\"", "name = \"test"), at_line(1),
                      "TOML syntax error: ", Match::prefix));
}

TEST(BadInput, UnknownKeyWithSuggestion) {
  EXPECT_TRUE(Refuses(with("caster_offset", "caster_ofset"), at_line(7),
                      "unknown key 'caster_ofset' in [geometry] (did you mean 'caster_offset'?)"));
  EXPECT_TRUE(Refuses(with("mode =", "mdoe ="), at_line(14),
                      "unknown key 'mdoe' in [controller] (did you mean 'mode'?)"));
}

TEST(BadInput, UnknownKeyWithoutANearOne) {
  EXPECT_TRUE(Refuses(with("count = 4", "count = 4\ncolour = 3"), at_line(4),
                      "unknown key 'colour' in [geometry] (known keys: count, radius, "
                      "angles_deg, wheel_radius, caster_offset)"));
  EXPECT_TRUE(Refuses(with("steer_rate = 12.0", "kv = 3"), at_line(12),
                      "unknown key 'kv' in [limits] (it belongs in [controller])"));
  // control characters in a key are escaped, so the error stays one line
  EXPECT_TRUE(Refuses(with("count = 4", "count = 4\n\"a\\nb\" = 3"), at_line(4),
                      "unknown key 'a\\x0ab' in [geometry] (known keys: count, radius, "
                      "angles_deg, wheel_radius, caster_offset)"));
}

TEST(BadInput, UnknownTable) {
  EXPECT_TRUE(Refuses(with("[geometry]", "[geometri]"), at_line(2),
                      "unknown table [geometri] (did you mean [geometry]?)"));
  EXPECT_TRUE(Refuses(with("[limits]", "[limits]\n[limits.extra]"), at_line(12),
                      "unknown key 'extra' in [limits] (known keys: steer_rate, drive_rate, "
                      "steer_torque, drive_torque, linear_speed, angular_speed, "
                      "linear_acceleration, angular_acceleration, command_timeout)"));
  EXPECT_TRUE(
      Refuses(with("name =", "nmae ="), at_line(1), "unknown key 'nmae' (did you mean 'name'?)"));
}

TEST(BadInput, WrongType) {
  EXPECT_TRUE(Refuses(with("count = 4", "count = \"4\""), at_line(3),
                      "geometry.count: expected an integer, got a string"));
  EXPECT_TRUE(Refuses(with("count = 4", "count = 4.0"), at_line(3),
                      "geometry.count: expected an integer, got a float"));
  EXPECT_TRUE(Refuses(with("radius = 0.325", "radius = \"0.325\""), at_line(4),
                      "geometry.radius: expected a number, got a string"));
  EXPECT_TRUE(Refuses(with("wheel = 1", "wheel = true"), at_line(9),
                      "mass.wheel: expected a number, got a boolean"));
  EXPECT_TRUE(Refuses(with("name = \"test\"", "name = 3"), at_line(1),
                      "name: expected a string, got an integer"));
  EXPECT_TRUE(Refuses(with("mode = \"kinematic\"", "mode = 1"), at_line(14),
                      "controller.mode: expected a string, got an integer"));
  EXPECT_TRUE(Refuses(with("[0, 90, 180, 270]", "0"), at_line(5),
                      "geometry.angles_deg: expected an array of numbers, got an integer"));
  EXPECT_TRUE(Refuses(with("[0, 90, 180, 270]", "[0, 90, \"180\", 270]"), at_line(5),
                      "geometry.angles_deg[2]: expected a number, got a string"));
  EXPECT_TRUE(
      Refuses(with_scalar_limits(), at_line(1), "limits: expected a table, got an integer"));
}

TEST(BadInput, MissingRequiredKey) {
  EXPECT_TRUE(Refuses(with("caster_offset = 0.02", ""), at_line(2),
                      "missing required key 'caster_offset' in [geometry]"));
  EXPECT_TRUE(
      Refuses(with("count = 4", ""), at_line(2), "missing required key 'count' in [geometry]"));
  EXPECT_TRUE(Refuses(with("wheel = 1", ""), at_line(8), "missing required key 'wheel' in [mass]"));
  EXPECT_TRUE(Refuses(with("name = \"test\"", ""), at_line(1), "missing required key 'name'"));
  EXPECT_TRUE(Refuses(with("[mass]\nwheel = 1\nmodule = 50.0\n", ""), at_line(1),
                      "missing required table [mass]"));
}

TEST(BadInput, TooFewOrTooManyModules) {
  for (const std::string count : {"1", "0", "-3"}) {
    EXPECT_TRUE(Refuses(with("count = 4", "count = " + count), at_line(3),
                        "geometry.count: must be between 2 and 8 modules, got " + count));
  }
  for (const std::string count : {"9", "99999999999"}) {
    EXPECT_TRUE(Refuses(with("count = 4", "count = " + count), at_line(3),
                        "geometry.count: must be between 2 and 8 modules, got " + count));
  }
}

TEST(BadInput, NonPositiveLengths) {
  struct Case {
    std::string_view from;
    std::string to;
    int line;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"wheel_radius = 0.05", "wheel_radius = 0", 6, out_of_range("geometry.wheel_radius", "0")},
      {"wheel_radius = 0.05", "wheel_radius = -0.05", 6,
       out_of_range("geometry.wheel_radius", "-0.05")},
      {"caster_offset = 0.02", "caster_offset = 0", 7, out_of_range("geometry.caster_offset", "0")},
      {"caster_offset = 0.02", "caster_offset = -0.02", 7,
       out_of_range("geometry.caster_offset", "-0.02")},
      {"radius = 0.325", "radius = 0", 4, out_of_range("geometry.radius", "0")},
      {"radius = 0.325", "radius = -0.3", 4, out_of_range("geometry.radius", "-0.3")},
  };
  for (const Case& c : cases) {
    EXPECT_TRUE(Refuses(with(c.from, c.to), at_line(c.line), c.message));
  }
}

TEST(BadInput, NegativeMassOrInertia) {
  EXPECT_TRUE(
      Refuses(with("wheel = 1", "wheel = -1"), at_line(9), out_of_range("mass.wheel", "-1")));
  EXPECT_TRUE(Refuses(with("module = 50.0", "module = -50"), at_line(10),
                      out_of_range("mass.module", "-50")));
  for (const std::string key : {"wheel_spin_inertia", "wheel_yaw_inertia", "module_radius",
                                "module_yaw_inertia", "chassis", "chassis_yaw_inertia"}) {
    EXPECT_TRUE(Refuses(with("module = 50.0", "module = 50.0\n" + key + " = -0.001"), at_line(11),
                        out_of_range("mass." + key, "-0.001")));
  }
}

TEST(BadInput, NonPositiveLimitOrNegativeGain) {
  for (const std::string key :
       {"steer_rate", "drive_rate", "steer_torque", "drive_torque", "linear_speed", "angular_speed",
        "linear_acceleration", "angular_acceleration", "command_timeout"}) {
    EXPECT_TRUE(Refuses(with("steer_rate = 12.0", key + " = 0"), at_line(12),
                        out_of_range("limits." + key, "0")));
  }
  for (const std::string key : {"kp", "kv", "pose_gain"}) {
    EXPECT_TRUE(Refuses(with("mode = \"kinematic\"", key + " = -1"), at_line(14),
                        out_of_range("controller." + key, "-1")));
  }
}

TEST(BadInput, NanOrInf) {
  EXPECT_TRUE(Refuses(with("radius = 0.325", "radius = nan"), at_line(4),
                      "geometry.radius: must be a finite number, got nan"));
  EXPECT_TRUE(Refuses(with("wheel = 1", "wheel = inf"), at_line(9),
                      "mass.wheel: must be a finite number, got inf"));
  EXPECT_TRUE(Refuses(with("caster_offset = 0.02", "caster_offset = -inf"), at_line(7),
                      "geometry.caster_offset: must be a finite number, got -inf"));
  EXPECT_TRUE(Refuses(with("steer_rate = 12.0", "steer_rate = +inf"), at_line(12),
                      "limits.steer_rate: must be a finite number, got inf"));
  // an element of a list spread over lines is reported on its own line
  EXPECT_TRUE(Refuses(with("[0, 90, 180, 270]", "[\n  0,\n  90,\n  nan,\n  270,\n]"), at_line(8),
                      "geometry.angles_deg[2]: must be a finite number, got nan"));
}

// kBase with a drive motor from line 15
std::string with_drive_motor(std::string_view from = "", std::string_view to = "") {
  std::string motor =
      "[motors.drive]\n"            // 15
      "gear_ratio = 20\n"           // 16
      "stall_torque = 1.5\n"        // 17
      "peak_torque = 0.4\n"         // 18
      "continuous_torque = 0.13\n"  // 19
      "no_load_speed = 6000\n"      // 20
      "rotor_inertia = 1e-5\n"      // 21
      "efficiency = 0.8\n"          // 22
      "torque_constant = 0.03\n"    // 23
      "velocity_bandwidth = 10\n";  // 24
  if (!from.empty()) motor = replaced(motor, from, to);
  return std::string(kBase) + motor;
}

TEST(Motors, ParsedInSiUnits) {
  const RobotParams p = parse(with_drive_motor());
  ASSERT_TRUE(p.motors.drive.has_value());
  EXPECT_FALSE(p.motors.steer.has_value());
  EXPECT_TRUE(p.motors.enabled);
  EXPECT_DOUBLE_EQ(p.motors.drive->gear_ratio, 20);
  EXPECT_NEAR(p.motors.drive->no_load_speed, 6000 * 2 * M_PI / 60, 1e-12);  // rpm → rad/s
  EXPECT_DOUBLE_EQ(p.motors.drive->rotor_inertia, 1e-5);
  EXPECT_DOUBLE_EQ(p.motors.drive->velocity_bandwidth, 10);
  // and by --set, into a table the file does not have
  const RobotParams off = parse(with_drive_motor(), {"motors.enabled=false"});
  EXPECT_FALSE(off.motors.enabled);
  EXPECT_EQ(drive_motor(off), nullptr);
  EXPECT_DOUBLE_EQ(
      parse(with_drive_motor(), {"motors.drive.gear_ratio=35"}).motors.drive->gear_ratio, 35);
}

TEST(BadInput, MotorKeys) {
  // not finite
  EXPECT_TRUE(Refuses(with_drive_motor("gear_ratio = 20", "gear_ratio = nan"), at_line(16),
                      "motors.drive.gear_ratio: must be a finite number, got nan"));
  EXPECT_TRUE(Refuses(with_drive_motor("rotor_inertia = 1e-5", "rotor_inertia = inf"), at_line(21),
                      "motors.drive.rotor_inertia: must be a finite number, got inf"));
  // not positive: the ratio, the torques, the speed, the constant, the bandwidth
  for (const auto& [key, line] :
       std::vector<std::pair<std::string, int>>{{"gear_ratio", 16},
                                                {"stall_torque", 17},
                                                {"peak_torque", 18},
                                                {"continuous_torque", 19},
                                                {"torque_constant", 23},
                                                {"velocity_bandwidth", 24}}) {
    const std::string text = with_drive_motor();
    const std::size_t at = text.find(key + " = ", text.find("[motors.drive]"));
    const std::size_t end = text.find('\n', at);
    EXPECT_TRUE(Refuses(text.substr(0, at) + key + " = 0" + text.substr(end), at_line(line),
                        out_of_range("motors.drive." + key, "0")));
  }
  EXPECT_TRUE(Refuses(with_drive_motor("no_load_speed = 6000", "no_load_speed = -3000"),
                      at_line(20), out_of_range("motors.drive.no_load_speed", "-3000")));
  // η in (0, 1]
  EXPECT_TRUE(Refuses(with_drive_motor("efficiency = 0.8", "efficiency = 1.2"), at_line(22),
                      out_of_range("motors.drive.efficiency", "1.2")));
  EXPECT_TRUE(Refuses(with_drive_motor("efficiency = 0.8", "efficiency = 0"), at_line(22),
                      out_of_range("motors.drive.efficiency", "0")));
  // a negative inertia
  EXPECT_TRUE(Refuses(with_drive_motor("rotor_inertia = 1e-5", "rotor_inertia = -1e-5"),
                      at_line(21), out_of_range("motors.drive.rotor_inertia", "-1e-05")));
  // an unknown key, a missing one, a misspelt table
  EXPECT_TRUE(Refuses(with_drive_motor("gear_ratio = 20", "gear_ration = 20"), at_line(16),
                      "unknown key 'gear_ration' in [motors.drive] (did you mean 'gear_ratio'?)"));
  EXPECT_TRUE(Refuses(with_drive_motor("efficiency = 0.8\n", ""), at_line(15),
                      "missing required key 'efficiency' in [motors.drive]"));
  EXPECT_TRUE(Refuses(with_drive_motor("[motors.drive]", "[motors.drvie]"), at_line(15),
                      "unknown key 'drvie' in [motors] (did you mean 'drive'?)"));
  // and from the command line
  EXPECT_TRUE(Refuses(with_drive_motor(), {"motors.drive.efficiency=2"},
                      at_override("motors.drive.efficiency=2"),
                      out_of_range("motors.drive.efficiency", "2")));
  EXPECT_TRUE(Refuses(kBase, {"motors.steer.gear_ratio=20"},
                      at_override("motors.steer.gear_ratio=20"),
                      "missing required key 'stall_torque' in [motors.steer]"));
}

TEST(BadInput, AnglesListOfTheWrongLength) {
  EXPECT_TRUE(Refuses(with("[0, 90, 180, 270]", "[0, 90, 180]"), at_line(5),
                      "geometry.angles_deg: expected 4 angles (one per module, geometry.count = "
                      "4), got 3"));
  EXPECT_TRUE(Refuses(with("[0, 90, 180, 270]", "[0, 72, 144, 216, 288]"), at_line(5),
                      "geometry.angles_deg: expected 4 angles (one per module, geometry.count = "
                      "4), got 5"));
  EXPECT_TRUE(Refuses(with("[0, 90, 180, 270]", "[]"), at_line(5),
                      "geometry.angles_deg: expected 4 angles (one per module, geometry.count = "
                      "4), got 0"));
}

TEST(BadInput, OverlappingWheels) {
  // steer axes 2 h sin(5°) = 0.057 m apart, each wheel sweeping b + r = 0.07 m
  EXPECT_TRUE(Refuses(with("[0, 90, 180, 270]", "[0, 10, 180, 270]"), at_line(5),
                      "geometry.angles_deg: modules 0 and 1 overlap", Match::prefix));
  // default angles on a small base: no angles key, so the [geometry] header
  const std::string small = replaced(with("radius = 0.325", "radius = 0.05"), kBaseAngles, "");
  EXPECT_TRUE(
      Refuses(small, at_line(2), "geometry.angles_deg: modules 0 and 1 overlap", Match::prefix));
}

TEST(BadInput, UnknownMode) {
  EXPECT_TRUE(Refuses(with("\"kinematic\"", "\"fast\""), at_line(14),
                      "controller.mode: unknown mode 'fast' (expected 'kinematic' or "
                      "'operational_space')"));
  EXPECT_TRUE(Refuses(with("\"kinematic\"", "\"kinematik\""), at_line(14),
                      "controller.mode: unknown mode 'kinematik' (did you mean 'kinematic'?)"));
}

// ---- files and paths

// Sets (or with a null value, unsets) an environment variable for one scope, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value != nullptr) {
      setenv(name, value, 1);
    } else {
      unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(RobotPath, BareNameIsInTheAssets) {
  EXPECT_EQ(resolve_robot_path("paper-4"), asset_dir() / "robots" / "paper-4.toml");
  EXPECT_EQ(resolve_robot_path("paper-4", "/somewhere"), asset_dir() / "robots" / "paper-4.toml");
}

TEST(RobotPath, PathsAreRelativeToTheGivenFolder) {
  EXPECT_EQ(resolve_robot_path("my.toml"), std::filesystem::path("my.toml"));
  EXPECT_EQ(resolve_robot_path("my.toml", "/demos"), std::filesystem::path("/demos/my.toml"));
  EXPECT_EQ(resolve_robot_path("../robots/x", "/demos"),
            std::filesystem::path("/demos/../robots/x"));
  EXPECT_EQ(resolve_robot_path("/abs/x.toml", "/demos"), std::filesystem::path("/abs/x.toml"));
}

TEST(RobotPath, EnvironmentOverridesTheAssetDir) {
  const ScopedEnv env("OMNICASTER_ASSETS", "/opt/omni/assets");
  EXPECT_EQ(asset_dir(), std::filesystem::path("/opt/omni/assets"));
  EXPECT_EQ(resolve_robot_path("xr4000"),
            std::filesystem::path("/opt/omni/assets/robots/xr4000.toml"));
}

TEST(RobotPath, EmptyEnvironmentIsIgnored) {
  std::filesystem::path built_in;
  {
    const ScopedEnv unset("OMNICASTER_ASSETS", nullptr);
    built_in = asset_dir();
  }
  EXPECT_FALSE(built_in.empty());
  const ScopedEnv empty("OMNICASTER_ASSETS", "");
  EXPECT_EQ(asset_dir(), built_in);
}

TEST(LoadRobotFile, UnreadableFileIsNamed) {
  const std::filesystem::path missing = asset_dir() / "robots" / "no-such-robot.toml";
  try {
    (void)load_robot_file(missing);
    ADD_FAILURE() << "loaded a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing.string());
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.message(), "cannot read the robot file: No such file or directory");
  }
  try {
    (void)load_robot_file(asset_dir() / "robots");
    ADD_FAILURE() << "loaded a directory";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "cannot read the robot file: it is a directory");
  }
}

TEST(LoadRobotFile, ErrorsNameThePath) {
  const std::filesystem::path path =
      std::filesystem::path(testing::TempDir()) / "omnicaster_test_robot_file.toml";
  {
    std::ofstream out(path);
    out << with("caster_offset", "caster_ofset");
  }
  try {
    (void)load_robot_file(path, {"geometry.radius=0.3"});
    ADD_FAILURE() << "accepted a bad file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.line(), 7);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace omnicaster

// ---- [[module]]: the base as built

namespace omnicaster {
namespace {

// kBase followed by [[module]] tables (their first line is 15)
std::string with_modules(std::string_view tables) {
  return std::string(kBase) + std::string(tables);
}

TEST(RobotFile, ModuleTablesOverrideEachModuleAsBuilt) {
  const RobotParams p =
      parse(with_modules("[[module]]\n"                        // 15
                         "steer_offset_deg = 1.5\n"            // 16
                         "[[module]]\n"                        // 17
                         "angle_deg = 91.5\nradius = 0.328\n"  // 18, 19
                         "wheel_radius = 0.049\ncaster_offset = 0.023\n"));
  EXPECT_DOUBLE_EQ(p.geometry.modules[0].steer_offset, 1.5 * kPi / 180);
  EXPECT_FALSE(p.geometry.modules[0].wheel_radius.has_value());
  EXPECT_DOUBLE_EQ(p.geometry.beta[1], 91.5 * kPi / 180);
  EXPECT_DOUBLE_EQ(*p.geometry.modules[1].base_radius, 0.328);
  const ModuleGeometry g1 = module_geometry(p, 1), g2 = module_geometry(p, 2);
  EXPECT_DOUBLE_EQ(g1.base_radius, 0.328);
  EXPECT_DOUBLE_EQ(g1.wheel_radius, 0.049);
  EXPECT_DOUBLE_EQ(g1.caster_offset, 0.023);
  // the modules without a table keep the drawing
  EXPECT_DOUBLE_EQ(g2.base_radius, 0.325);
  EXPECT_DOUBLE_EQ(g2.wheel_radius, 0.05);
  EXPECT_DOUBLE_EQ(g2.caster_offset, 0.02);
  EXPECT_DOUBLE_EQ(p.geometry.beta[2], kPi);
  // tables that restate the drawing change nothing
  const RobotParams same = parse(with_modules(
      "[[module]]\nradius = 0.325\nwheel_radius = 0.05\ncaster_offset = 0.02\nangle_deg = 0\n"));
  const RobotParams plain = parse(kBase);
  for (int i = 0; i < 4; ++i) {
    const ModuleGeometry a = module_geometry(same, i), b = module_geometry(plain, i);
    EXPECT_EQ(a.beta, b.beta);
    EXPECT_EQ(a.base_radius, b.base_radius);
    EXPECT_EQ(a.wheel_radius, b.wheel_radius);
    EXPECT_EQ(a.caster_offset, b.caster_offset);
  }
}

TEST(RobotFile, RefusesBadModuleTables) {
  EXPECT_TRUE(Refuses(with_modules("[[module]]\nwheel_radios = 0.05\n"), at_line(16),
                      "unknown key 'wheel_radios' in [[module]] (did you mean 'wheel_radius'?)"));
  EXPECT_TRUE(Refuses(with_modules("[[module]]\ncaster_offset = -0.001\n"), at_line(16),
                      out_of_range("module[0].caster_offset", "-0.001")));
  EXPECT_TRUE(Refuses(with_modules("[[module]]\nsteer_offset_deg = 200\n"), at_line(16),
                      out_of_range("module[0].steer_offset_deg", "200")));
  EXPECT_TRUE(Refuses(with_modules("[[module]]\nradius = nan\n"), at_line(16),
                      "module[0].radius:", Match::prefix));
  EXPECT_TRUE(Refuses(with_modules("[[module]]\n[[module]]\n[[module]]\n[[module]]\n[[module]]\n"),
                      at_line(15),
                      "module: 5 [[module]] tables, but the robot has 4 modules (geometry.count)"));
  EXPECT_TRUE(Refuses("module = 3\n" + std::string(kBase), at_line(1),
                      "module: expected [[module]] tables, one per module in index order, got ",
                      Match::prefix));
}

}  // namespace
}  // namespace omnicaster
