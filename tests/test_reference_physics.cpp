// The reference pipeline and the servos' feedforward on the Bullet vehicle (README.md, Feasible
// motion): the swerve of an asymmetric cart with no spike where its casters swing round, a
// request beyond the capacity met at the capacity's closed form, and a trajectory tracked in
// operational space and read the same from a CSV file as from [[sample]] tables. Expected values
// come from the robot file's numbers (its limits, its motors, μ g), not from the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "app/files/demo_script.hpp"
#include "app/run/run_statistics.hpp"
#include "app/run/simulation.hpp"
#include "core/analyses/capacity.hpp"
#include "tests/support/swerve_base.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

struct Played {
  RunStatistics stats;
  double max_reference_acceleration = 0;  // |d(vx, vy)/dt| of the reference [m/s²]
  double max_over_capacity = 0;  // the reference's acceleration over the achievable set's extent
  double max_steer_rate = 0;     // the wheels' as measured [rad/s]
  std::string hash;
  ControlStep last;
};

// Plays `script` with `overrides`, checking each step's reference against the capacity at the
// state it was made from (the previous step's: its steer angles, joint speeds and grip).
Played play(const DemoScript& script, const std::vector<std::string>& overrides) {
  Simulation sim(script, overrides);
  Played out;
  ControlStep before = sim.last();
  while (!sim.done()) {
    sim.step();
    const ControlStep& s = sim.last();
    out.stats.add(s, sim.params().geometry.count, sim.dt());
    const TwistRate a = s.reference.acceleration;
    out.max_reference_acceleration = std::max(out.max_reference_acceleration, a.head<2>().norm());
    out.max_steer_rate = std::max(out.max_steer_rate, s.state.steer_rate.cwiseAbs().maxCoeff());
    if (a.norm() > 1e-9) {
      const ModuleVector grip =
          before.state.contact_friction.cwiseProduct(before.state.normal_force);
      const auto problem =
          capacity_problem(sim.params(), before.reading.steer,
                           capacity_limits_at(sim.params(), before.reading.rates, grip));
      if (problem) {
        const double extent = acceleration_extent(*problem, ForceSet::achievable, a.normalized());
        out.max_over_capacity = std::max(out.max_over_capacity, a.norm() / extent);
      }
    }
    before = s;
  }
  EXPECT_FALSE(sim.divergence()) << sim.divergence()->what;
  out.hash = state_hash(sim.vehicle().state_vector());
  out.last = sim.last();
  return out;
}

DemoScript swerve(ControllerMode mode) {
  DemoScript script = parse_demo_script(testing::kSwerveScript, "swerve.toml",
                                        fs::path(OMNICASTER_ASSET_DIR) / "demos");
  script.controller = mode;
  return script;
}

std::vector<std::string> cart(const std::vector<std::string>& extra) {
  std::vector<std::string> out = testing::kSwerveCart;
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}

std::string law(const char* name) {
  return std::string("controller.torque_distribution=") + name;
}

// ---- 1. no spike where the casters swing round

void expect_no_spike(const Played& r) {
  EXPECT_LE(r.max_reference_acceleration, testing::kSwerveCartAcceleration * (1 + 1e-9));
  EXPECT_LE(r.max_over_capacity, 1.0);
  EXPECT_LE(r.max_steer_rate, testing::kSwerveCartSteerRate);
  EXPECT_LT(r.stats.max_grip_use, 0.7);
  // the swing bound held the reference back on the reversal, and said so
  EXPECT_GT(r.stats.limit_seconds[static_cast<std::size_t>(ReferenceLimit::steer_rate)], 0.1);
}

TEST(ReferencePhysics, TheSwerveHasNoSpikeInEitherModeWithEitherLaw) {
  for (const ControllerMode mode : {ControllerMode::kinematic, ControllerMode::operational_space}) {
    SCOPED_TRACE(std::string(kControllerModes.name(mode)));
    const Played zero = play(swerve(mode), cart({law("zero_internal")}));
    const Played grip = play(swerve(mode), cart({law("grip_balanced")}));
    expect_no_spike(zero);
    expect_no_spike(grip);
    if (mode == ControllerMode::kinematic) {
      EXPECT_LT(zero.stats.max_internal_force, 100.0);
    }
    EXPECT_LE(grip.stats.max_grip_use, 0.8 * zero.stats.max_grip_use);
    const std::string name(kControllerModes.name(mode));
    RecordProperty(
        name,
        "max grip use zero_internal " + std::to_string(zero.stats.max_grip_use) +
            ", grip_balanced " + std::to_string(grip.stats.max_grip_use) + "; internal force max " +
            std::to_string(zero.stats.max_internal_force) + " N; steer rate max " +
            std::to_string(zero.max_steer_rate) + " rad/s; held back by the swing " +
            std::to_string(
                zero.stats.limit_seconds[static_cast<std::size_t>(ReferenceLimit::steer_rate)]) +
            " s");
  }
}

TEST(ReferencePhysics, TheSwerveOnIdealJointsHasNoSpikeInOperationalSpace) {
  const Played zero = play(swerve(ControllerMode::operational_space),
                           cart({"motors.enabled=false", law("zero_internal")}));
  const Played grip = play(swerve(ControllerMode::operational_space),
                           cart({"motors.enabled=false", law("grip_balanced")}));
  expect_no_spike(zero);
  expect_no_spike(grip);
  EXPECT_LE(grip.stats.max_grip_use, 0.8 * zero.stats.max_grip_use);
  RecordProperty("max_grip_use", std::to_string(zero.stats.max_grip_use) + " zero_internal, " +
                                     std::to_string(grip.stats.max_grip_use) + " grip_balanced");
}

// ---- 2. beyond the capacity: at the capacity, no slide, the limit named

// Creeping forward and a little to the left (so that the wheel that starts leading swings round
// too), then asked for 1 m/s along +x at 5 m/s²: the acceleration over 0.3 s of the push, the
// least-squares slope of vx.
struct Push {
  double acceleration;
  RunStatistics stats;
};
Push push(ControllerMode mode, const std::string& world,
          const std::vector<std::string>& overrides) {
  DemoScript script = parse_demo_script(
      "robot = \"paper-4-motors\"\nduration = 2.6\n[[event]]\nt = 0.0\ntwist = [0.1, 0.01, 0.0]\n"
      "[[event]]\nt = 2.0\ntwist = [1.0, 0.0, 0.0]\n",
      "push.toml", fs::path(OMNICASTER_ASSET_DIR) / "demos");
  if (!world.empty()) use_world(script, world);
  script.controller = mode;
  script.world.world.ground.rolling_resistance = 0.0;
  std::vector<std::string> all = {"limits.linear_acceleration=5",
                                  "controller.rolling_resistance=0"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  Simulation sim(script, all);
  Push out{};
  double st = 0, sv = 0, stt = 0, stv = 0, n = 0;
  while (!sim.done()) {
    sim.step();
    const ControlStep& s = sim.last();
    out.stats.add(s, 4, sim.dt());
    if (s.t > 2.1 && s.t <= 2.4) {
      st += s.t, sv += s.state.twist.x(), stt += s.t * s.t, stv += s.t * s.state.twist.x(), ++n;
    }
  }
  EXPECT_FALSE(sim.divergence());
  out.acceleration = (n * stv - st * sv) / (n * stt - st * st);
  return out;
}

TEST(ReferencePhysics, ARequestBeyondTheMotorsIsMetAtTheirCapacity) {
  // drives of 0.15 N m peak on paper-4-motors' 30:1 gears (η 0.75): from the robot file,
  // a = N G η τ_peak / r over m + N (I_spin + G² J) / r², about 1.14 m/s², below 2
  const double n = 4, gear = 30, efficiency = 0.75, peak = 0.15, r = 0.05;
  const double mass = 4 * 50.0 + 4 * 1.02, spin = 1.0 * r * r / 2, rotor = gear * gear * 2.1e-5;
  const double expected = n * gear * efficiency * peak / r / (mass + n * (spin + rotor) / (r * r));
  ASSERT_LT(expected, 2.0);
  for (const ControllerMode mode : {ControllerMode::kinematic, ControllerMode::operational_space}) {
    SCOPED_TRACE(std::string(kControllerModes.name(mode)));
    const Push p =
        push(mode, "", {"motors.drive.peak_torque=0.15", "motors.drive.continuous_torque=0.15"});
    EXPECT_NEAR(p.acceleration / expected, 1.0, 0.10);
    EXPECT_LT(p.stats.max_grip_use, 1.0);
    EXPECT_EQ(p.stats.binding_limit(), ReferenceLimit::torque);
    RecordProperty(
        std::string(kControllerModes.name(mode)),
        std::to_string(p.acceleration) + " m/s² (closed form " + std::to_string(expected) + ")");
  }
}

TEST(ReferencePhysics, ARequestBeyondTheGripIsMetAtTheGripsCapacity) {
  // the polished floor, μ = 0.2, the casters trailing along +x: the capacity's grip extent is
  // μ Σ N_i = μ m g (the loads as measured, forks and struts included), and the acceleration it
  // gives through Λ_aug along x, m + N (I_spin + G² J) / r² with massless wheels
  // (core/README.md, Capacity), about 1.69 m/s², below 2; the operational-space grip-balanced
  // law, which saturates to the achievable set, reaches it
  const double n = 4, r = 0.05, mu = 0.2, g = 9.81;
  const double model_mass = 4 * 51.0, weighed = 4 * 50.0 + 4 * 1.02;
  const double spin = 1.0 * r * r / 2, rotor = 30.0 * 30.0 * 2.1e-5;
  const double expected = mu * weighed * g / (model_mass + n * (spin + rotor) / (r * r));
  ASSERT_LT(expected, 2.0);
  const Push p = push(ControllerMode::operational_space, "polished", {law("grip_balanced")});
  EXPECT_NEAR(p.acceleration / expected, 1.0, 0.10);
  EXPECT_LT(p.stats.max_grip_use, 1.0);
  EXPECT_EQ(p.stats.binding_limit(), ReferenceLimit::grip);
  RecordProperty("acceleration", std::to_string(p.acceleration) + " m/s² (the capacity " +
                                     std::to_string(expected) + ", μ g " + std::to_string(mu * g) +
                                     ")");
}

// ---- 5. a trajectory tracked in operational space, from a CSV file or [[sample]] tables

// A figure-8 of 2 m × 1 m in 20 s from rest to rest (a quintic time warp), its heading swinging
// ±20°: poses every 0.2 s.
std::vector<std::array<double, 4>> figure_8_poses() {
  std::vector<std::array<double, 4>> out;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.2 * k, u = t / 20.0;
    const double phase = 2 * kPi * u * u * u * (10 - 15 * u + 6 * u * u);
    out.push_back({t, std::sin(phase), 0.5 * std::sin(2 * phase), 20 * std::sin(phase)});
  }
  return out;
}

TEST(ReferencePhysics, ATrajectoryIsTrackedAndReadAlikeFromCsvAndTables) {
  const fs::path dir = fs::temp_directory_path() / "omnicaster_trajectory_test";
  fs::create_directories(dir);
  std::ofstream csv(dir / "figure8.csv");
  std::string tables;
  csv << "t,x,y,theta_deg\n";
  char line[200];
  for (const auto& [t, x, y, theta] : figure_8_poses()) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g\n", t, x, y, theta);
    csv << line;
    std::snprintf(line, sizeof line, "\n[[sample]]\nt = %.17g\npose = [%.17g, %.17g, %.17g]\n", t,
                  x, y, theta);
    tables += line;
  }
  csv.close();
  const std::string header =
      "robot = \"paper-4-motors\"\nduration = 21.0\ncontroller = \"operational_space\"\n";
  const DemoScript from_csv =
      parse_demo_script(header + "trajectory = \"figure8.csv\"\n", "csv.toml", dir);
  const DemoScript from_tables = parse_demo_script(header + tables, "tables.toml", dir);
  // stiff gains for close tracking: critically damped at 40 1/s (K_v dt = 0.04)
  const std::vector<std::string> gains = cart({"controller.kp=400", "controller.kv=40"});
  const Played a = play(from_csv, gains);
  const Played b = play(from_tables, gains);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_LT(a.stats.linear_rms(), 1e-3);
  const Pose2 end = a.last.state.pose;
  EXPECT_LT(end.head<2>().norm(), 2e-3);  // the figure ends where it began
  EXPECT_LT(a.stats.max_grip_use, 0.7);
  RecordProperty("twist_rms_mm_s", std::to_string(a.stats.linear_rms() * 1e3));
  RecordProperty("final_error_mm", std::to_string(end.head<2>().norm() * 1e3));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace omnicaster
