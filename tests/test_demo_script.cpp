// Demo scripts (README.md, Demo scripts): valid scripts, files and paths, the shipped demos and
// the round trip through format_demo_script; every bad input is tests/test_bad_scripts.cpp's.
#include "tests/support/demo_script_for_tests.hpp"

namespace omnicaster {
namespace {

using namespace demo_script_tests;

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

}  // namespace
}  // namespace omnicaster
