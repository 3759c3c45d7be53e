// Calibration (README.md, Calibration): the residual against core's inverse kinematics, the fit
// on synthetic data, and on the Bullet vehicle a plant with errors in every module recovered from
// the calibration pattern's telemetry, with 4096-count encoders; the figure-8 on that plant with
// the calibrated file; and what a straight drive cannot see.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "app/files/demo_script.hpp"
#include "app/files/robot_file.hpp"
#include "app/reports/calibration_report.hpp"
#include "app/run/simulation.hpp"
#include "app/run/telemetry.hpp"
#include "core/base/units.hpp"
#include "core/estimation/calibration.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "tests/support/files_for_tests.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  return testing_files::file_text(path);
}

const fs::path kAssets = OMNICASTER_ASSET_DIR;
const fs::path kDir = fs::temp_directory_path() / "omnicaster_test_calibration";

fs::path write(const std::string& name, const std::string& text) {
  fs::create_directories(kDir);
  const fs::path path = kDir / name;
  std::ofstream(path) << text;
  return path;
}

// ---- core: the residual and the fit on exact data

TEST(Calibration, TheResidualVanishesOnTheInverseKinematicsRates) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const ModuleGeometry g{u(rng) * 3.0, 0.3 + 0.05 * u(rng), 0.05 + 0.01 * u(rng),
                           0.02 + 0.01 * u(rng)};
    const double delta = 0.05 * u(rng), steer = 3.0 * u(rng);
    const Twist twist(u(rng), u(rng), 2.0 * u(rng));
    const ModuleRates q = module_rates(g, steer, twist);  // the rows of J_i⁻¹
    const ModuleSample s{twist, steer + delta, q.drive_rate, q.steer_rate};
    EXPECT_LT(calibration_residual(module_parameters(g, delta), s).norm(), 1e-12);
    // and any parameter off leaves a residual
    ModuleParameters off = module_parameters(g, delta);
    off[3] += 1e-3;
    if (std::abs(twist[2] + q.steer_rate) > 0.1) {
      EXPECT_GT(calibration_residual(off, s).norm(), 1e-5);
    }
  }
}

TEST(Calibration, TheFitRecoversEveryParameterFromExactData) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const ModuleGeometry truth{deg_to_rad(91.3), 0.3278, 0.0488, 0.0236};
  const double delta = deg_to_rad(-1.7);
  std::vector<ModuleSample> samples;
  for (int k = 0; k < 500; ++k) {
    const double steer = 3.0 * u(rng);
    const Twist twist(0.4 * u(rng), 0.4 * u(rng), 0.8 * u(rng));
    const ModuleRates q = module_rates(truth, steer, twist);
    samples.push_back({twist, steer + delta, q.drive_rate, q.steer_rate});
  }
  const ModuleParameters start = {deg_to_rad(90.0), 0.325, 0.05, 0.02, 0.0};
  const ModuleCalibration c = calibrate_module(start, samples);
  const ModuleParameters want = module_parameters(truth, delta);
  for (int j = 0; j < kCalibrationParameters; ++j) {
    EXPECT_TRUE(c.observable[static_cast<std::size_t>(j)]) << j;
    EXPECT_NEAR(c.estimate[static_cast<std::size_t>(j)], want[static_cast<std::size_t>(j)], 1e-9)
        << j;
  }
  EXPECT_LT(c.residual_after, 1e-10);
  EXPECT_GT(c.residual_before, 1e-3);
}

// ---- on the Bullet vehicle

// Ideal joints (the fault isolation's floors assume them) and stiff springs: 200 kN/m, a 2.5 mm
// sag. The planar model has no springs; on the default ones (a 1 cm sag) the chassis's sag and
// tilt bias the mounts' radii by up to 0.15 mm, within the tolerances but beyond three standard
// deviations (README.md, Calibration).
const std::vector<std::string> kPlantOverrides = {"motors.enabled=false",
                                                  "suspension.stiffness=200000"};

// paper-4 with 4096-count encoders, and `tables`
fs::path robot_file(const std::string& name, const std::string& tables) {
  std::string text = read(kAssets / "robots" / "paper-4.toml");
  for (const char* key : {"steer_counts = 0", "drive_counts = 0"}) {
    const std::size_t at = text.find(key);
    EXPECT_NE(at, std::string::npos) << key;
    text.replace(at, std::string(key).size(), std::string(key).substr(0, 15) + "4096");
  }
  return write(name + ".toml", text + "\n" + tables);
}

// The telemetry of `script` (a demo in assets/demos, robot replaced) on `plant`.
TelemetryTable drive(const std::string& script, const fs::path& robot, const fs::path& plant) {
  std::string text = read(kAssets / "demos" / (script + ".toml"));
  const std::string line = "robot = \"paper-4\"";
  text.replace(text.find(line), line.size(), "robot = \"" + robot.string() + "\"");
  DemoScript demo = parse_demo_script(text, script, kAssets / "demos");
  use_plant(demo, plant.string());
  Simulation sim(demo, kPlantOverrides);
  const std::vector<std::string> columns = telemetry_columns(sim.params().geometry.count);
  TelemetryTable table{script, columns, columns, {}, {}};
  while (!sim.done()) {
    sim.step();
    table.rows.push_back(telemetry_row(sim.last(), sim.params()));
  }
  EXPECT_FALSE(sim.divergence().has_value());
  return table;
}

struct FigureEight {
  double odometry_error;
  std::optional<int> suspect;
  std::optional<int> ever_named;
};

FigureEight figure8(const fs::path& robot, const fs::path& plant) {
  const TelemetryTable t = drive("figure8", robot, plant);
  FigureEight out{};
  const std::size_t x = t.column("x", ""), y = t.column("y", ""), xo = t.column("x_odom", ""),
                    yo = t.column("y_odom", ""), s = t.column("suspect", "");
  const auto& last = t.rows.back();
  out.odometry_error = std::hypot(last[x] - last[xo], last[y] - last[yo]);
  if (last[s] >= 0) out.suspect = static_cast<int>(last[s]);
  for (const auto& row : t.rows) {
    if (row[s] >= 0 && !out.ever_named) out.ever_named = static_cast<int>(row[s]);
  }
  return out;
}

// The errors to recover, module by module (β, h, r, b, δ): up to ±2°, ±3 mm, ±3% of r, ±4 mm,
// ±2°.
struct Truth {
  double angle_deg, radius, wheel_radius, caster_offset, steer_offset_deg;
};
const std::array<Truth, 4> kTruth = {{{1.8, 0.3262, 0.0485, 0.0232, -1.2},
                                      {90.0 - 1.5, 0.3221, 0.0513, 0.0170, 2.0},
                                      {180.0 + 2.0, 0.3279, 0.0500, 0.0200, -2.0},
                                      {270.0 - 0.7, 0.3250, 0.0491, 0.0238, 0.8}}};

std::string as_built_tables() {
  std::ostringstream out;
  out.precision(17);
  for (const Truth& t : kTruth) {
    out << "[[module]]\nangle_deg = " << t.angle_deg << "\nradius = " << t.radius
        << "\nwheel_radius = " << t.wheel_radius << "\ncaster_offset = " << t.caster_offset
        << "\nsteer_offset_deg = " << t.steer_offset_deg << "\n";
  }
  return out.str();
}

TEST(Calibration, ThePatternRecoversAPlantWithErrorsInEveryModule) {
  const fs::path nominal = robot_file("nominal", "");
  const fs::path plant = robot_file("as_built", as_built_tables());
  const RobotParams believed = load_robot_file(nominal);
  const CalibrationReport report = calibrate(believed, drive("calibration", nominal, plant));
  // tolerances of the acceptance: 0.1°, 0.2% of r, 0.3 mm, 0.05°
  const std::array<double, kCalibrationParameters> tolerance = {0.1, 3e-4, 0.002, 3e-4, 0.05};
  for (std::size_t i = 0; i < 4; ++i) {
    const Truth& t = kTruth[i];
    const std::array<double, kCalibrationParameters> want = {t.angle_deg, t.radius, t.wheel_radius,
                                                             t.caster_offset, t.steer_offset_deg};
    const ModuleCalibration& m = report.modules[i];
    for (int j = 0; j < kCalibrationParameters; ++j) {
      const auto J = static_cast<std::size_t>(j);
      SCOPED_TRACE("module " + std::to_string(i) + ", parameter " + std::to_string(j));
      ASSERT_TRUE(m.observable[J]);
      const bool angle = j == 0 || j == 4;
      const double estimate = angle ? rad_to_deg(m.estimate[J]) : m.estimate[J];
      const double std = angle ? rad_to_deg(m.std[J]) : m.std[J];
      const double error = estimate - want[J];
      const double allowed = j == 2 ? tolerance[J] * want[J] : tolerance[J];
      ::testing::Test::RecordProperty(
          "m" + std::to_string(i) + "_p" + std::to_string(j) + "_error_over_std",
          std::to_string(error / std));
      EXPECT_LT(std::abs(error), allowed) << "estimate " << estimate << " ± " << std;
      EXPECT_LT(std::abs(error), 3.0 * std) << "estimate " << estimate << " ± " << std;
    }
  }
  EXPECT_LT(report.residual_after, 0.2 * report.residual_before);

  // the figure-8 on the plant: the calibrated file's odometry at most a tenth of the nominal's
  const fs::path calibrated = write(
      "calibrated.toml", calibrated_robot_toml(read(nominal), nominal.string(), believed, report));
  const FigureEight with_nominal = figure8(nominal, plant);
  const FigureEight with_calibrated = figure8(calibrated, plant);
  ::testing::Test::RecordProperty("odometry_error_nominal_mm",
                                  std::to_string(with_nominal.odometry_error * 1000));
  ::testing::Test::RecordProperty("odometry_error_calibrated_mm",
                                  std::to_string(with_calibrated.odometry_error * 1000));
  EXPECT_LE(with_calibrated.odometry_error, 0.1 * with_nominal.odometry_error);
}

TEST(Calibration, ASteerOffsetNamedByTheFaultIsolationIsGoneOnceCalibrated) {
  const fs::path nominal = robot_file("nominal", "");
  const fs::path plant =
      robot_file("steer_offset", "[[module]]\n[[module]]\nsteer_offset_deg = 2.0\n");
  const RobotParams believed = load_robot_file(nominal);
  const CalibrationReport report = calibrate(believed, drive("calibration", nominal, plant));
  EXPECT_NEAR(rad_to_deg(report.modules[1].estimate[4]), 2.0, 0.05);
  const fs::path calibrated =
      write("calibrated_steer.toml",
            calibrated_robot_toml(read(nominal), nominal.string(), believed, report));
  EXPECT_EQ(figure8(nominal, plant).suspect, 1);
  const FigureEight after = figure8(calibrated, plant);
  EXPECT_FALSE(after.ever_named.has_value()) << "named module " << *after.ever_named;
}

TEST(Calibration, AStraightDriveCannotSeeTheCasterOffsets) {
  const fs::path nominal = robot_file("nominal", "");
  const fs::path plant = robot_file("as_built", as_built_tables());
  std::string text =
      "robot = \"" + nominal.string() +
      "\"\nduration = 8.0\n"
      "[[event]]\nt = 0.0\ntwist = [0.4, 0.0, 0.0]\n[[event]]\nt = 4.0\ntwist = [0.25, 0.0, 0.0]\n";
  const fs::path script = write("straight.toml", text);
  DemoScript demo = load_demo_script(script);
  use_plant(demo, plant.string());
  Simulation sim(demo, kPlantOverrides);
  TelemetryTable table{"straight", telemetry_columns(4), telemetry_columns(4), {}, {}};
  // from 1 s on: the casters have turned into line, the drive is straight
  while (!sim.done()) {
    sim.step();
    if (sim.time() > 1.0) table.rows.push_back(telemetry_row(sim.last(), sim.params()));
  }
  const CalibrationReport report = calibrate(load_robot_file(nominal), table);
  for (std::size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE("module " + std::to_string(i));
    EXPECT_FALSE(report.modules[i].observable[3]);  // the caster offset
    EXPECT_TRUE(report.modules[i].observable[2]);   // the wheel radius is seen
  }
  const nlohmann::json j = calibration_json(report);
  EXPECT_TRUE(j["modules"][0]["caster_offset"]["estimate"].is_null());
}

}  // namespace
}  // namespace omnicaster
