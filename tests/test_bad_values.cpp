// Hostile but realistic input, end to end on the binary: each number beyond its physical range,
// each cell a calibration cannot use, each file that is not what it claims, refused with one line
// naming the file and line (or the option), exit 2, and no file written (app/cli/README.md,
// Physical ranges).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/cli_fixture.hpp"

namespace {

using namespace omnicaster_tests;
using BadValues = CliFixture;

const fs::path kAssets = OMNICASTER_ASSETS_DIR;

// `csv` with the cell of `column` on 1-based `line` replaced by `cell`.
std::string with_cell(const std::string& csv, int line, const std::string& column,
                      const std::string& cell) {
  std::vector<std::string> lines;
  std::stringstream in(csv);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const auto cells = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream s(l);
    for (std::string c; std::getline(s, c, ',');) out.push_back(c);
    if (!l.empty() && l.back() == ',') out.emplace_back();
    return out;
  };
  const std::vector<std::string> header = cells(lines.front());
  const auto k =
      static_cast<std::size_t>(std::find(header.begin(), header.end(), column) - header.begin());
  EXPECT_LT(k, header.size()) << column;
  std::vector<std::string> row = cells(lines[static_cast<std::size_t>(line - 1)]);
  row[k] = cell;
  std::string joined;
  for (std::size_t j = 0; j < row.size(); ++j) joined += (j ? "," : "") + row[j];
  lines[static_cast<std::size_t>(line - 1)] = joined;
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// calibrate once crashed (a segmentation fault in the SVD) on one non-finite or huge cell, and
// took a NaN elsewhere silently
TEST_F(BadValues, CalibrateRefusesEveryCellItCannotUse) {
  const fs::path csv = dir_ / "spin.csv";
  ASSERT_EQ(run("simulate --script " + (kAssets / "demos/spin.toml").string() + " --telemetry " +
                csv.string())
                .exit_code,
            0);
  const std::string text = slurp(csv);
  ASSERT_EQ(run("calibrate --robot paper-4 --telemetry " + csv.string()).exit_code, 0);
  struct Case {
    int line;
    std::string column, cell, message;
  };
  for (const Case& c : {
           Case{5000, "drive_encoder_2", "nan",
                "column 'drive_encoder_2': not a finite number: 'nan'"},
           Case{5000, "steer_encoder_1", "inf",
                "column 'steer_encoder_1': not a finite number: 'inf'"},
           Case{7, "x", "-inf", "column 'x': not a finite number: '-inf'"},
           Case{12000, "theta", "1e308",
                "column 'theta': must be within ±1e+06 rad (a physical range), got 1e+308"},
           Case{300, "y", "1e400", "column 'y': not a finite number: '1e400'"},
           Case{9000, "t", "", "column 't': empty, and the calibration needs every row's value"},
           Case{4000, "steer_encoder_3", "", "column 'steer_encoder_3': empty"},
       }) {
    SCOPED_TRACE(c.column + " = '" + c.cell + "'");
    const fs::path bad = write("bad.csv", with_cell(text, c.line, c.column, c.cell));
    expect_input_error(run("calibrate --robot paper-4 --telemetry " + bad.string() + " --write " +
                           (dir_ / "out.toml").string()),
                       bad.string() + ":" + std::to_string(c.line) + ": " + c.message);
    EXPECT_FALSE(fs::exists(dir_ / "out.toml"));
  }
  // a cell the calibration does not read may be anything a number can be, or empty
  const fs::path other = write("other.csv", with_cell(text, 5000, "drive_torque_0", ""));
  EXPECT_EQ(run("calibrate --robot paper-4 --telemetry " + other.string()).exit_code, 0);
}

TEST_F(BadValues, ATelemetryFileThatIsNotOneIsNamedForWhatItIs) {
  const std::string calibrate = "calibrate --robot paper-4 --telemetry ";
  expect_input_error(run(calibrate + dir_.string()),
                     "cannot read the telemetry file: it is a directory");
  expect_input_error(run(calibrate + "/dev/zero"), "/dev/zero:1: a line longer than 1 MiB");
  const fs::path empty = write("empty.csv", "");
  expect_input_error(run(calibrate + empty.string()), "no header line (an empty file)");
  // a spreadsheet's byte-order mark is not part of the first column's name
  const fs::path bom = write("bom.csv", "\xEF\xBB\xBFt,x,y,theta\n0,0,0,0\n");
  expect_input_error(run(calibrate + bom.string()), "no column 'steer_encoder_0'");
  // a robot file that never ends
  expect_input_error(run("analyze --robot /dev/zero"), "larger than 16 MiB");
}

// Numbers that once passed the checks and then printed inf or nan, or failed with an internal
// message and no line: each refused where it is given.
TEST_F(BadValues, AbsurdNumbersAreRefusedWhereTheyAreGiven) {
  const std::string spin = (kAssets / "demos/spin.toml").string();
  expect_input_error(run("analyze --robot paper-4-motors --set motors.drive.gear_ratio=1e308"),
                     "motors.drive.gear_ratio: must be within 0.01 to 10000 (a physical range), "
                     "got 1e+308");
  expect_input_error(run("analyze --set mass.module=1e308"),
                     "mass.module: must be within 0 to 1000 kg (a physical range)");
  expect_input_error(run("analyze --set geometry.caster_offset=1e-12"),
                     "geometry.caster_offset: must be within 0.0005 to 2 m (a physical range)");
  const fs::path world = write("icy.toml", "name = \"icy\"\n[ground]\nfriction = 1e308\n");
  expect_input_error(run("simulate --script " + spin + " --world " + world.string()),
                     world.string() + ":3: ground.friction: must be within 0.01 to 5");
  const std::string head = "robot = \"paper-4-motors\"\nduration = 2.0\n[[event]]\nt = 0.0\n";
  const fs::path gear = write("gear.toml", head +
                                               "twist = [0.1, 0, 0]\n[[event]]\nt = 1.0\n"
                                               "set = { \"motors.drive.gear_ratio\" = 1e300 }\n");
  expect_input_error(run("simulate --script " + gear.string()),
                     gear.string() + ":8: set: motors.drive.gear_ratio: must be within");
  const fs::path twist = write("twist.toml", head + "twist = [1e308, 0, 0]\n");
  expect_input_error(run("simulate --script " + twist.string()),
                     twist.string() + ":5: twist[0]: must be within ±100 m/s (a physical range)");
  const fs::path waypoint = write("waypoint.toml", head + "waypoint = [0, 1e308, 0]\n");
  expect_input_error(run("simulate --script " + waypoint.string()),
                     waypoint.string() + ":5: waypoint[1]: must be within ±10000 m");
  expect_input_error(run("analyze --wrench 1,0,0 --truss-tensions 1e308,0,0,0,0"),
                     "--truss-tensions: each must be within ±1e+06 N (a physical range)");
  expect_input_error(run("design --offset-range 0.002:1e308"),
                     "--offset-range: each bound must be within 0.0005 to 2 m");
  expect_input_error(run("sweep design --radius-range 0.03:0.1:3 --offset-range 0:0.02:3"),
                     "--offset-range: each bound must be within 0.0005 to 2 m");
  for (const char* step : {"1e-9", "1e-5"}) {
    expect_input_error(run(std::string("sweep polar --step-deg ") + step),
                       "--step-deg: must be within 0.01 to 90° (a physical range)");
  }
  expect_input_error(run("analyze --heading-deg nan"), "--heading-deg: must be within ±360°");
  expect_input_error(run("analyze --steer-deg 0,0,1e300,0"), "--steer-deg: each angle must be");
  expect_input_error(run("design --objective acceleration --offset-range 0.01:0.03 --friction 1e9"),
                     "--friction: must be within 0.01 to 5");
  expect_input_error(run("analyze --robot paper-4-motors --set motors.steer.continuous_torque=0.9"),
                     "motors.steer.continuous_torque: must be at most peak_torque");
  const std::set<std::string> inputs{"gear.toml", "icy.toml", "twist.toml", "waypoint.toml"};
  EXPECT_EQ(files(), inputs);
}

// What a value causes is blamed on the line that holds the value.
TEST_F(BadValues, DerivedProblemsNameTheLineThatCausedThem) {
  const std::string paper4 = slurp(kAssets / "robots/paper-4.toml");
  // a [[module]] angle that moves module 1 onto module 0: its line, not geometry.angles_deg's
  const std::string robot = paper4 + "\n[[module]]\n[[module]]\nangle_deg = 5.0\n";
  const fs::path file = write("moved.toml", robot);
  const int line = static_cast<int>(std::count(robot.begin(), robot.end(), '\n'));
  expect_input_error(run("analyze --robot " + file.string()),
                     file.string() + ":" + std::to_string(line) +
                         ": module[1].angle_deg: modules 0 and 1 overlap");
  // an obstacle under the start pose: export refuses it as simulate does
  const fs::path world = write("step.toml",
                               "name = \"s\"\n[[obstacle]]\nkind = \"step\"\n"
                               "position = [0.1, 0.0]\nsize = [0.5, 0.5]\n"
                               "height = 0.01\n");
  expect_input_error(
      run("export --format mjcf --world " + world.string() + " --out " + (dir_ / "x.xml").string()),
      world.string() + ":2: obstacle[0]: lies under the start pose");
  EXPECT_FALSE(fs::exists(dir_ / "x.xml"));
  // the plant's own message, once
  const CliRun plant =
      run("simulate --script " + (kAssets / "demos/spin.toml").string() + " --plant paper-3");
  expect_input_error(plant, "--plant: the plant ");
  EXPECT_EQ(plant.err.find("--plant: --plant"), std::string::npos) << plant.err;
}

}  // namespace
