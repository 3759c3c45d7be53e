// Faults on the Bullet vehicle, found by the leave-one-module-out residuals: a steering encoder
// 2° off or a drive 5% strong, on each module of a four- and a three-module base, through the
// shipped figure-8; no suspect without a fault; quantised encoders keep the odometry.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/files/demo_script.hpp"
#include "app/run/run_statistics.hpp"
#include "app/run/simulation.hpp"
#include "core/base/units.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;

// The shipped figure-8 (kinematic, 20 s) on `robot`.
DemoScript figure8(const std::string& robot) {
  std::ifstream in(fs::path(OMNICASTER_ASSET_DIR) / "demos" / "figure8.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string script = text.str();
  const std::string line = "robot = \"paper-4\"";
  const auto at = script.find(line);
  EXPECT_NE(at, std::string::npos);
  script.replace(at, line.size(), "robot = \"" + robot + "\"");
  return parse_demo_script(script, "figure8.toml", fs::path(OMNICASTER_ASSET_DIR) / "demos");
}

struct FaultRun {
  RunStatistics stats;
  std::optional<int> final_suspect;  // the windowed one at the end
  double first_named = -1;           // when a module was first named [s]
  std::optional<int> wrongly_named;  // a module named that is not the faulty one
  double odometry_error = 0;         // final position [m]
};

// The isolation's floors were chosen for ideal rate servos (core/README.md, Fault isolation):
// these runs use the paper's ideal joints.
FaultRun play(const DemoScript& script, const Faults& faults, std::optional<int> faulty,
              std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), "motors.enabled=false");
  Simulation sim(script, overrides, faults);
  FaultRun run;
  while (!sim.done()) {
    sim.step();
    const ControlStep& s = sim.last();
    run.stats.add(s, sim.params().geometry.count, sim.dt());
    if (s.suspect && run.first_named < 0) run.first_named = s.t;
    if (s.suspect && s.suspect != faulty) run.wrongly_named = s.suspect;
  }
  EXPECT_FALSE(sim.divergence().has_value());
  run.final_suspect = sim.last().suspect;
  run.odometry_error = (sim.last().state.pose - sim.last().odometry.pose).head<2>().norm();
  return run;
}

struct FaultCase {
  std::string robot;
  bool steer;  // else drive
  int module;
};

void PrintTo(const FaultCase& c, std::ostream* os) {
  *os << c.robot << (c.steer ? ", steer 2° on module " : ", drive ×1.05 on module ") << c.module;
}

std::string case_name(const ::testing::TestParamInfo<FaultCase>& info) {
  return info.param.robot.substr(info.param.robot.find('-') + 1) + "_modules_" +
         (info.param.steer ? "steer_" : "drive_") + std::to_string(info.param.module);
}

class FaultIsolation : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FaultIsolation, TheFigureEightNamesTheFaultyModule) {
  const FaultCase& c = GetParam();
  Faults faults;
  if (c.steer)
    faults.steer = SteerFault{c.module, deg_to_rad(2.0)};
  else
    faults.drive = DriveFault{c.module, 1.05};
  const FaultRun run = play(figure8(c.robot), faults, c.module);
  EXPECT_EQ(run.stats.suspect(), c.module);
  EXPECT_EQ(run.final_suspect, c.module);
  EXPECT_FALSE(run.wrongly_named.has_value()) << "named " << *run.wrongly_named;
  EXPECT_GT(run.first_named, 0.0);
  EXPECT_LT(run.first_named, 5.0);
  const auto rms = run.stats.isolation_rms();
  ASSERT_TRUE(rms.has_value());
  // the named module stands out: its removal against the next-best removal
  const ModuleVector& by = c.steer ? rms->force_rms : rms->rate_rms;  // the telling one
  double next = std::numeric_limits<double>::infinity();
  for (int i = 0; i < by.size(); ++i) {
    if (i != c.module) next = std::min(next, by[i]);
  }
  RecordProperty("ratio_to_next", std::to_string(by[c.module] / next));
  RecordProperty("first_named_s", std::to_string(run.first_named));
}

std::vector<FaultCase> every_case() {
  std::vector<FaultCase> cases;
  for (const auto& [robot, n] : {std::pair{"paper-4", 4}, std::pair{"paper-3", 3}}) {
    for (const bool steer : {true, false}) {
      for (int k = 0; k < n; ++k) cases.push_back({robot, steer, k});
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Vehicle, FaultIsolation, ::testing::ValuesIn(every_case()), case_name);

TEST(FaultIsolation, NoFaultNoSuspect) {
  for (const std::string robot : {"paper-4", "paper-3"}) {
    SCOPED_TRACE(robot);
    const FaultRun run = play(figure8(robot), {}, std::nullopt);
    EXPECT_FALSE(run.stats.suspect().has_value());
    EXPECT_FALSE(run.wrongly_named.has_value()) << "named " << *run.wrongly_named;
  }
}

TEST(Encoders, FourThousandCountsKeepTheFigureEightOdometryWithinFiveMillimetres) {
  const FaultRun ideal = play(figure8("paper-4"), {}, std::nullopt);
  const FaultRun counted = play(figure8("paper-4"), {}, std::nullopt,
                                {"sensors.steer_counts=4096", "sensors.drive_counts=4096"});
  EXPECT_LT(counted.odometry_error, 0.005);
  EXPECT_FALSE(counted.stats.suspect().has_value());
  RecordProperty("odometry_error_ideal_mm", std::to_string(ideal.odometry_error * 1000));
  RecordProperty("odometry_error_4096_mm", std::to_string(counted.odometry_error * 1000));
}

}  // namespace
}  // namespace omnicaster
