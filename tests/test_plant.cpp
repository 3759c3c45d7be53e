// The base as built (README.md, The base as built): a plant whose modules depart from the drawing
// ([[module]] tables) driven by a controller that believes the drawing, against the same plant
// driven by a controller that knows it. Ideal joints (as the fault isolation's floors assume).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/files/demo_script.hpp"
#include "app/files/robot_file.hpp"
#include "app/run/simulation.hpp"
#include "core/base/units.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "tests/support/files_for_tests.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  return testing_files::file_text(path);
}

// paper-4 with `tables` appended, written where a script can name it
fs::path robot_file(const std::string& name, const std::string& tables) {
  const fs::path dir = fs::temp_directory_path() / "omnicaster_test_plant";
  fs::create_directories(dir);
  const fs::path path = dir / (name + ".toml");
  std::ofstream(path) << read(fs::path(OMNICASTER_ASSET_DIR) / "robots" / "paper-4.toml") << '\n'
                      << tables;
  return path;
}

// Every error at once, within the ranges a calibration is asked to recover: mounts off by up to
// 2° and 3 mm, a wheel 3% small, a fork bent 4 mm, steer encoders zeroed up to 2° off.
const std::string kAsBuilt =
    "[[module]]\nangle_deg = 1.6\nwheel_radius = 0.0485\nsteer_offset_deg = -1.2\n"
    "[[module]]\nradius = 0.328\ncaster_offset = 0.024\n"
    "[[module]]\nangle_deg = 178.1\nsteer_offset_deg = 2.0\n"
    "[[module]]\nradius = 0.322\nwheel_radius = 0.0512\ncaster_offset = 0.0165\n";

struct PlantRun {
  double odometry_error;          // final position [m]
  double internal_force_max;      // [N]
  std::optional<int> suspect;     // the fault isolation's, at the end
  std::optional<int> ever_named;  // the first module it named, if any
  std::string hash;
};

PlantRun play(const fs::path& robot, const std::optional<fs::path>& plant) {
  std::string text = read(fs::path(OMNICASTER_ASSET_DIR) / "demos" / "figure8.toml");
  const std::string line = "robot = \"paper-4\"";
  text.replace(text.find(line), line.size(), "robot = \"" + robot.string() + "\"");
  DemoScript script =
      parse_demo_script(text, "figure8.toml", fs::path(OMNICASTER_ASSET_DIR) / "demos");
  if (plant) use_plant(script, plant->string());
  Simulation sim(script, {"motors.enabled=false"});
  PlantRun run{};
  while (!sim.done()) {
    sim.step();
    run.internal_force_max = std::max(run.internal_force_max, sim.last().internal_force);
    if (sim.last().suspect && !run.ever_named) run.ever_named = sim.last().suspect;
  }
  EXPECT_FALSE(sim.divergence().has_value());
  run.odometry_error = (sim.last().state.pose - sim.last().odometry.pose).head<2>().norm();
  run.suspect = sim.last().suspect;
  run.hash = state_hash(sim.vehicle().state_vector());
  return run;
}

TEST(Plant, WithoutOverridesThePlantIsTheRobot) {
  const fs::path plain = robot_file("plain", "");
  const fs::path restated = robot_file(
      "restated", "[[module]]\nradius = 0.325\nwheel_radius = 0.05\ncaster_offset = 0.02\n");
  const PlantRun a = play(plain, std::nullopt);
  EXPECT_EQ(play(plain, plain).hash, a.hash);
  EXPECT_EQ(play(restated, restated).hash, a.hash);
}

TEST(Plant, TheControllerThatKnowsThePlantKeepsItsOdometry) {
  const fs::path nominal = robot_file("nominal", "");
  const fs::path as_built = robot_file("as_built", kAsBuilt);
  const PlantRun believed = play(nominal, as_built);
  const PlantRun known = play(as_built, as_built);
  ::testing::Test::RecordProperty("odometry_error_nominal_mm", believed.odometry_error * 1000);
  ::testing::Test::RecordProperty("odometry_error_known_mm", known.odometry_error * 1000);
  ::testing::Test::RecordProperty("internal_force_max_nominal_N", believed.internal_force_max);
  ::testing::Test::RecordProperty("internal_force_max_known_N", known.internal_force_max);
  EXPECT_LT(known.odometry_error, 0.1 * believed.odometry_error);
  EXPECT_LT(known.internal_force_max, 0.5 * believed.internal_force_max);
  EXPECT_LT(known.odometry_error, 0.005);
}

TEST(Plant, AMisZeroedSteerEncoderIsNamedUntilTheFileKnowsIt) {
  const fs::path nominal = robot_file("nominal", "");
  const fs::path offset =
      robot_file("steer_offset", "[[module]]\n[[module]]\nsteer_offset_deg = 2.0\n");
  const PlantRun believed = play(nominal, offset);
  EXPECT_EQ(believed.suspect, 1);
  const PlantRun known = play(offset, offset);
  EXPECT_FALSE(known.ever_named.has_value()) << "named module " << *known.ever_named;
}

TEST(Plant, RefusesAPlantOfAnotherModuleCount) {
  DemoScript script = load_demo_script(fs::path(OMNICASTER_ASSET_DIR) / "demos" / "figure8.toml");
  try {
    use_plant(script, "paper-3");
    FAIL() << "accepted a three-module plant for a four-module robot";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "--plant");
    EXPECT_NE(std::string(e.what()).find("has 3 modules, the robot 4"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace omnicaster
