// The omnicaster binary end to end: JSON keys, CSV columns, atomic outputs, exit codes and
// one-line errors (app/README.md, Errors and outputs). Runs the built binary as a user would.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "tests/support/cli_fixture.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using namespace omnicaster_tests;
using Cli = CliFixture;

TEST_F(Cli, Version) {
  const CliRun r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("omnicaster ", 0), 0u);
}

TEST_F(Cli, AnalyzeJsonHasExactlyTheDocumentedKeys) {
  const CliRun r = run("analyze --robot paper-4 --heading-deg 30 --twist 0.1,-0.05,0.1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  std::set<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.insert(k);
  EXPECT_EQ(keys, (std::set<std::string>{"modules", "inverse_jacobian", "forward_jacobian",
                                         "forward_twist", "task_space_inertia", "kinetic_energy",
                                         "translational_inertia", "rotational_inertia",
                                         "condition_number", "maneuverability_axes",
                                         "center_of_mass", "wheel_loads", "warnings"}));
  ASSERT_EQ(j["modules"].size(), 4u);
  for (const auto& m : j["modules"]) {
    for (const char* k :
         {"beta", "steer", "heading", "contact_point", "drive_rate", "steer_rate", "twist_rate"}) {
      EXPECT_TRUE(m.contains(k)) << k;
    }
    EXPECT_NEAR(m["heading"].get<double>(), M_PI / 6, 1e-12);  // all wheels along ψ = 30°
    EXPECT_NEAR(m["twist_rate"].get<double>(), 0.1 + m["steer_rate"].get<double>(), 1e-12);
  }
  EXPECT_EQ(j["inverse_jacobian"].size(), 8u);
  EXPECT_EQ(j["inverse_jacobian"][0].size(), 3u);
  EXPECT_EQ(j["forward_jacobian"].size(), 3u);
  EXPECT_EQ(j["forward_jacobian"][0].size(), 8u);
  // forward kinematics of the computed rates returns the requested twist
  EXPECT_NEAR(j["forward_twist"][0].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(j["forward_twist"][1].get<double>(), -0.05, 1e-12);
  EXPECT_NEAR(j["forward_twist"][2].get<double>(), 0.1, 1e-12);
  // kinetic energy is ½ ẋᵀ Λ ẋ of the printed Λ
  const std::array<double, 3> x{0.1, -0.05, 0.1};
  double energy = 0;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b)
      energy += 0.5 * x[a] * j["task_space_inertia"][a][b].get<double>() * x[b];
  }
  EXPECT_NEAR(j["kinetic_energy"].get<double>(), energy, 1e-9);
  for (const char* k : {"paper", "locked", "free"})
    EXPECT_EQ(j["translational_inertia"][k].size(), 2u);
  EXPECT_GE(j["condition_number"]["inertia_paper"].get<double>(), 1.0);
  EXPECT_GE(j["maneuverability_axes"][0].get<double>(), j["maneuverability_axes"][1].get<double>());
  // the loads carry the whole weight, and balance its moment about the contact points
  ASSERT_EQ(j["wheel_loads"].size(), 4u);
  ASSERT_EQ(j["center_of_mass"].size(), 3u);
  double weight = 0, moment_x = 0, moment_y = 0;
  for (int i = 0; i < 4; ++i) {
    const double n = j["wheel_loads"][i].get<double>();
    weight += n;
    moment_x += n * j["modules"][i]["contact_point"][0].get<double>();
    moment_y += n * j["modules"][i]["contact_point"][1].get<double>();
  }
  const double mass = 4 * 50.0 + 4 * 1.02;  // paper-4: m2, m1 and the fork and strut
  EXPECT_NEAR(weight, mass * 9.81, 1e-6);
  EXPECT_NEAR(moment_x / weight, j["center_of_mass"][0].get<double>(), 1e-9);
  EXPECT_NEAR(moment_y / weight, j["center_of_mass"][1].get<double>(), 1e-9);
  EXPECT_TRUE(j["warnings"].empty());
}

TEST_F(Cli, AnalyzeWarnsWhenTheTwistIsBeyondTheLimits) {
  const CliRun r = run("analyze --robot paper-4 --steer-deg 0,0,0,0 --twist 0,2,0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_FALSE(j["warnings"].empty());
  EXPECT_NE(j["warnings"].back().get<std::string>().find("scale it by"), std::string::npos);
}

// The note's spot values (paper-4 and xr4000 from rest with radial wheels), and the statics of the
// contact forces checked here: they sum to the wrench, their moments about the centre to M_z.
TEST_F(Cli, AnalyzeDistributesAWrenchByEachLaw) {
  struct Spot {
    const char* robot;
    double fy;
    std::vector<double> tensions;  // of min_torque
    double internal_force;         // of min_torque
  };
  for (const Spot& spot : {Spot{"paper-4", 309.2, {-39.6, -39.6, 39.6, 39.6, 0}, 112},
                           Spot{"xr4000", 250.4, {-48.0, 0, 48.0, 0, 0}, 96}}) {
    SCOPED_TRACE(spot.robot);
    const CliRun r =
        run(std::string("analyze --robot ") + spot.robot + " --steer-deg 0,0,0,0 --wrench 0," +
            std::to_string(spot.fy) + ",0 --truss-tensions 10,-20,0,5,30 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["truss_members"], json::parse("[[0,1],[1,2],[2,3],[3,0],[0,2]]"));
    const json& laws = j["torque_distribution"];
    const std::vector<double> commanded{10, -20, 0, 5, 30};
    for (int k = 0; k < 5; ++k) {
      EXPECT_NEAR(laws["min_torque"]["truss_tensions"][k].get<double>(), spot.tensions[k], 0.05);
      EXPECT_NEAR(laws["zero_internal"]["truss_tensions"][k].get<double>(), 0.0, 1e-9);
      EXPECT_NEAR(laws["commanded"]["truss_tensions"][k].get<double>(),
                  commanded[static_cast<std::size_t>(k)], 1e-9);
    }
    EXPECT_NEAR(laws["min_torque"]["internal_force"].get<double>(), spot.internal_force, 0.5);
    EXPECT_NEAR(laws["zero_internal"]["internal_force"].get<double>(), 0.0, 1e-9);
    for (const char* law : {"min_torque", "zero_internal", "commanded"}) {
      SCOPED_TRACE(law);
      EXPECT_EQ(laws[law]["joint_torques"].size(), 8u);
      double fx = 0, fy = 0, mz = 0;
      for (int i = 0; i < 4; ++i) {
        const json& f = laws[law]["contact_forces"][i];
        const json& c = j["modules"][i]["contact_point"];
        fx += f[0].get<double>();
        fy += f[1].get<double>();
        mz += c[0].get<double>() * f[1].get<double>() - c[1].get<double>() * f[0].get<double>();
      }
      EXPECT_NEAR(fx, 0.0, 1e-9);
      EXPECT_NEAR(fy, spot.fy, 1e-9);
      EXPECT_NEAR(mz, 0.0, 1e-9);
    }
  }
}

// `analyze --capacity`: the documented keys, 36 directions, every number finite, the isotropic
// figure the minimum of its list, and the achievable set inside both the actuators' and the grip's.
TEST_F(Cli, AnalyzeCapacityJsonHasTheDocumentedKeysAndIsConsistent) {
  for (const char* args : {"--robot paper-4 --steer-deg 0,0,0,0", "--robot xr4000 --heading-deg 30",
                           "--robot paper-4 --heading-deg 10 --twist 0.3,0.1,0.2"}) {
    SCOPED_TRACE(args);
    const CliRun r = run(std::string("analyze ") + args + " --capacity --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.find("inf"), std::string::npos);
    EXPECT_EQ(r.out.find("NaN"), std::string::npos);
    const json c = json::parse(r.out)["capacity"];
    std::set<std::string> keys;
    for (const auto& [k, v] : c.items()) keys.insert(k);
    EXPECT_EQ(keys, (std::set<std::string>{"directions_deg", "velocity", "wrench", "acceleration",
                                           "isotropic", "max_slope_deg"}));
    ASSERT_EQ(c["directions_deg"].size(), 36u);
    EXPECT_DOUBLE_EQ(c["directions_deg"][35].get<double>(), 350.0);
    const auto check_list = [](const json& list, const json& iso) {
      ASSERT_EQ(list.size(), 36u);
      double lowest = 1e300;
      int at = -1;
      for (int k = 0; k < 36; ++k) {
        ASSERT_TRUE(list[k].is_number());
        EXPECT_GE(list[k].get<double>(), 0.0);
        if (list[k].get<double>() < lowest) lowest = list[k].get<double>(), at = k;
      }
      EXPECT_DOUBLE_EQ(iso["value"].get<double>(), lowest);
      EXPECT_DOUBLE_EQ(iso["direction_deg"].get<double>(), 10.0 * at);
    };
    check_list(c["velocity"]["radial"], c["isotropic"]["velocity"]);
    EXPECT_GT(c["velocity"]["yaw_rate"].get<double>(), 0.0);
    for (const char* quantity : {"wrench", "acceleration"}) {
      SCOPED_TRACE(quantity);
      for (const char* set : {"actuators", "grip", "achievable"}) {
        check_list(c[quantity][set]["radial"], c["isotropic"][quantity][set]);
        EXPECT_GT(c[quantity][set]["yaw"].get<double>(), 0.0);
      }
      for (int k = 0; k < 36; ++k) {
        const double ach = c[quantity]["achievable"]["radial"][k].get<double>();
        EXPECT_LE(ach, c[quantity]["actuators"]["radial"][k].get<double>() * (1 + 1e-9));
        EXPECT_LE(ach, c[quantity]["grip"]["radial"][k].get<double>() * (1 + 1e-9));
      }
    }
    ASSERT_EQ(c["max_slope_deg"]["headings_deg"].size(), 36u);
    for (const json& s : c["max_slope_deg"]["slope_deg"]) {
      EXPECT_GT(s.get<double>(), 0.0);
      EXPECT_LT(s.get<double>(), 90.0);
    }
  }
  const CliRun text = run("analyze --robot paper-4 --capacity");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("capacity"), std::string::npos);
}

TEST_F(Cli, ReadableTableByDefault) {
  const CliRun r = run("analyze --robot xr4000");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("condition numbers"), std::string::npos);
  EXPECT_NE(r.out.find("xr4000"), std::string::npos);
}

TEST_F(Cli, PolarSweepCsvAndJson) {
  const CliRun r = run("sweep polar --robot paper-4 --counts 3,4,5 --step-deg 1 --csv " +
                       (dir_ / "polar.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(slurp(dir_ / "polar.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "count,heading_deg,cond_paper,cond_locked,cond_free,cond_maneuverability");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 3 * 360);

  const CliRun j = run("sweep polar --robot paper-4 --counts 4 --step-deg 5 --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const json table = json::parse(j.out);
  EXPECT_EQ(table["heading_deg"].size(), 72u);
  // N = 4 on the axes: the paper metric is lowest at the diagonals
  const auto& cond = table["cond_paper"];
  EXPECT_LT(cond[9].get<double>(), cond[0].get<double>());  // 45° < 0°
}

// `sweep polar --metric capacity`: its columns, and the achievable figure never above the
// actuators' or the grip's
TEST_F(Cli, CapacityPolarSweep) {
  const CliRun r =
      run("sweep polar --robot paper-4 --metric capacity --counts 3,4 --step-deg 10 "
          "--json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json t = json::parse(r.out);
  std::set<std::string> keys;
  for (const auto& [k, v] : t.items()) keys.insert(k);
  EXPECT_EQ(keys, (std::set<std::string>{"count", "heading_deg", "accel_actuators", "accel_grip",
                                         "accel_achievable", "achievable_direction_deg"}));
  ASSERT_EQ(t["count"].size(), 72u);
  for (std::size_t k = 0; k < 72; ++k) {
    const double ach = t["accel_achievable"][k].get<double>();
    EXPECT_GT(ach, 0.0);
    EXPECT_LE(ach, t["accel_actuators"][k].get<double>() * (1 + 1e-9));
    EXPECT_LE(ach, t["accel_grip"][k].get<double>() * (1 + 1e-9));
  }
  expect_input_error(run("sweep polar --robot paper-4 --metric capacty"), "--metric");
  expect_input_error(run("sweep polar --robot paper-4 --metric capacity --friction 0"),
                     "--friction");
}

// `design --objective acceleration` for paper-4-motors: an offset inside the range that
// beats b = r/√6 and the robot as built, and is a local optimum (the worst over headings of the
// polar sweep, a separate command, is lower 1.5 mm either side).
TEST_F(Cli, DesignForAccelerationBeatsROverSqrt6OnPaper4sMotors) {
  const CliRun r =
      run("design --robot paper-4-motors --objective acceleration --offset-range 0.002:0.1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const double b = j["caster_offset"].get<double>(), best = j["worst_acceleration"].get<double>();
  EXPECT_GT(b, 0.003);
  EXPECT_LT(b, 0.099);
  EXPECT_DOUBLE_EQ(j["at_r_over_sqrt6"]["caster_offset"].get<double>(), 0.05 / std::sqrt(6.0));
  EXPECT_GT(best, 1.2 * j["at_r_over_sqrt6"]["worst_acceleration"].get<double>());
  EXPECT_GT(best, j["as_built"]["worst_acceleration"].get<double>());
  EXPECT_TRUE(j["plateau"].is_null());
  for (const double db : {-0.0015, 0.0015}) {
    const CliRun s =
        run("sweep polar --robot paper-4-motors --metric capacity --counts 4 --step-deg 5 "
            "--json --set geometry.caster_offset=" +
            std::to_string(b + db));
    ASSERT_EQ(s.exit_code, 0) << s.err;
    const json table = json::parse(s.out);
    double worst = 1e300;
    for (const json& a : table["accel_achievable"]) worst = std::min(worst, a.get<double>());
    EXPECT_LT(worst, best) << db;
  }
  RecordProperty("caster_offset_for_acceleration", std::to_string(b));
  expect_input_error(run("design --robot paper-4 --objective speed --offset-range 0.002:0.1"),
                     "--objective");
}

TEST_F(Cli, DesignSweepCsv) {
  const CliRun r = run(
      "sweep design --robot paper-4 --radius-range 0.03:0.1:4 --offset-range 0.005:0.05:5 --csv " +
      (dir_ / "design.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(slurp(dir_ / "design.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "wheel_radius,caster_offset,cond_paper,cond_locked,cond_free,cond_maneuverability");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 20);
}

TEST_F(Cli, DesignSearchJson) {
  // paper-4 as shipped: the paper's model, ideal joints, no rotors
  const CliRun r = run("design --robot paper-4 --offset-range 0.002:0.1 --metric locked --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* k : {"caster_offset", "wheel_radius", "worst_condition", "metric", "table"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_NEAR(j["caster_offset"].get<double>(), 0.05 / std::sqrt(6.0), 1e-4);
  EXPECT_EQ(j["metric"], "locked");
}

// paper-4-motors: the rotors reflected through the gears, G² J, weigh on the wheel's spin and on
// the steer. With yaw held, a push along every wheel moves m1 + m2 and spins the wheel and its
// rotor, one across them swings each fork and its steer rotor at v / b: equal at
// b² = (I_yaw + X_steer) / (m1 + (I_spin + X_drive) / r²), worked out here from the robot file.
TEST_F(Cli, DesignWithMotorsMovesTheOptimalOffset) {
  const CliRun r =
      run("design --robot paper-4-motors --offset-range 0.002:0.1 --metric locked --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const double r_wheel = 0.05, m1 = 1.0;
  const double spin = m1 * r_wheel * r_wheel / 2, yaw = m1 * r_wheel * r_wheel / 4;
  const double drive = 30.0 * 30.0 * 2.1e-5, steer = 30.0 * 30.0 * 2.4e-6;  // paper-4-motors
  const double expected = std::sqrt((yaw + steer) / (m1 + (spin + drive) / (r_wheel * r_wheel)));
  EXPECT_NEAR(j["caster_offset"].get<double>(), expected, 1e-4);
  EXPECT_NEAR(j["worst_condition"].get<double>(), 1.0, 1e-4);
  RecordProperty("caster_offset_with_motors", std::to_string(j["caster_offset"].get<double>()));
}

// paper-4 as shipped reproduces the paper: with r free the optimal ratio of the paper's metric is
// 1/√6 within 0.2%, and Fig 6's N = 4 curve spans the paper model's 1.00019 … 1.00113.
TEST_F(Cli, Paper4AsShippedReproducesThePapersOptimumAndFig6) {
  const CliRun d =
      run("design --robot paper-4 --offset-range 0.002:0.1 --radius-range 0.03:0.125 --json");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const json j = json::parse(d.out);
  ASSERT_TRUE(j["optimal_ratio"].is_number());
  EXPECT_NEAR(j["optimal_ratio"].get<double>() * std::sqrt(6.0), 1.0, 0.002);
  const CliRun polar = run("sweep polar --robot paper-4 --counts 4 --step-deg 1 --json");
  ASSERT_EQ(polar.exit_code, 0) << polar.err;
  const json p = json::parse(polar.out);
  std::vector<double> kappa = p["cond_paper"].get<std::vector<double>>();
  EXPECT_NEAR(*std::min_element(kappa.begin(), kappa.end()), 1.00019, 1e-5);
  EXPECT_NEAR(*std::max_element(kappa.begin(), kappa.end()), 1.00113, 1e-5);
}

// With r free: the optimal line's ratio and radius range, and the best b for the robot's own r
// (not a corner of the grid)
TEST_F(Cli, DesignWithRadiusFreeReportsTheOptimalLine) {
  const CliRun r =
      run("design --robot paper-4 --offset-range 0.002:0.1 --radius-range 0.03:0.125 "
          "--metric locked --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j["optimal_ratio"].is_number()) << r.out.substr(0, 400);
  EXPECT_NEAR(j["optimal_ratio"].get<double>(), 1.0 / std::sqrt(6.0), 2e-3);
  ASSERT_EQ(j["radius_range"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["radius_range"][0].get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(j["radius_range"][1].get<double>(), 0.125);
  const double r_robot = j["wheel_radius"].get<double>();
  EXPECT_DOUBLE_EQ(r_robot, 0.05);  // paper-4's own wheel
  EXPECT_NEAR(j["caster_offset"].get<double>(), r_robot / std::sqrt(6.0), 1e-4);
  EXPECT_TRUE(j["best_over_both"].is_null());
  EXPECT_EQ(j["line"].size(), 9u);
}

TEST_F(Cli, BadInputIsOneLineWithExitCode2) {
  const fs::path robot =
      write("bad.toml", slurp(fs::path(OMNICASTER_ASSETS_DIR) / "robots/paper-4.toml") +
                            "\n[extra]\nfoo = 1\n");
  expect_input_error(run("analyze --robot " + robot.string()), robot.string() + ":");
  expect_input_error(run("analyze --robot paper-4 --set geometry.caster_ofset=0.1"),
                     "caster_offset");
  expect_input_error(run("analyze --robot paper-4 --set geometry.count=9"), "geometry.count");
  expect_input_error(run("analyze --robot paper-4 --steer-deg 1,2,3"), "--steer-deg");
  expect_input_error(run("analyze --robot paper-4 --twist 1,x,0"), "--twist");
  expect_input_error(run("analyze --robot no-such-robot"), "no-such-robot");
  expect_input_error(
      run("sweep design --robot paper-4 --radius-range 0.1:0.05:3 --offset-range 0.01:0.02:3"),
      "--radius-range");
  expect_input_error(run("design --robot paper-4 --offset-range 0.01:0.1 --metric best"),
                     "--metric");
  expect_input_error(run("sweep polar --robot paper-4 --counts 3,1"), "--counts");
  expect_input_error(run("analyze --no-such-flag"), "no-such-flag");
  expect_input_error(run("analyze --robot paper-4 --wrench 1,2"), "--wrench");
  expect_input_error(run("analyze --robot paper-4 --wrench 1,inf,0"), "--wrench");
  expect_input_error(run("analyze --robot paper-4 --wrench 1,0,0 --truss-tensions 1,2"),
                     "--truss-tensions");
  expect_input_error(run("analyze --robot paper-4 --set controller.truss_tensions=[1,2]"),
                     "truss_tensions");
  // the internal damping above half its explicit-step bound, the bound in the message
  // (paper-4-motors' rotors add to the wheels' own inertias: 142.9 N s/m on ideal joints)
  const CliRun damping =
      run("analyze --robot paper-4-motors --set controller.internal_damping=10000");
  expect_input_error(damping, "controller.internal_damping: must be at most 2030.9");
  const CliRun ideal = run("analyze --robot paper-4 --set controller.internal_damping=1000");
  expect_input_error(ideal, "controller.internal_damping: must be at most 142.9");
}

TEST_F(Cli, TwoModulesSayIsolationNeedsThree) {
  const std::string square = (fs::path(OMNICASTER_ASSETS_DIR) / "demos/square.toml").string();
  const std::string two = " --set geometry.count=2 --set geometry.angles_deg=[0,180]";
  const CliRun r = run("simulate --script " + square + two + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["fault_isolation"]["suspect"].is_null());
  EXPECT_TRUE(j["fault_isolation"]["residuals"].is_null());
  EXPECT_EQ(j["fault_isolation"]["note"], "isolation needs three modules or more");
  const CliRun text = run("simulate --script " + square + two);
  EXPECT_NE(text.out.find("fault isolation needs three modules or more"), std::string::npos);
}

TEST_F(Cli, AFaultOnAModuleTheRobotLacksIsRefused) {
  const std::string square = (fs::path(OMNICASTER_ASSETS_DIR) / "demos/square.toml").string();
  expect_input_error(run("simulate --script " + square + " --perturb-steer 4,2"),
                     "--perturb-steer");
  expect_input_error(run("simulate --script " + square + " --perturb-drive 9,1.05"),
                     "--perturb-drive");
  expect_input_error(run("simulate --script " + square + " --perturb-steer 1,2,3"),
                     "--perturb-steer");
  const fs::path script = write("fault.toml",
                                "robot = \"paper-3\"\nduration = 2.0\n[[event]]\nt = 0.0\n"
                                "twist = [0.1, 0.0, 0.0]\n[[event]]\nt = 1.0\n"
                                "fault = { steer = [3, 2.0] }\n");
  // named at its event, whose robot (rebuilt by a `set`, say) can differ from the first
  expect_input_error(run("simulate --script " + script.string()),
                     script.string() + ":6: fault.steer");
}

TEST_F(Cli, FailedWriteLeavesNothingBehind) {
  const fs::path target = dir_ / "missing_dir" / "polar.csv";
  const CliRun r = run("sweep polar --robot paper-4 --csv " + target.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(target));

  // a successful write leaves only the target, no temporary file
  const CliRun ok =
      run("sweep polar --robot paper-4 --counts 4 --csv " + (dir_ / "polar.csv").string());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(files(), (std::set<std::string>{"polar.csv"}));
}

// export (README.md, Export): both formats written whole; a bad format, a world for URDF or a
// bad override is one line with exit 2, an unwritable --out exit 1, and no file is left behind.
TEST_F(Cli, ExportWritesUrdfAndMjcfAndRefusesBadInput) {
  const fs::path urdf = dir_ / "paper-4.urdf", mjcf = dir_ / "paper-4.xml";
  const CliRun u = run("export --robot paper-4 --format urdf --out " + urdf.string());
  ASSERT_EQ(u.exit_code, 0) << u.err;
  EXPECT_NE(slurp(urdf).find("<robot name=\"paper-4\">"), std::string::npos);
  EXPECT_NE(slurp(urdf).find("<joint name=\"steer_3\" type=\"continuous\">"), std::string::npos);
  const CliRun m =
      run("export --robot paper-4 --format mjcf --world ramp --set limits.drive_rate=30 "
          "--out " +
          mjcf.string());
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(slurp(mjcf).find("<geom name=\"obstacle_0_up\""), std::string::npos);
  EXPECT_NE(slurp(mjcf).find("ctrlrange=\"-30 30\""), std::string::npos);
  EXPECT_EQ(files(), (std::set<std::string>{"paper-4.urdf", "paper-4.xml"}));

  const auto one_line = [](const CliRun& r) {
    return std::count(r.err.begin(), r.err.end(), '\n') == 1 && r.err.rfind("omnicaster: ", 0) == 0;
  };
  const fs::path other = dir_ / "other.urdf";
  const CliRun format = run("export --robot paper-4 --format sdf --out " + other.string());
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_TRUE(one_line(format)) << format.err;
  EXPECT_NE(format.err.find("--format: expected urdf or mjcf, got 'sdf'"), std::string::npos)
      << format.err;
  const CliRun world = run("export --format urdf --world ramp --out " + other.string());
  EXPECT_EQ(world.exit_code, 2);
  EXPECT_TRUE(one_line(world)) << world.err;
  const CliRun set =
      run("export --format mjcf --set geometry.caster_ofset=0.1 --out " + other.string());
  EXPECT_EQ(set.exit_code, 2);
  EXPECT_TRUE(one_line(set)) << set.err;
  EXPECT_NE(set.err.find("caster_ofset"), std::string::npos) << set.err;
  const fs::path unwritable = dir_ / "missing_dir" / "paper-4.urdf";
  const CliRun write = run("export --format urdf --out " + unwritable.string());
  EXPECT_EQ(write.exit_code, 1);
  EXPECT_TRUE(one_line(write)) << write.err;
  EXPECT_NE(write.err.find("cannot write"), std::string::npos) << write.err;
  EXPECT_FALSE(fs::exists(unwritable));
  // nothing but the two good files
  EXPECT_EQ(files(), (std::set<std::string>{"paper-4.urdf", "paper-4.xml"}));
}

TEST_F(Cli, SimulateIsDeterministicAcrossProcesses) {
  const std::string spin = (fs::path(OMNICASTER_ASSETS_DIR) / "demos/spin.toml").string();
  const CliRun a = run("simulate --script " + spin + " --json");
  const CliRun b = run("simulate --script " + spin + " --json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const json ja = json::parse(a.out), jb = json::parse(b.out);
  EXPECT_EQ(ja["state_hash"], jb["state_hash"]);
  EXPECT_EQ(ja["final_pose"], jb["final_pose"]);
  for (const char* k :
       {"sim_seconds", "steps", "wall_seconds", "real_time_factor", "twist_rms_error", "final_pose",
        "final_odometry_pose", "odometry_error", "max_slip_speed", "max_steer_torque",
        "max_drive_torque", "kinetic_energy_relative_error", "state_hash"}) {
    EXPECT_TRUE(ja.contains(k)) << k;
  }
  EXPECT_EQ(ja["state_hash"].get<std::string>().size(), 16u);
}

TEST_F(Cli, SimulateTelemetryColumns) {
  const std::string square = (fs::path(OMNICASTER_ASSETS_DIR) / "demos/square.toml").string();
  const fs::path csv_path = dir_ / "t.csv";
  const CliRun r = run("simulate --script " + square + " --telemetry " + csv_path.string() +
                       " --telemetry-every 100");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(slurp(csv_path));
  std::string header;
  std::getline(csv, header);
  std::string expected = "t,x,y,theta,vx,vy,w,vx_ref,vy_ref,w_ref,x_odom,y_odom,theta_odom";
  for (int i = 0; i < 4; ++i) {
    for (const char* c :
         {"steer_", "steer_rate_", "steer_rate_cmd_", "drive_rate_", "drive_rate_cmd_",
          "steer_torque_", "drive_torque_", "normal_force_", "slip_"}) {
      expected += "," + std::string(c) + std::to_string(i);
    }
  }
  expected += ",odom_residual,z,roll,pitch";
  for (int i = 0; i < 4; ++i) {
    for (const char* c : {"fx_", "fy_", "grip_use_", "suspension_"}) {
      expected += "," + std::string(c) + std::to_string(i);
    }
  }
  for (const char* c : {"tension_", "elongation_rate_"}) {
    for (int k = 0; k < 5; ++k) expected += "," + std::string(c) + std::to_string(k);
  }
  for (const char* c : {"rate_residual_", "force_residual_"}) {
    for (int i = 0; i < 4; ++i) expected += "," + std::string(c) + std::to_string(i);
  }
  expected += ",internal_force,suspect";
  for (const char* c : {"motor_speed_", "current_", "power_"}) {
    for (int j = 0; j < 8; ++j) expected += "," + std::string(c) + std::to_string(j);
  }
  for (const char* c : {"drive_encoder_", "steer_encoder_"}) {
    for (int i = 0; i < 4; ++i) expected += "," + std::string(c) + std::to_string(i);
  }
  EXPECT_EQ(header, expected);
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_GT(rows, 10);
}

// The summary's duty against the telemetry: each joint's ∫ τ q̇ dt by the trapezoid rule over the
// CSV's torque and rate columns, the motor-side figures from paper-4-motors.toml's gears; on the
// figure-8 and on the ramp (up and down: energy both ways), both with --robot paper-4-motors.
TEST_F(Cli, DutyEnergyIsTheTelemetrysPowerIntegral) {
  for (const char* demo : {"figure8", "ramp"}) {
    SCOPED_TRACE(demo);
    const std::string script =
        (fs::path(OMNICASTER_ASSETS_DIR) / "demos" / (std::string(demo) + ".toml")).string();
    const fs::path csv_path = dir_ / "duty.csv";
    const CliRun r = run("simulate --script " + script +
                         " --robot paper-4-motors --json --telemetry " + csv_path.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json duty = json::parse(r.out)["duty"];
    std::istringstream csv(slurp(csv_path));
    std::string line;
    std::getline(csv, line);
    std::vector<std::string> names;
    for (std::string_view rest = line; !rest.empty();) {
      const std::size_t comma = rest.find(',');
      names.emplace_back(rest.substr(0, comma));
      rest = comma == std::string_view::npos ? "" : rest.substr(comma + 1);
    }
    const auto column = [&](const std::string& name) {
      return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
    };
    std::vector<std::vector<double>> rows;
    while (std::getline(csv, line)) {
      std::vector<double> values;
      std::istringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) values.push_back(std::stod(cell));
      rows.push_back(values);
    }
    ASSERT_GT(rows.size(), 1000u);
    for (int j = 0; j < 8; ++j) {
      const std::string kind = j % 2 == 0 ? "drive" : "steer";
      const std::string i = std::to_string(j / 2);
      const std::size_t t = column("t"), tau = column(kind + "_torque_" + i),
                        rate = column(kind + "_rate_" + i),
                        speed = column("motor_speed_" + std::to_string(j));
      double energy = 0, peak_speed = 0;
      for (std::size_t k = 1; k < rows.size(); ++k) {
        energy += 0.5 * (rows[k][tau] * rows[k][rate] + rows[k - 1][tau] * rows[k - 1][rate]) *
                  (rows[k][t] - rows[k - 1][t]);
        peak_speed = std::max(peak_speed, std::abs(rows[k][rate]));
        // the motor turns G times its joint (30:1 on both in paper-4-motors.toml)
        EXPECT_NEAR(rows[k][speed], 30.0 * rows[k][rate] * 60 / (2 * M_PI),
                    1e-6 * (1 + std::abs(rows[k][speed])));
      }
      const json& d = duty["joints"][static_cast<std::size_t>(j)];
      EXPECT_EQ(d["joint"], kind + "_" + i);
      EXPECT_NEAR(d["energy"].get<double>(), energy, 0.005 * std::abs(energy) + 1e-6) << kind << i;
      EXPECT_NEAR(d["peak_speed"].get<double>(), 30.0 * peak_speed * 60 / (2 * M_PI),
                  0.001 * d["peak_speed"].get<double>());
    }
    EXPECT_GT(duty["electrical_energy"].get<double>(), 0.0);
  }
}

TEST_F(Cli, DivergenceStopsWithTimeAndQuantityAndKeepsTelemetry) {
  // operational-space gains far past K_v dt ≲ 1 with the torque limits lifted: it must blow up
  const std::string demo =
      (fs::path(OMNICASTER_ASSETS_DIR) / "demos/osc-vs-kinematic.toml").string();
  const fs::path csv_path = dir_ / "t.csv";
  const CliRun r =
      run("simulate --script " + demo + " --set controller.kv=5000 --set controller.kp=1000000 " +
          "--set limits.drive_torque=10000 --set limits.steer_torque=10000 " +
          "--set motors.enabled=false --telemetry " + csv_path.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("diverged at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rate"), std::string::npos) << r.err;
  std::istringstream csv(slurp(csv_path));
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_GT(rows, 1000);  // what was simulated is kept, a whole file
}

TEST_F(Cli, SimulateBadInput) {
  const fs::path script = write(
      "bad.toml", "robot = \"paper-4\"\nduration = 5.0\n[[event]]\nt = 6.0\ntwist = [0.1, 0, 0]\n");
  expect_input_error(run("simulate --script " + script.string()), script.string() + ":4:");
  expect_input_error(run("simulate --script " + (dir_ / "missing.toml").string()), "missing.toml");
  EXPECT_FALSE(fs::exists(dir_ / "t.csv"));
}

// A 1 s script with a caption, a camera change and a screenshot, for the render tests.
std::string short_script() {
  return "robot = \"paper-4\"\nduration = 1.0\n"
         "[[event]]\nt = 0.0\ntwist = [0.2, 0.1, 0.3]\ncaption = \"render test\"\n"
         "[[event]]\nt = 0.5\ncamera = \"top\"\nscreenshot = \"half.png\"\n";
}

bool is_png(const fs::path& p) {
  return slurp(p).rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}

TEST_F(Cli, RenderWritesFramesAndScreenshotsReproducibly) {
  const fs::path script = write("short.toml", short_script());
  const std::string args =
      "render --script " + script.string() + " --size 320x240 --fps 10 --json --out ";
  const CliRun a = run(args + (dir_ / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const json summary = json::parse(a.out);
  EXPECT_EQ(summary["frames"], 11);
  for (const char* k : {"frames", "wall_seconds", "frames_per_second", "out_dir", "video"})
    EXPECT_TRUE(summary.contains(k)) << k;
  EXPECT_TRUE(is_png(dir_ / "a" / "frame_00000.png"));
  EXPECT_TRUE(is_png(dir_ / "a" / "frame_00010.png"));
  EXPECT_FALSE(fs::exists(dir_ / "a" / "frame_00011.png"));
  EXPECT_TRUE(is_png(dir_ / "a" / "half.png"));
  EXPECT_EQ(slurp(dir_ / "a" / "half.png"), slurp(dir_ / "a" / "frame_00005.png"));
  // the same script twice: byte-identical frames
  ASSERT_EQ(run(args + (dir_ / "b").string()).exit_code, 0);
  for (int k = 0; k <= 10; ++k) {
    const std::string name = "frame_0000" + std::to_string(k % 10) + ".png";
    const std::string frame = k < 10 ? name : "frame_00010.png";
    EXPECT_EQ(slurp(dir_ / "a" / frame), slurp(dir_ / "b" / frame)) << frame;
  }
  // nothing but frames and the screenshot: no temporary files left
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "a"))
    files += e.path().filename().string()[0] != '.';
  EXPECT_EQ(files, 12);
}

TEST_F(Cli, RenderBadArguments) {
  const fs::path script = write("short.toml", short_script());
  const std::string base = "render --script " + script.string();
  expect_input_error(run(base + " --out " + (dir_ / "o").string() + " --size 100"), "--size");
  expect_input_error(run(base + " --out " + (dir_ / "o").string() + " --size 99x100"), "--size");
  expect_input_error(run(base + " --out " + (dir_ / "o").string() + " --panels wheels,bogus"),
                     "bogus");
  const fs::path escaping =
      write("escape.toml",
            "robot = \"paper-4\"\nduration = 1.0\n[[event]]\nt = 0.0\nscreenshot = \"../x.png\"\n");
  expect_input_error(
      run("render --script " + escaping.string() + " --out " + (dir_ / "o").string()),
      "escape.toml:5:");
  // an output directory that cannot exist: exit 1, one line
  write("file", "x");
  const CliRun r = run(base + " --out " + (dir_ / "file" / "sub").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot create the output directory"), std::string::npos) << r.err;
}

TEST_F(Cli, RenderVideoNeedsFfmpegAndNamesThePackage) {
  const fs::path script = write("short.toml", short_script());
  const std::string cmd = "env PATH=/nonexistent " + std::string(OMNICASTER_BIN) +
                          " render --script " + script.string() + " --size 320x240 --fps 5 --out " +
                          (dir_ / "v").string() + " --video " + (dir_ / "v.mp4").string() + " 2>" +
                          (dir_ / "err").string();
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(slurp(dir_ / "err").find("Debian package: ffmpeg"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
}

TEST_F(Cli, RenderVideo) {
  const fs::path script = write("short.toml", short_script());
  const CliRun r = run("render --script " + script.string() + " --size 320x240 --fps 10 --out " +
                       (dir_ / "v").string() + " --video " + (dir_ / "v.mp4").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(dir_ / "v.mp4"), 1000u);
  EXPECT_EQ(slurp(dir_ / "v.mp4").substr(4, 4), "ftyp");
}

TEST_F(Cli, ScreenshotAndFigures) {
  const CliRun r = run("screenshot --robot xr4000 --heading-deg 45 --size 640x360 --out " +
                       (dir_ / "s.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_png(dir_ / "s.png"));
  for (const char* fig : {"fig4", "fig5", "fig6", "ellipsoids", "capacity"}) {
    const fs::path out = dir_ / (std::string(fig) + ".png");
    const CliRun f =
        run(std::string("figure ") + fig + " --robot paper-4 --size 800x600 --out " + out.string());
    ASSERT_EQ(f.exit_code, 0) << f.err;
    EXPECT_TRUE(is_png(out)) << fig;
  }
  expect_input_error(run("figure fig7 --robot paper-4 --out " + (dir_ / "x.png").string()), "fig7");
}

// The duty figure of a run, played or read back; what it needs, said in one line
TEST_F(Cli, DutyFigureFromAScriptOrATelemetryFile) {
  const fs::path script = write("short.toml",
                                "robot = \"paper-4\"\nduration = 1.5\n[[event]]\nt = 0.0\n"
                                "twist = [0.5, 0.2, 0.5]\n");
  const fs::path png = dir_ / "duty.png";
  ASSERT_EQ(run("figure duty --script " + script.string() + " --size 800x600 --out " + png.string())
                .exit_code,
            0);
  EXPECT_TRUE(is_png(png));
  const fs::path csv = dir_ / "short.csv";
  ASSERT_EQ(run("simulate --script " + script.string() + " --telemetry " + csv.string()).exit_code,
            0);
  const fs::path png2 = dir_ / "duty2.png";
  const CliRun r = run("figure duty --telemetry " + csv.string() +
                       " --robot paper-4 --size 800x600 --out " + png2.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_png(png2));
  // no run, a run for another figure, the wrong robot, a file without the columns
  expect_input_error(run("figure duty --robot paper-4 --out " + png.string()), "--script FILE");
  expect_input_error(run("figure fig4 --script " + script.string() + " --out " + png.string()),
                     "only the duty figure");
  expect_input_error(
      run("figure duty --telemetry " + csv.string() + " --robot paper-3 --out " + png.string()),
      "more than the robot's 3 modules");
  const fs::path bad = write("bad.csv", "t,x\n0,1\n");
  expect_input_error(run("figure duty --telemetry " + bad.string() + " --out " + png.string()),
                     bad.string() + ":1: no column 'drive_torque_0'");
  const fs::path junk = write("junk.csv", "t,drive_torque_0\n0,1\n0.1,abc\n");
  expect_input_error(run("figure duty --telemetry " + junk.string() + " --out " + png.string()),
                     junk.string() + ":3: column 'drive_torque_0': not a finite number: 'abc'");
}

// ---- SIGINT and SIGTERM stop a long run cleanly

// The binary started in the background with its output in `dir`; signal() and wait() follow.
class Child {
 public:
  Child(const std::vector<std::string>& args, const fs::path& dir) {
    std::vector<std::string> argv{OMNICASTER_BIN};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> c;
    for (std::string& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, (dir / "child.out").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, (dir / "child.err").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    EXPECT_EQ(posix_spawn(&pid_, c[0], &actions, nullptr, c.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
  }
  void signal(int sig) const { ::kill(pid_, sig); }
  // The exit code, or -1 if it was killed by a signal (which a clean stop never is).
  int wait() const {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
};

// Waits until `ready` holds (at most 60 s).
template <typename F>
bool eventually(F&& ready) {
  for (int k = 0; k < 6000; ++k) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

int count_frames(const fs::path& dir) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    n += e.path().filename().string().rfind("frame_", 0) == 0;
  }
  return n;
}

// A PNG written to its end: the signature, then the IEND chunk last.
bool is_complete_png(const fs::path& p) {
  const std::string data = slurp(p);
  return data.rfind("\x89PNG\r\n\x1a\n", 0) == 0 && data.size() > 20 &&
         data.compare(data.size() - 8, 4, "IEND") == 0;
}

TEST_F(Cli, SignalDuringRenderVideoStopsCleanly) {
  const fs::path tour = fs::path(OMNICASTER_ASSETS_DIR) / "demos" / "tour.toml";
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig == SIGINT ? "SIGINT" : "SIGTERM");
    const fs::path out = dir_ / ("render" + std::to_string(sig));
    const Child child({"render", "--script", tour.string(), "--size", "320x240", "--out",
                       out.string(), "--video", (out / "tour.mp4").string()},
                      dir_);
    ASSERT_TRUE(eventually([&] { return count_frames(out) >= 5; }));
    child.signal(sig);
    EXPECT_EQ(child.wait(), 128 + sig);
    const std::string err = slurp(dir_ / "child.err");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(
        err.find(sig == SIGINT ? "stopped by SIGINT at frame" : "stopped by SIGTERM at frame"),
        std::string::npos)
        << err;
    // only whole frames are left: no partial video, no temporary PNG, no missing frame
    int frames = 0, pngs = 0;
    for (const auto& e : fs::directory_iterator(out)) {
      const std::string name = e.path().filename().string();
      EXPECT_NE(name[0], '.') << name;
      EXPECT_NE(name, "tour.mp4");
      EXPECT_TRUE(is_complete_png(e.path())) << name;
      frames += name.rfind("frame_", 0) == 0;
      ++pngs;  // the frames and the script's screenshots
    }
    EXPECT_GE(frames, 5);
    EXPECT_LT(frames, 901);
    char last[32];
    std::snprintf(last, sizeof last, "frame_%05d.png", frames - 1);
    EXPECT_TRUE(fs::exists(out / last)) << "frames are kept from the first on, without gaps";
    EXPECT_NE(err.find(std::to_string(pngs) + " PNGs kept"), std::string::npos) << err;
  }
}

TEST_F(Cli, SignalDuringSimulateKeepsAValidTelemetry) {
  // a long run, so that the signal arrives in the middle of it
  const fs::path script = write("long.toml",
                                "robot = \"paper-4\"\nduration = 600.0\n[[event]]\nt = 0.0\n"
                                "twist = [0.0, 0.0, 0.5]\n");
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path csv = dir_ / ("telemetry" + std::to_string(sig) + ".csv");
    const Child child({"simulate", "--script", script.string(), "--telemetry", csv.string(),
                       "--telemetry-every", "100"},
                      dir_);
    // long enough for the first rows even in the sanitizer build (start-up, 0.3 s of settling)
    std::this_thread::sleep_for(std::chrono::milliseconds(2000));
    child.signal(sig);
    EXPECT_EQ(child.wait(), 128 + sig);
    const std::string err = slurp(dir_ / "child.err");
    EXPECT_NE(err.find("the telemetry so far is in"), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    // a header and whole rows, each with every column
    std::istringstream rows(slurp(csv));
    std::string header, row;
    ASSERT_TRUE(std::getline(rows, header));
    const auto columns = std::count(header.begin(), header.end(), ',');
    int n = 0;
    while (std::getline(rows, row)) {
      EXPECT_EQ(std::count(row.begin(), row.end(), ','), columns);
      ++n;
    }
    EXPECT_GT(n, 0);
    EXPECT_LT(n, 6000);
    for (const auto& e : fs::directory_iterator(dir_))
      EXPECT_NE(e.path().filename().string()[0], '.');
  }
}

}  // namespace

namespace omnicaster {
namespace {

// calibrate says when not to trust its answer: a base that stood still reveals nothing, and a
// kinematic-mode drive of a mis-built base (its rate servos make the wheels fight and slide)
// leaves a residual the model does not explain; both are warnings on stderr and in the JSON,
// exit 0, and --write refuses them without --force. The calibration pattern in operational
// space on the same base has no warning and writes.
TEST_F(Cli, CalibrateWarnsWhenItsAnswerIsNotToBeTrusted) {
  const std::string errors =
      "\n[[module]]\nangle_deg = 1.5\ncaster_offset = 0.023\nwheel_radius = 0.0485\n"
      "[[module]]\nsteer_offset_deg = 2.0\nradius = 0.328\n[[module]]\n[[module]]\n"
      "caster_offset = 0.018\n";
  const fs::path plant =
      write("plant.toml", slurp(fs::path(OMNICASTER_ASSETS_DIR) / "robots/paper-4.toml") + errors);
  const fs::path still = write("still.toml",
                               "robot = \"paper-4\"\nduration = 3.0\n[[event]]\nt = 0.0\n"
                               "twist = [0.0, 0.0, 0.0]\n");
  const std::string pattern = (fs::path(OMNICASTER_ASSETS_DIR) / "demos/calibration.toml").string();
  struct Case {
    std::string name, simulate;
    bool trusted;
    std::string warning;
  };
  for (const Case& c :
       {Case{"still", "--script " + still.string(), false, "the drive revealed no parameter"},
        Case{"kinematic",
             "--script " + pattern + " --plant " + plant.string() + " --controller kinematic",
             false, "the no-slip residual after the fit is"},
        Case{"pattern", "--script " + pattern + " --plant " + plant.string(), true, ""}}) {
    SCOPED_TRACE(c.name);
    const fs::path csv = dir_ / (c.name + ".csv"), out = dir_ / (c.name + "_calibrated.toml");
    ASSERT_EQ(run("simulate " + c.simulate + " --telemetry " + csv.string()).exit_code, 0);
    const CliRun r = run("calibrate --robot paper-4 --json --telemetry " + csv.string() +
                         " --write " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["warnings"].empty(), c.trusted) << j["warnings"].dump();
    EXPECT_EQ(fs::exists(out), c.trusted);
    if (c.trusted) continue;
    EXPECT_NE(r.err.find("omnicaster: warning: " + c.warning), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not written"), std::string::npos) << r.err;
    // --force writes it anyway (what the drive did see, if anything)
    const CliRun forced = run("calibrate --robot paper-4 --telemetry " + csv.string() +
                              " --write " + out.string() + " --force");
    EXPECT_EQ(forced.exit_code, 0) << forced.err;
    EXPECT_TRUE(fs::exists(out));
  }
}

// calibrate: a telemetry file without the columns it needs, one of another robot, too few rows:
// one line naming the file, exit 2; and --write gives a robot file with [[module]] tables
TEST_F(Cli, CalibrateRefusesBadTelemetryAndWritesCorrections) {
  const std::string script = (fs::path(OMNICASTER_ASSETS_DIR) / "demos/spin.toml").string();
  const fs::path csv = dir_ / "spin.csv";
  ASSERT_EQ(
      run("simulate --script " + script + " --robot paper-4-motors --telemetry " + csv.string())
          .exit_code,
      0);
  const std::string text = slurp(csv);
  // without the steer encoders: the first line of the file, the column named
  const fs::path old_csv = write("old.csv", "t,x,y,theta\n0,0,0,0\n0.001,0,0,0\n");
  expect_input_error(run("calibrate --robot paper-4-motors --telemetry " + old_csv.string()),
                     old_csv.string() + ":");
  expect_input_error(run("calibrate --robot paper-4-motors --telemetry " + old_csv.string()),
                     "steer_encoder_0");
  expect_input_error(run("calibrate --robot paper-3 --telemetry " + csv.string()),
                     "the telemetry has 4 modules (steer_encoder_i columns), the robot 3");
  const std::size_t cut = [&] {
    std::size_t at = 0;
    for (int line = 0; line < 101; ++line) at = text.find('\n', at) + 1;
    return at;
  }();
  const fs::path short_csv = write("short.csv", text.substr(0, cut));
  expect_input_error(run("calibrate --robot paper-4-motors --telemetry " + short_csv.string()),
                     "too few rows for a calibration: 100, it takes at least 200");
  const fs::path out = dir_ / "calibrated.toml";
  const CliRun ok = run("calibrate --robot paper-4-motors --json --telemetry " + csv.string() +
                        " --write " + out.string());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const nlohmann::json j = nlohmann::json::parse(ok.out);
  ASSERT_EQ(j["modules"].size(), 4u);
  for (const char* key :
       {"angle_deg", "radius", "wheel_radius", "caster_offset", "steer_offset_deg"}) {
    EXPECT_TRUE(j["modules"][0].contains(key)) << key;
  }
  EXPECT_TRUE(j["residual"].contains("before") && j["residual"].contains("after"));
  const std::string written = slurp(out);
  EXPECT_NE(written.find("[[module]]"), std::string::npos);
  ASSERT_EQ(run("analyze --robot " + out.string()).exit_code, 0);
}

}  // namespace
}  // namespace omnicaster
