// Demo scripts refused (README.md, Demo scripts): every bad input with its message and line, each
// the valid kBase with one thing changed; and time-stamped trajectories, read and refused.
#include "tests/support/demo_script_for_tests.hpp"

namespace omnicaster {
namespace {

using namespace demo_script_tests;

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
