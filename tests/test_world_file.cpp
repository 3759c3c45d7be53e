// World files (README.md, World files): the shipped worlds, a script's `world` and --world, and
// every bad input refused with its file, line and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/files/demo_script.hpp"
#include "app/files/robot_file.hpp"
#include "app/files/world_file.hpp"
#include "core/base/units.hpp"
#include "tests/support/input_checks_for_tests.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;
using testing_input::Match;
using testing_input::out_of_range;
using testing_input::refuses;
using testing_input::replaced;

const std::string kWorld =
    "name = \"test\"\n"            // 1
    "[ground]\n"                   // 2
    "friction = 0.8\n"             // 3
    "rolling_resistance = 0.02\n"  // 4
    "[[obstacle]]\n"               // 5
    "kind = \"ramp\"\n"            // 6
    "position = [3.0, 0.5]\n"      // 7
    "yaw_deg = 90\n"               // 8
    "length = 1.0\n"               // 9
    "top = 0.5\n"                  // 10
    "width = 1.2\n"                // 11
    "height = 0.1\n"               // 12
    "[[obstacle]]\n"               // 13
    "kind = \"patch\"\n"           // 14
    "position = [-2.0, 0.0]\n"     // 15
    "size = [1.0, 2.0]\n"          // 16
    "friction = 0.15\n";           // 17

::testing::AssertionResult Refuses(const std::string& text, int line, std::string_view message,
                                   Match match = Match::exact) {
  return refuses([&] { return parse_world_toml(text, "w.toml"); }, "w.toml", line, message, match);
}

TEST(WorldFile, ReadsEveryKey) {
  const WorldFile f = parse_world_toml(kWorld, "w.toml");
  EXPECT_EQ(f.world.name, "test");
  EXPECT_EQ(f.world.ground.friction, 0.8);
  EXPECT_EQ(f.world.ground.rolling_resistance, 0.02);
  ASSERT_EQ(f.world.obstacles.size(), 2u);
  const Obstacle& ramp = f.world.obstacles[0];
  EXPECT_EQ(ramp.kind, ObstacleKind::ramp);
  EXPECT_EQ(ramp.position, Eigen::Vector2d(3.0, 0.5));
  EXPECT_DOUBLE_EQ(ramp.yaw, deg_to_rad(90));
  EXPECT_EQ(ramp.length, 1.0);
  EXPECT_EQ(ramp.top, 0.5);
  EXPECT_EQ(ramp.width, 1.2);
  EXPECT_EQ(ramp.height, 0.1);
  EXPECT_EQ(f.world.obstacles[1].kind, ObstacleKind::patch);
  EXPECT_EQ(f.world.obstacles[1].friction, 0.15);
  EXPECT_EQ(f.obstacle_lines, (std::vector<int>{5, 13}));
  // defaults: the ground of an empty world
  const WorldFile bare = parse_world_toml("name = \"bare\"\n", "b.toml");
  EXPECT_EQ(bare.world.ground.friction, 0.9);
  EXPECT_EQ(bare.world.ground.rolling_resistance, 0.01);
}

TEST(WorldFile, ShippedWorldsLoad) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(fs::path(OMNICASTER_ASSET_DIR) / "worlds")) {
    SCOPED_TRACE(entry.path().string());
    const WorldFile f = load_world(entry.path().string(), {}, "test", 0, "world");
    EXPECT_EQ(f.world.name, entry.path().stem().string());
    names.insert(f.world.name);
  }
  EXPECT_EQ(names, (std::set<std::string>{"flat", "polished", "ramp", "threshold", "tour",
                                          "warehouse", "wet-floor"}));
  // the ramp world's ramp is 5°
  const WorldFile ramp = load_world("ramp", {}, "test", 0, "world");
  EXPECT_NEAR(std::atan2(ramp.world.obstacles[0].height, ramp.world.obstacles[0].length),
              deg_to_rad(5.0), 1e-5);
}

TEST(BadWorld, UnknownKindsAndKeysAreNamed) {
  EXPECT_TRUE(Refuses(replaced(kWorld, "kind = \"ramp\"", "kind = \"rmp\""), 6,
                      "obstacle[0].kind: unknown obstacle kind 'rmp' (did you mean 'ramp'?)"));
  EXPECT_TRUE(Refuses(replaced(kWorld, "kind = \"ramp\"", "kind = \"wall\""), 6,
                      "obstacle[0].kind: unknown obstacle kind 'wall' (known kinds: ramp, step, "
                      "bump, patch, keep_out)"));
  EXPECT_TRUE(Refuses(replaced(kWorld, "top = 0.5", "tpo = 0.5"), 10,
                      "unknown key 'tpo' in [[obstacle]] (did you mean 'top'?)"));
  EXPECT_TRUE(Refuses(replaced(kWorld, "top = 0.5", "radius = 0.5"), 10,
                      "obstacle[0].radius: a ramp has no 'radius' (it takes: kind, position, "
                      "yaw_deg, length, top, width, height)"));
  EXPECT_TRUE(Refuses(replaced(kWorld, "friction = 0.8", "friction = 0.8\nwet = true"), 4,
                      "unknown key 'wet' in [ground] (known keys: friction, rolling_resistance)"));
  EXPECT_TRUE(Refuses(replaced(kWorld, "name = \"test\"", "name = \"test\"\nsize = 3"), 2,
                      "unknown key 'size' (known keys: name, ground, obstacle)"));
}

// A keep_out obstacle is an area routes keep out of, not a body: it is kept apart from the solid
// obstacles, whose errors still name their own [[obstacle]] index and line.
TEST(WorldFile, KeepOutAreasAreReadApartFromTheSolidObstacles) {
  const std::string keep_out =
      "[[obstacle]]\n"                                 // 5
      "kind = \"keep_out\"\n"                          // 6
      "circle = [7.0, 0.0, 0.3]\n"                     // 7
      "[[obstacle]]\n"                                 // 8
      "kind = \"keep_out\"\n"                          // 9
      "polygon = [[1, 1], [1, 2], [2, 2], [2, 1]]\n";  // 10: clockwise, kept CCW
  const std::string text =
      replaced(kWorld, "[[obstacle]]\nkind = \"ramp\"", keep_out + "[[obstacle]]\nkind = \"ramp\"");
  const WorldFile f = parse_world_toml(text, "w.toml");
  ASSERT_EQ(f.keep_outs.size(), 2u);
  EXPECT_EQ(f.keep_outs[0].centre, Eigen::Vector2d(7.0, 0.0));
  EXPECT_EQ(f.keep_outs[0].radius, 0.3);
  EXPECT_TRUE(f.keep_outs[1].polygon.size() == 4 && is_convex(f.keep_outs[1].polygon));
  EXPECT_EQ(f.keep_out_lines, (std::vector<int>{5, 8}));
  ASSERT_EQ(f.world.obstacles.size(), 2u);  // the ramp and the patch
  EXPECT_EQ(f.obstacle_lines, (std::vector<int>{11, 19}));
  EXPECT_TRUE(Refuses(replaced(text, "height = 0.1", "height = 0"), 18,
                      out_of_range("obstacle[2].height", "0")));
  EXPECT_TRUE(Refuses(replaced(text, "circle = [7.0, 0.0, 0.3]", "circle = [7.0, 0.0]"), 7,
                      "obstacle[0].circle: expected 3 numbers (x, y, radius)"));
  EXPECT_TRUE(Refuses(replaced(text, "circle = [7.0, 0.0, 0.3]", "position = [7.0, 0.0]"), 7,
                      "unknown key 'position' in a keep_out [[obstacle]] (known keys: kind, "
                      "circle, polygon)"));
  EXPECT_TRUE(Refuses(replaced(text, "[2, 2], [2, 1]", "[1.5, 1.5], [2, 2]"), 10,
                      "obstacle[1].polygon: not a convex polygon", Match::prefix));
}

TEST(BadWorld, NonPositiveSizesAndFrictionAreRefusedAtTheirLine) {
  EXPECT_TRUE(Refuses(replaced(kWorld, "height = 0.1", "height = 0"), 12,
                      out_of_range("obstacle[0].height", "0")));
  EXPECT_TRUE(Refuses(replaced(kWorld, "width = 1.2", "width = -1"), 11,
                      out_of_range("obstacle[0].width", "-1")));
  EXPECT_TRUE(Refuses(replaced(kWorld, "size = [1.0, 2.0]", "size = [1.0, 0.0]"), 16,
                      out_of_range("obstacle[1].size", "0")));
  EXPECT_TRUE(Refuses(replaced(kWorld, "friction = 0.15", "friction = 0"), 17,
                      out_of_range("obstacle[1].friction", "0")));
  EXPECT_TRUE(Refuses(replaced(kWorld, "friction = 0.8", "friction = -0.8"), 3,
                      out_of_range("ground.friction", "-0.8")));
  EXPECT_TRUE(Refuses(replaced(kWorld, "height = 0.1", "height = nan"), 12,
                      "obstacle[0].height: must be a finite number, got nan"));
  EXPECT_TRUE(Refuses(replaced(kWorld, "size = [1.0, 2.0]", "size = [1.0]"), 16,
                      "obstacle[1].size: expected an array of 2 numbers, got 1 entries"));
}

TEST(BadWorld, MissingKeysSyntaxAndNames) {
  EXPECT_TRUE(Refuses(replaced(kWorld, "name = \"test\"\n", ""), 1, "missing required key 'name'"));
  EXPECT_TRUE(Refuses(replaced(kWorld, "height = 0.1\n", ""), 5,
                      "missing required key 'height' in a ramp [[obstacle]]"));
  EXPECT_TRUE(Refuses(replaced(kWorld, "kind = \"patch\"\n", ""), 13,
                      "missing required key 'kind' in [[obstacle]]"));
  EXPECT_TRUE(
      Refuses(replaced(kWorld, "top = 0.5", "top = "), 10, "TOML syntax error: ", Match::prefix));
  EXPECT_TRUE(refuses([] { return load_world("wett-floor", {}, "s.toml", 3, "world"); }, "s.toml",
                      3, "world: unknown world 'wett-floor' (did you mean 'wet-floor'?)",
                      Match::exact));
  EXPECT_TRUE(refuses([] { return load_world("nowhere/x.toml", {}, "--world", 0, ""); }, "--world",
                      0, "no world file 'nowhere/x.toml'", Match::exact));
}

// ---- in scripts

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "omnicaster_world_tests";
  fs::create_directories(dir);
  return dir / name;
}

TEST(BadWorld, AnObstacleUnderTheStartPoseIsRefusedAtItsLine) {
  const fs::path world = scratch("under.toml");
  std::ofstream(world) << replaced(kWorld, "position = [3.0, 0.5]", "position = [0.6, 0.0]");
  const std::string script = "robot = \"paper-4\"\nworld = \"" + world.string() +
                             "\"\nduration = 1.0\n[[event]]\nt = 0.0\ntwist = [0.1, 0.0, 0.0]\n";
  EXPECT_TRUE(refuses([&] { return parse_demo_script(script, "s.toml", "."); }, world.string(), 5,
                      "obstacle[0]: lies under the start pose (the ramp reaches within 0.395 m "
                      "of the origin, where the wheels stand at the start; move it away)",
                      Match::exact));
  // --world checks it the same way
  DemoScript s = parse_demo_script(
      "robot = \"paper-4\"\nduration = 1.0\n[[event]]\nt = 0.0\ntwist = [0.1, 0.0, 0.0]\n",
      "s.toml", ".");
  EXPECT_TRUE(refuses(
      [&] {
        use_world(s, world.string());
        return 0;
      },
      world.string(), 5, "obstacle[0]: lies under the start pose", Match::prefix));
  // a patch under the start is floor, not an obstacle
  std::ofstream(world) << replaced(kWorld, "position = [-2.0, 0.0]", "position = [0.0, 0.0]");
  EXPECT_NO_THROW(use_world(s, world.string()));
  EXPECT_EQ(s.world.world.obstacles[1].position, Eigen::Vector2d::Zero());
}

TEST(WorldInScripts, NamedPathOrDefaultAndRoundTrip) {
  const std::string base =
      "robot = \"paper-4\"\nduration = 1.0\n[[event]]\nt = 0.0\ntwist = [0.1, 0.0, 0.0]\n";
  const DemoScript flat = parse_demo_script(base, "s.toml", ".");
  EXPECT_EQ(flat.world_name, "flat");
  EXPECT_EQ(flat.world.world.name, "flat");
  const DemoScript wet = parse_demo_script(
      replaced(base, "duration", "world = \"wet-floor\"\nduration"), "s.toml", ".");
  EXPECT_EQ(wet.world.world.obstacles.size(), 1u);
  // written back, it names the same world
  const DemoScript back = parse_demo_script(format_demo_script(wet, "paper-4"), "s.toml", ".");
  EXPECT_EQ(back.world_name, "wet-floor");
  EXPECT_TRUE(refuses(
      [&] {
        return parse_demo_script(replaced(base, "duration", "world = 3\nduration"), "s.toml", ".");
      },
      "s.toml", 2, "world: expected a string, got an integer", Match::exact));
}

// ---- the robot file's new keys

TEST(RobotFileSuspension, KeysAndBadValues) {
  const fs::path paper = fs::path(OMNICASTER_ASSET_DIR) / "robots" / "paper-4.toml";
  const RobotParams p = load_robot_file(
      paper, {"suspension.stiffness=30000", "suspension.damping=800", "suspension.travel=0.04",
              "mass.com_height=0.3", "mass.chassis_offset=[0.1, -0.05]"});
  EXPECT_EQ(*p.suspension.stiffness, 30000.0);
  EXPECT_EQ(*p.suspension.damping, 800.0);
  EXPECT_EQ(p.suspension.travel, 0.04);
  EXPECT_EQ(*p.mass.com_height, 0.3);
  EXPECT_EQ(p.mass.chassis_offset, (std::array<double, 2>{0.1, -0.05}));
  EXPECT_FALSE(load_robot_file(paper, {"suspension.enabled=false"}).suspension.enabled);
  const auto refused = [&](const std::string& set, const std::string& message) {
    return refuses([&] { return load_robot_file(paper, {set}); }, "--set " + set, 0, message,
                   Match::exact);
  };
  EXPECT_TRUE(refused("suspension.stiffness=0", out_of_range("suspension.stiffness", "0")));
  EXPECT_TRUE(refused("suspension.travel=-0.01", out_of_range("suspension.travel", "-0.01")));
  EXPECT_TRUE(refused("suspension.damping=-1", out_of_range("suspension.damping", "-1")));
  EXPECT_TRUE(refused("mass.com_height=0", out_of_range("mass.com_height", "0")));
  EXPECT_TRUE(refused("suspension.enabled=1",
                      "suspension.enabled: expected true or false, got an integer"));
  EXPECT_TRUE(refused("suspension.stifness=1",
                      "unknown key 'stifness' in [suspension] (did you mean 'stiffness'?)"));
}

}  // namespace
}  // namespace omnicaster
