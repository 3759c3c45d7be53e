// Demo scripts (README.md, Demo scripts): the shipped demos, the round trip through
// format_demo_script, and every bad input refused with its message and line. Each bad case is the
// valid kBase with one thing changed.
#include "app/files/demo_script.hpp"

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

#include "app/files/robot_file.hpp"
#include "tests/support/input_checks_for_tests.hpp"

namespace omnicaster {
namespace {

constexpr double kPi = std::numbers::pi;

// A valid script; the comment is the line number that the bad cases below refer to.
constexpr std::string_view kBase =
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

std::string with(std::string_view from, std::string_view to) {
  return replaced(std::string(kBase), from, to);
}

// kBase with `text` appended as a fourth event (its header on line 20) at t = 15.
std::string with_event(std::string_view text) {
  return std::string(kBase) + "[[event]]\nt = 15.0\n" + std::string(text) + "\n";
}

std::filesystem::path demos_dir() {
  return asset_dir() / "demos";
}

DemoScript parse(std::string_view text, const std::filesystem::path& dir = demos_dir()) {
  return parse_demo_script(text, "test.toml", dir);
}

// Parsing `text` throws one InputError at `file`:`line` whose message is `message` (or starts
// with it); what() is one line.
testing::AssertionResult Refuses(std::string_view text, int line, std::string_view message,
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

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every field but the line, exactly.
testing::AssertionResult SameEvent(const ScriptEvent& a, const ScriptEvent& b) {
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

testing::AssertionResult SameScript(const DemoScript& a, const DemoScript& b) {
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

// ---- valid scripts

TEST(DemoScript, ParsesTheBase) {
  const DemoScript s = parse(kBase);
  EXPECT_EQ(s.source, "test.toml");
  EXPECT_EQ(s.robot_path, asset_dir() / "robots" / "paper-4.toml");
  EXPECT_EQ(s.duration, 20.0);
  EXPECT_EQ(s.physics_rate, 500);
  EXPECT_EQ(s.controller, ControllerMode::kinematic);
  ASSERT_EQ(s.events.size(), 3u);

  const ScriptEvent& drive = s.events[0];
  EXPECT_EQ(drive.line, 5);
  EXPECT_EQ(drive.t, 0.0);
  ASSERT_TRUE(drive.twist.has_value());
  EXPECT_EQ(*drive.twist, Twist(0.3, 0.0, 0.1));
  EXPECT_EQ(drive.frame, TwistFrame::world);
  EXPECT_FALSE(drive.waypoint || drive.controller || drive.camera || drive.panels ||
               drive.screenshot || drive.caption);
  EXPECT_TRUE(drive.set.empty());

  const ScriptEvent& go = s.events[1];
  EXPECT_EQ(go.line, 9);
  EXPECT_EQ(go.t, 6.0);
  EXPECT_FALSE(go.twist.has_value());
  ASSERT_TRUE(go.waypoint.has_value());
  EXPECT_EQ(go.waypoint->x(), 1.0);
  EXPECT_EQ(go.waypoint->y(), 0.5);
  EXPECT_DOUBLE_EQ(go.waypoint->z(), kPi / 2);  // degrees in the file, radians inside
  EXPECT_EQ(go.camera, CameraMode::top);

  const ScriptEvent& osc = s.events[2];
  EXPECT_EQ(osc.line, 13);
  EXPECT_EQ(osc.controller, ControllerMode::operational_space);
  EXPECT_EQ(osc.set, std::vector<std::string>{"controller.kv=50.0"});
  PanelVisibility wheels_and_polar = PanelVisibility::none();
  wheels_and_polar.wheels = wheels_and_polar.polar = true;
  EXPECT_EQ(osc.panels, wheels_and_polar);
  EXPECT_EQ(osc.screenshot, "shot.png");
  EXPECT_EQ(osc.caption, "OSC");
}

TEST(DemoScript, DefaultsFromTheStructAndTheRobot) {
  const DemoScript s = parse("robot = \"paper-4\"\nduration = 5\n");
  EXPECT_EQ(s.duration, 5.0);  // an integer where a number is expected
  EXPECT_EQ(s.physics_rate, 1000);
  EXPECT_EQ(s.controller, ControllerMode::kinematic);
  EXPECT_TRUE(s.events.empty());

  // without `controller` the robot file's mode is the initial one
  const TempDir dir;
  const std::string robot = file_text(asset_dir() / "robots" / "paper-4.toml");
  dir.write("osc.toml", replaced(robot, "mode = \"kinematic\"", "mode = \"operational_space\""));
  const std::string script = "robot = \"osc.toml\"\nduration = 5\n";
  EXPECT_EQ(parse(script, dir.path()).controller, ControllerMode::operational_space);
  EXPECT_EQ(parse(script + "controller = \"kinematic\"\n", dir.path()).controller,
            ControllerMode::kinematic);
}

TEST(DemoScript, TwistFrameDefaultsToBase) {
  const DemoScript s = parse(with("frame = \"world\"\n", ""));
  EXPECT_EQ(s.events[0].frame, TwistFrame::base);
  EXPECT_EQ(parse(with("\"world\"", "\"base\"")).events[0].frame, TwistFrame::base);
}

TEST(DemoScript, EqualTimesAndTheLastInstantAreAllowed) {
  const DemoScript s = parse(replaced(with("t = 6.0", "t = 0.0"), "t = 12.0", "t = 20"));
  EXPECT_EQ(s.events[1].t, 0.0);
  EXPECT_EQ(s.events[2].t, 20.0);
}

TEST(DemoScript, InlineEventTables) {
  const DemoScript s = parse(
      "robot = \"paper-4\"\nduration = 2\nevent = [\n"
      "  { t = 0, twist = [0.1, 0, 0] },\n"
      "  { t = 1, caption = \"x\" },\n"
      "]\n");
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.events[0].line, 4);
  EXPECT_EQ(s.events[1].line, 5);
  EXPECT_EQ(s.events[1].caption, "x");
}

TEST(DemoScript, SetKeepsFileOrderAndCanonicalValues) {
  const DemoScript s =
      parse(with_event("set = { \"limits.steer_rate\" = 10, controller = { kv = 5e-1, mode = "
                       "\"operational_space\" }, \"controller.kp\" = 1_000.0 }"));
  EXPECT_EQ(s.events[3].set, (std::vector<std::string>{"limits.steer_rate=10", "controller.kv=0.5",
                                                       "controller.mode=\"operational_space\"",
                                                       "controller.kp=1000.0"}));
  // as a table of its own, one key a line
  const DemoScript table = parse(std::string(kBase) +
                                 "[[event]]\nt = 15.0\n[event.set]\n\"controller.kv\" = 3\n"
                                 "\"limits.drive_rate\" = 30.5\n");
  EXPECT_EQ(table.events[3].set,
            (std::vector<std::string>{"controller.kv=3", "limits.drive_rate=30.5"}));
}

TEST(DemoScript, SetAtTheStartMayChangeAnyKey) {
  const DemoScript s = parse(
      replaced(with("frame = \"world\"", "set = { \"geometry.caster_offset\" = 0.03 }"),
               "set = { \"controller.kv\" = 50.0 }", "set = { \"limits.linear_speed\" = 0.5 }"));
  EXPECT_EQ(s.events[0].set, std::vector<std::string>{"geometry.caster_offset=0.03"});
  EXPECT_EQ(s.events[2].set, std::vector<std::string>{"limits.linear_speed=0.5"});
}

TEST(DemoScript, EmptyPanelsAndCaptionClear) {
  const DemoScript s =
      parse(replaced(with("[\"wheels\", \"polar\"]", "[]"), "caption = \"OSC\"", "caption = \"\""));
  EXPECT_EQ(s.events[2].panels, PanelVisibility::none());
  EXPECT_EQ(s.events[2].caption, "");
}

TEST(DemoScript, CaptionLengthCountsCharacters) {
  std::string two_hundred;
  for (int i = 0; i < 200; ++i) two_hundred += "\xc3\xa9";  // é: 2 bytes, 1 character
  EXPECT_EQ(parse(with("\"OSC\"", "\"" + two_hundred + "\"")).events[2].caption, two_hundred);
}

// ---- files and paths

TEST(LoadDemoScript, RobotPathIsRelativeToTheScript) {
  const TempDir dir;
  std::filesystem::create_directories(dir.path() / "robots");
  std::filesystem::copy_file(asset_dir() / "robots" / "paper-3.toml",
                             dir.path() / "robots" / "mine.toml");
  const std::filesystem::path script =
      dir.write("demo.toml", "robot = \"robots/mine.toml\"\nduration = 1\n");
  const DemoScript s = load_demo_script(script);
  EXPECT_EQ(s.source, script.string());
  EXPECT_EQ(s.robot_path, dir.path() / "robots" / "mine.toml");
  EXPECT_EQ(load_robot_file(s.robot_path).geometry.count, 3);
}

TEST(LoadDemoScript, UnreadableFileIsNamed) {
  const std::filesystem::path missing = demos_dir() / "no-such-demo.toml";
  try {
    (void)load_demo_script(missing);
    ADD_FAILURE() << "loaded a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing.string());
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.message(), "cannot read the demo script: No such file or directory");
  }
}

TEST(LoadDemoScript, ErrorsNameThePath) {
  const TempDir dir;
  const std::filesystem::path script = dir.write("demo.toml", with("duration", "durtion"));
  try {
    (void)load_demo_script(script);
    ADD_FAILURE() << "accepted a bad file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), script.string());
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.message(), "unknown key 'durtion' (did you mean 'duration'?)");
  }
}

// ---- the shipped demos

std::vector<std::filesystem::path> shipped_demos() {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(demos_dir())) {
    if (entry.path().extension() == ".toml") paths.push_back(entry.path());
  }
  std::ranges::sort(paths);
  return paths;
}

DemoScript shipped(std::string_view name) {
  return load_demo_script(demos_dir() / (std::string(name) + ".toml"));
}

TEST(ShippedDemos, AllLoad) {
  std::set<std::string> names;
  for (const std::filesystem::path& path : shipped_demos()) {
    SCOPED_TRACE(path.string());
    names.insert(path.stem().string());
    DemoScript s;
    ASSERT_NO_THROW(s = load_demo_script(path));
    EXPECT_FALSE(s.events.empty() && s.trajectory.empty());
    EXPECT_NO_THROW((void)load_robot_file(s.robot_path));
    // a header comment says what the demo shows
    EXPECT_TRUE(file_text(path).starts_with("# " + path.stem().string() + ": "));
  }
  EXPECT_EQ(names, (std::set<std::string>{"calibration", "figure8", "figure8-trajectory",
                                          "internal-forces", "lateral", "osc-vs-kinematic", "ramp",
                                          "small-offset", "spin", "square", "steer-fault",
                                          "threshold", "tour", "waypoints", "wet-floor"}));
}

// Every twist within the robot's limits, and the motion ends with a zero twist (a trajectory:
// its samples end before the script does, where the base holds its last pose at rest).
TEST(ShippedDemos, StayWithinTheLimitsAndEndAtRest) {
  for (const std::filesystem::path& path : shipped_demos()) {
    SCOPED_TRACE(path.string());
    const DemoScript s = load_demo_script(path);
    const RobotParams robot = load_robot_file(s.robot_path);
    if (!s.trajectory.empty()) {
      EXPECT_LT(s.trajectory.back().t, s.duration);
      continue;
    }
    const ScriptEvent* last_motion = nullptr;
    for (const ScriptEvent& e : s.events) {
      EXPECT_LE(e.t, s.duration);
      if (e.twist) {
        EXPECT_LE(e.twist->head<2>().norm(), robot.limits.linear_speed) << "t = " << e.t;
        EXPECT_LE(std::abs(e.twist->z()), robot.limits.angular_speed) << "t = " << e.t;
      }
      if (e.twist || e.waypoint) last_motion = &e;
    }
    ASSERT_NE(last_motion, nullptr);
    ASSERT_TRUE(last_motion->twist.has_value());
    EXPECT_EQ(*last_motion->twist, Twist::Zero());
  }
}

// The world pose reached by holding each twist until the next motion event (exact SE(2) steps
// for base-frame twists), starting at the origin; no acceleration limits. Waypoints end it.
Pose2 integrate_twists(const DemoScript& s) {
  Pose2 pose = Pose2::Zero();
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const ScriptEvent& e = s.events[i];
    if (e.waypoint) return pose;
    if (!e.twist) continue;
    std::size_t next = i + 1;
    while (next < s.events.size() && !s.events[next].twist && !s.events[next].waypoint) ++next;
    const double h = (next < s.events.size() ? s.events[next].t : s.duration) - e.t;
    const Twist& v = *e.twist;
    const double dtheta = v.z() * h;
    Eigen::Vector2d step_world;
    if (e.frame == TwistFrame::world) {
      step_world = v.head<2>() * h;
    } else {
      // ∫ R(θ0 + w τ) v dτ over [0, h]
      Eigen::Vector2d step_base = v.head<2>() * h;
      if (std::abs(dtheta) > 1e-12) {
        const double s_over = std::sin(dtheta) / v.z();
        const double c_over = (1 - std::cos(dtheta)) / v.z();
        step_base = {s_over * v.x() - c_over * v.y(), c_over * v.x() + s_over * v.y()};
      }
      step_world = Eigen::Rotation2Dd(pose.z()) * step_base;
    }
    pose.head<2>() += step_world;
    pose.z() += dtheta;
  }
  return pose;
}

TEST(ShippedDemos, ClosedPathsReturnToTheStart) {
  for (const std::string name :
       {"figure8", "lateral", "osc-vs-kinematic", "small-offset", "spin", "square"}) {
    SCOPED_TRACE(name);
    const Pose2 end = integrate_twists(shipped(name));
    EXPECT_LT(end.head<2>().norm(), 1e-3);
    EXPECT_LT(std::abs(end.z()), 1e-3);
  }
}

TEST(ShippedDemos, Figure8IsASmoothSlowFigure8) {
  const DemoScript s = shipped("figure8");
  EXPECT_EQ(s.robot_path, asset_dir() / "robots" / "paper-4.toml");
  EXPECT_EQ(s.duration, 20.0);
  ASSERT_GE(s.events.size(), 100u);
  Pose2 pose = Pose2::Zero();
  double min_x = 0, max_x = 0, min_y = 0, max_y = 0;
  const ScriptEvent* previous = nullptr;
  for (const ScriptEvent& e : s.events) {
    ASSERT_TRUE(e.twist.has_value());
    EXPECT_EQ(e.frame, TwistFrame::base);
    EXPECT_LE(e.twist->head<2>().norm(), 0.5);
    EXPECT_LE(std::abs(e.twist->z()), 1.0);
    if (previous != nullptr) {
      // short steps of a smooth curve: the command changes little from one to the next
      EXPECT_LE(e.t - previous->t, 0.1 + 1e-9);
      EXPECT_LE((*e.twist - *previous->twist).norm(), 0.05) << "t = " << e.t;
      const double h = e.t - previous->t;
      pose.head<2>() += Eigen::Rotation2Dd(pose.z()) * previous->twist->head<2>() * h;
      pose.z() += previous->twist->z() * h;
      min_x = std::min(min_x, pose.x());
      max_x = std::max(max_x, pose.x());
      min_y = std::min(min_y, pose.y());
      max_y = std::max(max_y, pose.y());
    }
    previous = &e;
  }
  // two lobes, left and right of the start, each reaching above and below it
  EXPECT_GT(max_x, 0.5);
  EXPECT_LT(min_x, -0.5);
  EXPECT_GT(max_y, 0.2);
  EXPECT_LT(min_y, -0.2);
}

TEST(ShippedDemos, SquareIsOneMetreInTheWorldFrame) {
  const DemoScript s = shipped("square");
  std::vector<Eigen::Vector2d> corners = {Eigen::Vector2d::Zero()};
  for (std::size_t i = 0; i + 1 < s.events.size(); ++i) {
    const ScriptEvent& e = s.events[i];
    ASSERT_TRUE(e.twist.has_value());
    EXPECT_EQ(e.twist->z(), 0.0);  // the heading is kept
    if (e.twist->isZero()) continue;
    EXPECT_EQ(e.frame, TwistFrame::world);
    corners.push_back(corners.back() + e.twist->head<2>() * (s.events[i + 1].t - e.t));
  }
  const std::vector<Eigen::Vector2d> expected = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  ASSERT_EQ(corners.size(), expected.size());
  for (std::size_t i = 0; i < corners.size(); ++i) {
    EXPECT_LT((corners[i] - expected[i]).norm(), 1e-12) << "corner " << i;
  }
}

TEST(ShippedDemos, LateralIsPurelySideways) {
  for (const ScriptEvent& e : shipped("lateral").events) {
    ASSERT_TRUE(e.twist.has_value());
    EXPECT_EQ(e.twist->x(), 0.0);
    EXPECT_EQ(e.twist->z(), 0.0);
  }
}

TEST(ShippedDemos, SpinTurnsBothWaysInPlace) {
  bool ccw = false;
  bool cw = false;
  for (const ScriptEvent& e : shipped("spin").events) {
    ASSERT_TRUE(e.twist.has_value());
    EXPECT_TRUE(e.twist->head<2>().isZero());
    ccw = ccw || e.twist->z() > 0;
    cw = cw || e.twist->z() < 0;
  }
  EXPECT_TRUE(ccw && cw);
}

TEST(ShippedDemos, WaypointsAreHeld) {
  const DemoScript s = shipped("waypoints");
  int waypoints = 0;
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    if (!s.events[i].waypoint) continue;
    ++waypoints;
    const double until = i + 1 < s.events.size() ? s.events[i + 1].t : s.duration;
    EXPECT_GE(until - s.events[i].t, 3.0) << "waypoint at t = " << s.events[i].t;
  }
  EXPECT_GE(waypoints, 3);
}

TEST(ShippedDemos, OscVsKinematicDrivesTheSamePathTwice) {
  const DemoScript s = shipped("osc-vs-kinematic");
  EXPECT_EQ(s.controller, ControllerMode::kinematic);
  std::vector<const ScriptEvent*> before;
  std::vector<const ScriptEvent*> after;
  std::optional<double> switch_time;
  for (const ScriptEvent& e : s.events) {
    if (e.controller) {
      EXPECT_FALSE(switch_time.has_value());
      EXPECT_EQ(*e.controller, ControllerMode::operational_space);
      switch_time = e.t;
    }
    if (e.twist) (switch_time ? after : before).push_back(&e);
  }
  ASSERT_TRUE(switch_time.has_value());
  ASSERT_EQ(before.size(), after.size());
  ASSERT_FALSE(before.empty());
  const double shift = after[0]->t - before[0]->t;
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(*before[i]->twist, *after[i]->twist);
    EXPECT_EQ(before[i]->frame, after[i]->frame);
    EXPECT_DOUBLE_EQ(after[i]->t - before[i]->t, shift);
  }
}

TEST(ShippedDemos, SmallOffsetSteersFast) {
  const DemoScript s = shipped("small-offset");
  const RobotParams robot = load_robot_file(s.robot_path);
  EXPECT_EQ(robot.name, "small-offset");
  EXPECT_DOUBLE_EQ(robot.geometry.caster_offset, 0.005);
  bool lateral = false;
  bool diagonal = false;
  for (const ScriptEvent& e : s.events) {
    if (!e.twist) continue;
    lateral = lateral || (e.twist->x() == 0 && e.twist->y() != 0);
    diagonal = diagonal || (e.twist->x() != 0 && e.twist->y() != 0);
  }
  EXPECT_TRUE(lateral && diagonal);
}

TEST(ShippedDemos, TourShowsEverything) {
  const DemoScript s = shipped("tour");
  EXPECT_EQ(s.duration, 30.0);
  std::set<CameraMode> cameras;
  PanelVisibility panels = PanelVisibility::none();
  std::vector<std::string> screenshots;
  int captions = 0;
  bool spin = false;
  bool world = false;
  std::set<std::pair<int, int>> directions;  // signs of (vx, vy) among base-frame twists
  std::optional<double> switch_time;
  for (const ScriptEvent& e : s.events) {
    if (e.camera) cameras.insert(*e.camera);
    for (const PanelName& p : kPanels) {
      if (e.panels && (*e.panels).*p.shown) panels.*p.shown = true;
    }
    if (e.screenshot) screenshots.push_back(*e.screenshot);
    if (e.caption && !e.caption->empty()) ++captions;
    if (e.controller == ControllerMode::operational_space) switch_time = e.t;
    if (!e.twist) continue;
    const Twist& v = *e.twist;
    spin = spin || (v.head<2>().isZero() && v.z() != 0);
    world = world || e.frame == TwistFrame::world;
    if (e.frame == TwistFrame::base && !v.head<2>().isZero()) {
      directions.insert({(v.x() > 0) - (v.x() < 0), (v.y() > 0) - (v.y() < 0)});
    }
  }
  EXPECT_EQ(cameras,
            (std::set<CameraMode>{CameraMode::follow, CameraMode::fixed, CameraMode::top}));
  EXPECT_EQ(panels, (PanelVisibility{true, true, true, true, true, true, true, true}));
  EXPECT_EQ(screenshots, (std::vector<std::string>{"tour_start.png", "tour_end.png"}));
  EXPECT_GE(captions, 3);
  EXPECT_TRUE(spin);
  EXPECT_TRUE(world);
  EXPECT_GE(directions.size(), 6u);  // forward, left, back, right and two diagonals
  ASSERT_TRUE(switch_time.has_value());
  EXPECT_NEAR(*switch_time, 15.0, 1.0);
}

// ---- the round trip: format → parse gives the same script

TEST(FormatDemoScript, ShippedDemosRoundTrip) {
  for (const std::filesystem::path& path : shipped_demos()) {
    SCOPED_TRACE(path.string());
    const DemoScript s = load_demo_script(path);
    const std::string text = format_demo_script(s, s.robot_path.string());
    const DemoScript back = parse(text, "/nowhere");
    EXPECT_TRUE(SameScript(s, back));
    EXPECT_EQ(format_demo_script(back, s.robot_path.string()), text);  // and it is stable
  }
}

TEST(FormatDemoScript, AwkwardValuesRoundTrip) {
  DemoScript s;
  s.robot_path = asset_dir() / "robots" / "paper-4.toml";
  s.duration = 0.1 + 0.2;  // 0.30000000000000004
  s.physics_rate = 10000;
  s.controller = ControllerMode::operational_space;
  ScriptEvent twist;
  twist.twist = Twist(1e-300, -0.0, 1.0 / 3.0);
  twist.frame = TwistFrame::world;
  twist.caption = "quotes \" and \\ backslashes, é, \xe2\x86\x92";
  ScriptEvent waypoint;
  waypoint.t = 0.1;
  waypoint.waypoint = Pose2(-1234.56789, 2.0 / 3.0, 33.3 * (kPi / 180));
  waypoint.panels = PanelVisibility::none();
  waypoint.camera = CameraMode::fixed;
  ScriptEvent set;
  set.t = 0.1;
  set.set = {"limits.steer_rate=11", "controller.kv=0.30000000000000004",
             "controller.mode=\"kinematic\""};
  set.screenshot = "a b.png";
  set.controller = ControllerMode::kinematic;
  set.reset = true;
  s.events = {twist, waypoint, set};

  const DemoScript back = parse(format_demo_script(s, "paper-4"));
  EXPECT_TRUE(SameScript(s, back));
  EXPECT_TRUE(std::signbit(back.events[0].twist->y()));
}

TEST(FormatDemoScript, WaypointDegreesReadBackToTheSameRadians) {
  // every heading that a file can give comes back exactly
  for (double degrees = -720; degrees <= 720; degrees += 1.37) {
    DemoScript s;
    s.robot_path = asset_dir() / "robots" / "paper-4.toml";
    s.duration = 1;
    ScriptEvent e;
    e.waypoint = Pose2(0, 0, degrees * (kPi / 180));
    s.events = {e};
    const DemoScript back = parse(format_demo_script(s, "paper-4"));
    ASSERT_EQ(back.events[0].waypoint->z(), e.waypoint->z()) << degrees;
  }
}

TEST(FormatDemoScript, CanonicalisesSetValues) {
  DemoScript s;
  s.robot_path = asset_dir() / "robots" / "paper-4.toml";
  s.duration = 1;
  ScriptEvent e;
  e.set = {"controller.mode = operational_space", " geometry.angles_deg=[0,90, 180 ,270]"};
  s.events = {e};
  const DemoScript back = parse(format_demo_script(s, "paper-4"));
  EXPECT_EQ(back.events[0].set,
            (std::vector<std::string>{"controller.mode=\"operational_space\"",
                                      "geometry.angles_deg=[0, 90, 180, 270]"}));
  e.set = {"controller.kv"};
  s.events = {e};
  EXPECT_THROW((void)format_demo_script(s, "paper-4"), std::invalid_argument);
  e.set = {"controller.kv=[1,"};
  s.events = {e};
  EXPECT_THROW((void)format_demo_script(s, "paper-4"), std::invalid_argument);
}

// ---- bad input, each by its message and line

TEST(BadScript, SyntaxError) {
  EXPECT_TRUE(
      Refuses(with("[0.3, 0.0, 0.1]", "[0.3, 0.0 0.1]"), 7, "TOML syntax error: ", Match::prefix));
  EXPECT_TRUE(Refuses(with("t = 6.0", "t = "), 10, "TOML syntax error: ", Match::prefix));
  EXPECT_TRUE(
      Refuses(with("t = 6.0", "t = 6.0\nt = 7.0"), 11, "TOML syntax error: ", Match::prefix));
}

TEST(BadScript, UnknownKeyWithSuggestion) {
  EXPECT_TRUE(
      Refuses(with("duration", "duraton"), 2, "unknown key 'duraton' (did you mean 'duration'?)"));
  EXPECT_TRUE(Refuses(with("camera", "camrea"), 12,
                      "unknown key 'camrea' in [[event]] (did you mean 'camera'?)"));
  EXPECT_TRUE(Refuses(with("waypoint", "waypiont"), 11,
                      "unknown key 'waypiont' in [[event]] (did you mean 'waypoint'?)"));
  EXPECT_TRUE(Refuses(with("[[event]]\nt = 0.0", "[[events]]\nt = 0.0"), 5,
                      "unknown key 'events' (did you mean 'event'?)"));
}

// the casters' angles at the start: one per module, each a steer angle
TEST(BadScript, SteerAtTheStartIsOneAnglePerModule) {
  EXPECT_TRUE(Refuses(with("physics_rate = 500", "steer_deg = [0.0, 10.0]"), 3,
                      "steer_deg: expected 4 numbers (one steer angle per module [deg]), got 2"));
  EXPECT_TRUE(Refuses(with("physics_rate = 500", "steer_deg = [0.0, 10.0, 1e9, 0.0]"), 3,
                      "steer_deg[2]: must be within ±360° (a physical range), got 1e+09"));
}

TEST(BadScript, UnknownKeyWithoutANearOne) {
  EXPECT_TRUE(
      Refuses(with("physics_rate = 500", "colour = 3"), 3,
              "unknown key 'colour' (known keys: robot, plant, world, duration, physics_rate, "
              "controller, event, trajectory, sample, steer_deg)"));
  EXPECT_TRUE(Refuses(with("camera = \"top\"", "speed = 3"), 12,
                      "unknown key 'speed' in [[event]] (known keys: t, twist, frame, waypoint, "
                      "controller, set, reset, camera, panels, screenshot, caption, fault)"));
  // keys in the wrong place: a top-level key after [[event]] belongs to the event
  EXPECT_TRUE(Refuses(with("camera = \"top\"", "duration = 30.0"), 12,
                      "unknown key 'duration' in [[event]] (top-level keys go before the first "
                      "[[event]])"));
  EXPECT_TRUE(Refuses(with("physics_rate = 500", "twist = [0, 0, 0]"), 3,
                      "unknown key 'twist' (it belongs in an [[event]])"));
  // the first unknown key in the file is reported, not the first by name
  EXPECT_TRUE(Refuses(with("camera = \"top\"", "zz = 1\naa = 2"), 12,
                      "unknown key 'zz' in [[event]] (known keys: t, twist, frame, waypoint, "
                      "controller, set, reset, camera, panels, screenshot, caption, fault)"));
  // control characters in a key are escaped, so the error stays one line
  EXPECT_TRUE(
      Refuses(with("camera = \"top\"", "\"a\\nb\" = 3"), 12,
              "unknown key 'a\\x0ab' in [[event]] (known keys: t, twist, frame, "
              "waypoint, controller, set, reset, camera, panels, screenshot, caption, fault)"));
}

TEST(BadScript, EventsThatAreNotTables) {
  EXPECT_TRUE(Refuses("robot = \"paper-4\"\nduration = 1\n[event]\nt = 0\n", 3,
                      "event: expected an array of tables ([[event]]), got a table"));
  EXPECT_TRUE(Refuses("robot = \"paper-4\"\nduration = 1\nevent = 3\n", 3,
                      "event: expected an array of tables ([[event]]), got an integer"));
  EXPECT_TRUE(
      Refuses("robot = \"paper-4\"\nduration = 1\nevent = [\n{ t = 0, caption = \"\" },\n"
              "  2,\n]\n",
              5, "event[1]: expected a table, got an integer"));
}

TEST(BadScript, WrongType) {
  EXPECT_TRUE(Refuses(with("robot = \"paper-4\"", "robot = 4"), 1,
                      "robot: expected a string, got an integer"));
  EXPECT_TRUE(Refuses(with("duration = 20.0", "duration = \"20\""), 2,
                      "duration: expected a number, got a string"));
  EXPECT_TRUE(Refuses(with("physics_rate = 500", "physics_rate = 500.0"), 3,
                      "physics_rate: expected an integer, got a float"));
  EXPECT_TRUE(Refuses(with("controller = \"kinematic\"", "controller = 1"), 4,
                      "controller: expected a string, got an integer"));
  EXPECT_TRUE(Refuses(with("t = 0.0", "t = \"0\""), 6, "t: expected a number, got a string"));
  EXPECT_TRUE(Refuses(with("t = 0.0", "t = 1979-05-27"), 6, "t: expected a number, got a date"));
  EXPECT_TRUE(Refuses(with("[0.3, 0.0, 0.1]", "\"fast\""), 7,
                      "twist: expected an array of 3 numbers (vx, vy, w), got a string"));
  EXPECT_TRUE(Refuses(with("[0.3, 0.0, 0.1]", "[0.3, \"0\", 0.1]"), 7,
                      "twist[1]: expected a number, got a string"));
  EXPECT_TRUE(Refuses(with("\"world\"", "true"), 8, "frame: expected a string, got a boolean"));
  EXPECT_TRUE(Refuses(with("[1.0, 0.5, 90.0]", "{ x = 1 }"), 11,
                      "waypoint: expected an array of 3 numbers (x, y, theta_deg), got a table"));
  EXPECT_TRUE(Refuses(with("camera = \"top\"", "camera = 2"), 12,
                      "camera: expected a string, got an integer"));
  EXPECT_TRUE(Refuses(with("controller = \"operational_space\"", "controller = []"), 15,
                      "controller: expected a string, got an array"));
  EXPECT_TRUE(Refuses(with("{ \"controller.kv\" = 50.0 }", "\"controller.kv=50\""), 16,
                      "set: expected an inline table of \"section.key\" = value, got a string"));
  EXPECT_TRUE(Refuses(with("[\"wheels\", \"polar\"]", "\"wheels\""), 17,
                      "panels: expected an array of panel names, got a string"));
  EXPECT_TRUE(Refuses(with("[\"wheels\", \"polar\"]", "[\"wheels\", 3]"), 17,
                      "panels[1]: expected a string, got an integer"));
  EXPECT_TRUE(
      Refuses(with("\"shot.png\"", "1"), 18, "screenshot: expected a string, got an integer"));
  EXPECT_TRUE(Refuses(with("\"OSC\"", "1.5"), 19, "caption: expected a string, got a float"));
}

TEST(BadScript, ArrayOfTheWrongSize) {
  EXPECT_TRUE(Refuses(with("[0.3, 0.0, 0.1]", "[0.3, 0.0]"), 7,
                      "twist: expected 3 numbers (vx, vy, w), got 2"));
  EXPECT_TRUE(
      Refuses(with("[0.3, 0.0, 0.1]", "[]"), 7, "twist: expected 3 numbers (vx, vy, w), got 0"));
  EXPECT_TRUE(Refuses(with("[1.0, 0.5, 90.0]", "[1.0, 0.5, 90.0, 0.0]"), 11,
                      "waypoint: expected 3 numbers (x, y, theta_deg), got 4"));
}

TEST(BadScript, NanOrInf) {
  EXPECT_TRUE(Refuses(with("duration = 20.0", "duration = inf"), 2,
                      "duration: must be a finite number, got inf"));
  EXPECT_TRUE(Refuses(with("t = 6.0", "t = nan"), 10, "t: must be a finite number, got nan"));
  EXPECT_TRUE(Refuses(with("[0.3, 0.0, 0.1]", "[nan, 0.0, 0.1]"), 7,
                      "twist[0]: must be a finite number, got nan"));
  EXPECT_TRUE(Refuses(with("[1.0, 0.5, 90.0]", "[1.0, 0.5, -inf]"), 11,
                      "waypoint[2]: must be a finite number, got -inf"));
  // an element of an array spread over lines is reported on its own line
  EXPECT_TRUE(Refuses(with("[0.3, 0.0, 0.1]", "[\n  0.3,\n  +inf,\n  0.1,\n]"), 9,
                      "twist[1]: must be a finite number, got inf"));
}

TEST(BadScript, MissingRequiredKey) {
  EXPECT_TRUE(Refuses(with("robot = \"paper-4\"\n", ""), 1, "missing required key 'robot'"));
  EXPECT_TRUE(Refuses(with("duration = 20.0\n", ""), 1, "missing required key 'duration'"));
  EXPECT_TRUE(Refuses(with("t = 6.0\n", ""), 9, "missing required key 't' in [[event]]"));
}

TEST(BadScript, DurationAndRateOutOfRange) {
  EXPECT_TRUE(Refuses(with("duration = 20.0", "duration = 0"), 2,
                      "duration: must be > 0 and <= 3600 s, got 0"));
  EXPECT_TRUE(Refuses(with("duration = 20.0", "duration = -5.0"), 2,
                      "duration: must be > 0 and <= 3600 s, got -5"));
  EXPECT_TRUE(Refuses(with("duration = 20.0", "duration = 3600.5"), 2,
                      "duration: must be > 0 and <= 3600 s, got 3600.5"));
  EXPECT_TRUE(Refuses(with("physics_rate = 500", "physics_rate = 99"), 3,
                      "physics_rate: must be between 100 and 10000 Hz, got 99"));
  EXPECT_TRUE(Refuses(with("physics_rate = 500", "physics_rate = 10001"), 3,
                      "physics_rate: must be between 100 and 10000 Hz, got 10001"));
  EXPECT_TRUE(Refuses(with("physics_rate = 500", "physics_rate = 99999999999999"), 3,
                      "physics_rate: must be between 100 and 10000 Hz, got 99999999999999"));
}

TEST(BadScript, EventsOutOfTimeOrder) {
  EXPECT_TRUE(Refuses(with("t = 12.0", "t = 5.0"), 14,
                      "t: 5 is before the previous event's t = 6 (events must be in time order)"));
  EXPECT_TRUE(Refuses(with("t = 0.0", "t = -1"), 6, "t: must be >= 0, got -1"));
}

TEST(BadScript, EventsPastTheDuration) {
  EXPECT_TRUE(Refuses(with("t = 12.0", "t = 25"), 14,
                      "t: 25 is past the end of the script (duration = 20)"));
  EXPECT_TRUE(Refuses(with("t = 12.0", "t = 20.000001"), 14,
                      "t: 20.000001 is past the end of the script (duration = 20)"));
}

TEST(BadScript, UnknownNames) {
  EXPECT_TRUE(Refuses(with("\"kinematic\"", "\"kinematik\""), 4,
                      "controller: unknown mode 'kinematik' (did you mean 'kinematic'?)"));
  EXPECT_TRUE(Refuses(with("\"operational_space\"", "\"fast\""), 15,
                      "controller: unknown mode 'fast' (expected 'kinematic' or "
                      "'operational_space')"));
  EXPECT_TRUE(Refuses(with("\"world\"", "\"wrold\""), 8,
                      "frame: unknown frame 'wrold' (did you mean 'world'?)"));
  EXPECT_TRUE(Refuses(with("\"world\"", "\"map\""), 8,
                      "frame: unknown frame 'map' (expected 'base' or 'world')"));
  EXPECT_TRUE(Refuses(with("\"top\"", "\"tpo\""), 12,
                      "camera: unknown camera 'tpo' (did you mean 'top'?)"));
  EXPECT_TRUE(Refuses(with("\"top\"", "\"side\""), 12,
                      "camera: unknown camera 'side' (expected 'follow', 'fixed' or 'top')"));
  EXPECT_TRUE(Refuses(with("\"polar\"]", "\"polr\"]"), 17,
                      "panels[1]: unknown panel 'polr' (did you mean 'polar'?)"));
  EXPECT_TRUE(Refuses(
      with("\"polar\"]", "\"map\"]"), 17,
      "panels[1]: unknown panel 'map' (expected 'wheels', 'ellipses', 'ellipsoids', 'polar', "
      "'design', 'controller', 'timeseries', 'status', 'motors', 'capacity' or "
      "'plan')"));
  EXPECT_TRUE(
      Refuses(with("\"polar\"]", "\"wheels\"]"), 17, "panels[1]: 'wheels' is listed twice"));
}

TEST(BadScript, EventActions) {
  // an event must do something
  EXPECT_TRUE(Refuses(replaced(with("waypoint = [1.0, 0.5, 90.0]\n", ""), "camera = \"top\"\n", ""),
                      9,
                      "[[event]] without an action (give one of: twist, waypoint, controller, "
                      "set, reset, camera, panels, screenshot, caption, fault)"));
  EXPECT_TRUE(Refuses(with_event(""), 20,
                      "[[event]] without an action (give one of: twist, waypoint, controller, "
                      "set, reset, camera, panels, screenshot, caption, fault)"));
  // one motion command per event, reported at the second
  EXPECT_TRUE(Refuses(with("camera = \"top\"", "twist = [0, 0, 0]"), 12,
                      "twist and waypoint in one event: both command the motion, give each its "
                      "own event"));
  EXPECT_TRUE(Refuses(with("frame = \"world\"", "waypoint = [0, 0, 0]"), 8,
                      "twist and waypoint in one event: both command the motion, give each its "
                      "own event"));
  // a frame qualifies a twist
  EXPECT_TRUE(Refuses(with("camera = \"top\"", "frame = \"world\""), 12,
                      "frame: only allowed together with 'twist'"));
}

TEST(BadScript, ScreenshotNames) {
  struct Case {
    std::string name;  // as TOML text
    std::string message;
  };
  const std::vector<Case> cases = {
      {"\"\"", "screenshot: the file name is empty, got ''"},
      {"\"/tmp/shot.png\"",
       "screenshot: must be a plain file name, not an absolute path, got '/tmp/shot.png'"},
      {"\"shots/shot.png\"",
       "screenshot: must be a plain file name, without '/' or '\\', got 'shots/shot.png'"},
      {"\"..\\\\shot.png\"",
       "screenshot: must be a plain file name, without '/' or '\\', got '..\\shot.png'"},
      {"\"shot..png\"", "screenshot: must not contain '..', got 'shot..png'"},
      {"\"..png\"", "screenshot: must not contain '..', got '..png'"},
      {"\"shot.jpg\"", "screenshot: must end in '.png', got 'shot.jpg'"},
      {"\"shot.PNG\"", "screenshot: must end in '.png', got 'shot.PNG'"},
      {"\"shot\"", "screenshot: must end in '.png', got 'shot'"},
      {"\".png\"", "screenshot: needs a name before '.png', got '.png'"},
      {"\"a\\tb.png\"", "screenshot: must not contain control characters, got 'a\\x09b.png'"},
      {"\"" + std::string(252, 'x') + ".png\"",
       "screenshot: must be at most 255 bytes long, got '" + std::string(252, 'x') + ".png'"},
  };
  for (const Case& c : cases) {
    EXPECT_TRUE(Refuses(with("\"shot.png\"", c.name), 18, c.message));
  }
  // one file per name
  EXPECT_TRUE(Refuses(with_event("screenshot = \"shot.png\""), 22,
                      "screenshot: 'shot.png' is written twice (also at line 13)"));
}

TEST(BadScript, Captions) {
  EXPECT_TRUE(Refuses(with("\"OSC\"", "\"" + std::string(201, 'c') + "\""), 19,
                      "caption: longer than 200 characters (got 201)"));
  EXPECT_TRUE(Refuses(with("\"OSC\"", "\"two\\nlines\""), 19,
                      "caption: must not contain control characters (one line of text)"));
  EXPECT_TRUE(Refuses(with("\"OSC\"", "\"bell\\u0007\""), 19,
                      "caption: must not contain control characters (one line of text)"));
  EXPECT_TRUE(Refuses(with("\"OSC\"", "\"c1\\u0085\""), 19,
                      "caption: must not contain control characters (one line of text)"));
}

TEST(BadScript, SetKeysAndValuesAreTheRobotFiles) {
  const std::string_view kSet = "{ \"controller.kv\" = 50.0 }";
  EXPECT_TRUE(Refuses(with(kSet, "{ \"controller.kvv\" = 50.0 }"), 16,
                      "set: unknown key 'kvv' in [controller] (did you mean 'kv'?)"));
  EXPECT_TRUE(Refuses(with(kSet, "{ \"controler.kv\" = 50.0 }"), 16,
                      "set: unknown table [controler] (did you mean [controller]?)"));
  EXPECT_TRUE(Refuses(with(kSet, "{ \"limits.kv\" = 50.0 }"), 16,
                      "set: unknown key 'kv' in [limits] (it belongs in [controller])"));
  EXPECT_TRUE(Refuses(with(kSet, "{ \"controller.kv\" = -50.0 }"), 16,
                      "set: " + out_of_range("controller.kv", "-50")));
  EXPECT_TRUE(Refuses(with(kSet, "{ \"controller.kv\" = \"fast\" }"), 16,
                      "set: controller.kv: expected a number, got a string"));
  EXPECT_TRUE(Refuses(with(kSet, "{ \"controller.kv\" = nan }"), 16,
                      "set: controller.kv: must be a finite number, got nan"));
  EXPECT_TRUE(Refuses(with(kSet, "{ \"controller.mode\" = \"fast\" }"), 16,
                      "set: controller.mode: unknown mode 'fast' (expected 'kinematic' or "
                      "'operational_space')"));
  EXPECT_TRUE(Refuses(with(kSet, "{ \"controller.kv\" = 1979-05-27 }"), 16,
                      "set: controller.kv: expected a number, string, boolean or array, got a "
                      "date"));
  EXPECT_TRUE(Refuses(with(kSet, "{}"), 16, "set: expected at least one \"section.key\" = value"));
  EXPECT_TRUE(Refuses(with(kSet, "{ \"controller.kv=3\" = 1.0 }"), 16,
                      "set: 'controller.kv=3' is not a section.key name"));
  EXPECT_TRUE(Refuses(with(kSet, "{ \"controller.kv\" = 1.0, controller = { kv = 2.0 } }"), 16,
                      "set: 'controller.kv' is given twice"));
  // in a table of its own, the line of the bad key
  EXPECT_TRUE(Refuses(std::string(kBase) +
                          "[[event]]\nt = 15.0\n[event.set]\n\"controller.kv\" = 3\n"
                          "\"limits.drive_rate\" = -1\n",
                      24, "set: " + out_of_range("limits.drive_rate", "-1")));
}

TEST(BadScript, SetAccumulatesOverEvents) {
  const std::string three_modules =
      "set = { \"geometry.count\" = 3, \"geometry.angles_deg\" = [0, 120, 240] }";
  const std::string base = replaced(std::string(kBase), "frame = \"world\"", three_modules);
  EXPECT_NO_THROW((void)parse(base));
  // a second event at t = 0 sees three modules
  const std::string text = replaced(base, "t = 6.0", "t = 0.0");
  const std::string bad =
      replaced(text, "camera = \"top\"", "set = { \"geometry.angles_deg\" = [0, 90, 180, 270] }");
  EXPECT_TRUE(Refuses(bad, 12,
                      "set: geometry.angles_deg: expected 3 angles (one per module, "
                      "geometry.count = 3), got 4"));
  // a change that breaks the robot file elsewhere is reported with the robot file's line
  const std::string path = (asset_dir() / "robots" / "paper-4.toml").string();
  EXPECT_TRUE(Refuses(with("frame = \"world\"", "set = { \"geometry.count\" = 3 }"), 8,
                      "set: the robot file no longer loads: " + path +
                          ":24: geometry.angles_deg: expected 3 angles",
                      Match::prefix));
}

TEST(GoodScript, SetAfterTheStartMayChangeTheDesignAndResetIsAnAction) {
  // a geometry key mid-run rebuilds the vehicle (Simulation); the parser keeps it
  const DemoScript script = parse(
      with_event("set = { \"geometry.caster_offset\" = 0.03 }\n[[event]]\nt = 16.0\nreset = true"));
  ASSERT_EQ(script.events.size(), 5u);
  EXPECT_EQ(script.events[3].set, std::vector<std::string>{"geometry.caster_offset=0.03"});
  EXPECT_FALSE(script.events[3].reset);
  EXPECT_TRUE(script.events[4].reset);
}

TEST(BadScript, ResetIsTrueOrAbsent) {
  EXPECT_TRUE(Refuses(with_event("reset = false"), 22,
                      "reset: only 'true' means something (leave the key out)"));
  EXPECT_TRUE(Refuses(with_event("reset = 1"), 22, "reset: expected true, got an integer"));
}

TEST(BadScript, RobotThatDoesNotExist) {
  EXPECT_TRUE(Refuses(with("\"paper-4\"", "\"paper-44\""), 1,
                      "robot: unknown robot 'paper-44' (did you mean 'paper-4'?)"));
  EXPECT_TRUE(Refuses(with("\"paper-4\"", "\"zzz\""), 1,
                      "robot: unknown robot 'zzz' (known robots: paper-3, paper-4, ",
                      Match::prefix));
  const TempDir dir;
  EXPECT_TRUE(Refuses(with("\"paper-4\"", "\"mine.toml\""), 1,
                      "robot: no robot file '" + (dir.path() / "mine.toml").string() + "'",
                      Match::exact, dir.path()));
  std::filesystem::create_directories(dir.path() / "sub");
  EXPECT_TRUE(Refuses(with("\"paper-4\"", "\"sub/\""), 1,
                      "robot: '" + (dir.path() / "sub/").string() + "' is not a file", Match::exact,
                      dir.path()));
  EXPECT_TRUE(Refuses(with("\"paper-4\"", "\"/dev/zero\""), 1, "robot: '/dev/zero' is not a file"));
}

TEST(BadScript, RobotFileErrorsAreTheRobotFiles) {
  const TempDir dir;
  const std::string robot = file_text(asset_dir() / "robots" / "paper-4.toml");
  const std::filesystem::path bad =
      dir.write("bad.toml", replaced(robot, "caster_offset = 0.02", "caster_ofset = 0.02"));
  EXPECT_TRUE(Refuses(with("\"paper-4\"", "\"bad.toml\""), 29,
                      "unknown key 'caster_ofset' in [geometry] (did you mean 'caster_offset'?)",
                      Match::exact, dir.path(), bad.string()));
}

// ---- trajectories

// A script with a trajectory of three [[sample]] tables (their headers on lines 4, 7 and 10).
constexpr std::string_view kTrajectory =
    "robot = \"paper-4\"\n"      // 1
    "duration = 5.0\n"           // 2
    "\n"                         // 3
    "[[sample]]\n"               // 4
    "t = 0.0\n"                  // 5
    "pose = [0.0, 0.0, 0.0]\n"   // 6
    "[[sample]]\n"               // 7
    "t = 2.0\n"                  // 8
    "pose = [1.0, 0.5, 30.0]\n"  // 9
    "[[sample]]\n"               // 10
    "t = 4.0\n"                  // 11
    "pose = [2.0, 0.0, 0.0]\n";  // 12

std::string trajectory_with(std::string_view from, std::string_view to) {
  return replaced(std::string(kTrajectory), from, to);
}

TEST(Trajectory, SampleTablesReadBackAndRoundTrip) {
  const DemoScript s = parse(kTrajectory, demos_dir());
  ASSERT_EQ(s.trajectory.size(), 3u);
  EXPECT_EQ(s.trajectory[1].t, 2.0);
  EXPECT_TRUE(s.trajectory[1].pose.isApprox(Pose2(1.0, 0.5, 30.0 * kPi / 180.0)));
  EXPECT_FALSE(s.trajectory[1].twist.has_value());
  const DemoScript again = parse(format_demo_script(s, "paper-4"), demos_dir());
  ASSERT_EQ(again.trajectory.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(again.trajectory[k].t, s.trajectory[k].t);
    EXPECT_EQ(again.trajectory[k].pose, s.trajectory[k].pose);
  }
}

TEST(Trajectory, BadSamplesAreOneLineAtTheirLine) {
  EXPECT_TRUE(Refuses(trajectory_with("t = 2.0", "t = 4.5"), 11,
                      "t: 4 is not after the previous sample's t = 4.5 (samples in strictly "
                      "increasing time)"));
  EXPECT_TRUE(Refuses(trajectory_with("t = 2.0", "t = 0.0"), 8,
                      "t: 0 is not after the previous sample's t = 0 (samples in strictly "
                      "increasing time)"));
  EXPECT_TRUE(
      Refuses(trajectory_with("t = 2.0", "t = nan"), 8, "t: must be a finite number, got nan"));
  EXPECT_TRUE(Refuses(trajectory_with("t = 4.0", "t = 6.0"), 11,
                      "t: 6 is past the end of the script (duration = 5)"));
  EXPECT_TRUE(Refuses(trajectory_with("pose = [1.0, 0.5, 30.0]\n", ""), 7,
                      "missing required key 'pose' in [[sample]]"));
  EXPECT_TRUE(Refuses(trajectory_with("pose = [1.0, 0.5, 30.0]", "pose = [1.0, 0.5]"), 9,
                      "pose: expected an array of 3 numbers (x, y, theta_deg), got 2 entries"));
  EXPECT_TRUE(
      Refuses(trajectory_with("pose = [1.0, 0.5, 30.0]", "pose = [1.0, 0.5, 30.0]\nspeed = 1"), 10,
              "unknown key 'speed' in [[sample]] (known keys: t, pose, twist, "
              "acceleration)"));
  EXPECT_TRUE(Refuses(trajectory_with("pose = [1.0, 0.5, 30.0]",
                                      "pose = [1.0, 0.5, 30.0]\ntwist = [0.5, 0.0, 0.0]"),
                      10, "twist: give it on every sample or on none (sample 0 has none)"));
  EXPECT_TRUE(Refuses(trajectory_with("pose = [1.0, 0.5, 30.0]", "pose = [1e9, 0.5, 30.0]"), 9,
                      "pose: x must be within ±10000 m (a physical range), got 1e+09"));
  // the base starts at rest at the origin
  EXPECT_TRUE(Refuses(trajectory_with("pose = [0.0, 0.0, 0.0]", "pose = [0.5, 0.0, 0.0]"), 6,
                      "pose: the trajectory starts at (0.5, 0, 0°), but the base starts at (0, 0, "
                      "0°): start it there (within 1 mm and 0.1°)"));
  // a trajectory is the motion: no twist, waypoint or reset events beside it
  EXPECT_TRUE(Refuses(std::string(kTrajectory) + "[[event]]\nt = 1.0\ntwist = [0.1, 0.0, 0.0]\n",
                      13,
                      "twist: the script has a trajectory, which is the motion (give motion "
                      "events or a trajectory)"));
  EXPECT_TRUE(Refuses(trajectory_with("duration = 5.0", "duration = 5.0\ntrajectory = \"t.csv\""),
                      5, "a trajectory as [[sample]] tables and as a file: give one"));
}

TEST(Trajectory, ACsvFileReadsAsItsTablesAndRefusesBadCells) {
  const TempDir dir;
  dir.write("good.csv", "t,x,y,theta_deg\n0,0,0,0\n2,1,0.5,30\n4,2,0,0\n");
  const std::string script = "robot = \"paper-4\"\nduration = 5.0\ntrajectory = \"good.csv\"\n";
  const DemoScript from_csv = parse(script, dir.path());
  const DemoScript from_tables = parse(kTrajectory, demos_dir());
  ASSERT_EQ(from_csv.trajectory.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(from_csv.trajectory[k].t, from_tables.trajectory[k].t);
    EXPECT_EQ(from_csv.trajectory[k].pose, from_tables.trajectory[k].pose);
  }
  const auto refuses_csv = [&](const std::string& name, const std::string& csv, int line,
                               const std::string& message) {
    const std::filesystem::path file = dir.write(name, csv);
    const std::string text = "robot = \"paper-4\"\nduration = 5.0\ntrajectory = \"" + name + "\"\n";
    return testing_input::refuses([&] { return parse(text, dir.path()); }, file.string(), line,
                                  message, Match::exact);
  };
  EXPECT_TRUE(refuses_csv("missing.csv", "t,x,theta_deg\n0,0,0\n", 1,
                          "missing column 'y' (a trajectory needs t, x, y, theta_deg; optionally "
                          "vx, vy, w and with them ax, ay, aw)"));
  EXPECT_TRUE(refuses_csv("order.csv", "t,x,y,theta_deg\n0,0,0,0\n2,1,0,0\n1,2,0,0\n", 4,
                          "t: 1 is not after the previous sample's t = 2 (samples in strictly "
                          "increasing time)"));
  EXPECT_TRUE(refuses_csv("nan.csv", "t,x,y,theta_deg\n0,0,0,0\nnan,1,0,0\n", 3,
                          "column 't': not a finite number: 'nan'"));
  EXPECT_TRUE(refuses_csv("partial.csv", "t,x,y,theta_deg,vx\n0,0,0,0,0\n", 1,
                          "columns vx, vy, w: give all three or none"));
  EXPECT_TRUE(refuses_csv("start.csv", "t,x,y,theta_deg\n0,0,0,5\n1,1,0,0\n", 2,
                          "pose: the trajectory starts at (0, 0, 5°), but the base starts at (0, "
                          "0, 0°): start it there (within 1 mm and 0.1°)"));
  EXPECT_TRUE(refuses_csv(
      "typo.csv", "t,x,y,theta\n0,0,0,0\n", 1,
      "unknown column 'theta' (known columns: t, x, y, theta_deg, vx, vy, w, ax, ay, aw)"));
  EXPECT_TRUE(Refuses("robot = \"paper-4\"\nduration = 5.0\ntrajectory = \"none.csv\"\n", 3,
                      "trajectory: no file '" + (dir.path() / "none.csv").string() + "'",
                      Match::exact, dir.path()));
}

}  // namespace
}  // namespace omnicaster
