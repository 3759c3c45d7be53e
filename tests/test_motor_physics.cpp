// The base on real motors (README.md, Motors) against closed forms worked out here from the robot
// file's numbers: the top speed r ω₀ / G, the acceleration under the current limit with the rotors'
// inertia reflected through the wheels, the kinetic energy with the rotors, and the velocity
// loop's bandwidth on its own step response, on the ground and in the air, at every physics rate.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include "app/files/demo_script.hpp"
#include "app/files/robot_file.hpp"
#include "app/run/run_statistics.hpp"
#include "app/run/simulation.hpp"
#include "core/control/controllers.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "sim/vehicle.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

RobotParams robot(const std::vector<std::string>& overrides = {}) {
  return load_robot_file(fs::path(OMNICASTER_ASSET_DIR) / "robots/paper-4-motors.toml", overrides);
}

// paper-4-motors.toml's drive motor, written out
struct DriveMotor {
  double gear = 30.0, stall = 3.0, peak = 1.0, no_load = 9500.0 * 2 * kPi / 60, rotor = 2.1e-5,
         efficiency = 0.75, bandwidth = 8.0;
};
constexpr double kWheelRadius = 0.05, kWheelSpin = 1.0 * 0.05 * 0.05 / 2;
// the whole vehicle: four module shares, four wheels with their forks and struts (1% of m1 each)
constexpr double kVehicleMass = 4 * 50.0 + 4 * 1.02;

// Plays `text` (events after a header) on paper-4 with `overrides`, on a floor without rolling
// resistance, handing every step to `each`.
RunStatistics play(const std::string& events, ControllerMode mode,
                   const std::vector<std::string>& overrides,
                   const std::function<void(const ControlStep&)>& each = {}) {
  DemoScript script = parse_demo_script("robot = \"paper-4-motors\"\n" + events, "motors.toml",
                                        fs::path(OMNICASTER_ASSET_DIR) / "demos");
  script.controller = mode;
  script.world.world.ground.rolling_resistance = 0.0;
  Simulation sim(script, overrides);
  RunStatistics stats;
  while (!sim.done()) {
    sim.step();
    stats.add(sim.last(), 4, sim.dt());
    if (each) each(sim.last());
  }
  EXPECT_FALSE(sim.divergence()) << sim.divergence()->what;
  return stats;
}

// every caster trailing along +x: a start at 0.3 m/s lines them up (the rear one, leading at
// first, swings round within a second), a stop, then the real request
std::string lined_up_then(const std::string& twist, double duration) {
  return "duration = " + std::to_string(2.5 + duration) +
         "\n[[event]]\nt = 0.0\ntwist = [0.3, 0.0, 0.0]\n[[event]]\nt = 2.0\ntwist = [0.0, 0.0, "
         "0.0]\n[[event]]\nt = 2.5\ntwist = " +
         twist + "\n";
}

// 1. driven straight at a request beyond its reach, the base settles at r ω₀ / G
TEST(Motors, TopSpeedIsTheNoLoadSpeedThroughTheGear) {
  const DriveMotor m;
  const double top = kWheelRadius * m.no_load / m.gear;  // 1.658 m/s
  double settled = 0, peak = 0;
  int samples = 0;
  play(lined_up_then("[3.0, 0.0, 0.0]", 6.0), ControllerMode::kinematic,
       {"limits.linear_speed=4", "limits.drive_rate=100", "controller.rolling_resistance=0"},
       [&](const ControlStep& s) {
         peak = std::max(peak, s.state.twist[0]);
         if (s.t > 6.5) {
           settled += s.state.twist[0];
           ++samples;
         }
       });
  settled /= samples;
  EXPECT_NEAR(settled / top, 1.0, 0.03);
  EXPECT_LT(peak, 1.01 * top);
  RecordProperty("top_speed_m_s",
                 std::to_string(settled) + " (r w0/G " + std::to_string(top) + ")");
  RecordProperty("peak_speed_m_s", std::to_string(peak));
}

// 2. from rest under the current limit (operational space, far below the stall line):
//    a = N G η τ_peak / r over m + N (I_spin + G² J) / r²; with heavier rotors too
TEST(Motors, AccelerationUnderTheCurrentLimitCarriesTheReflectedRotors) {
  for (const double rotor : {2.1e-5, 6e-5}) {
    DriveMotor m;
    m.peak = 0.5;  // 225 N at each contact: well inside the grip (0.9 × ~500 N)
    m.rotor = rotor;
    const double force = 4 * m.gear * m.efficiency * m.peak / kWheelRadius;
    const double effective =
        kVehicleMass + 4 * (kWheelSpin + m.gear * m.gear * m.rotor) / (kWheelRadius * kWheelRadius);
    const double expected = force / effective;
    std::vector<std::pair<double, double>> speed;  // (t, vx) in the first 0.2 s
    play(lined_up_then("[3.0, 0.0, 0.0]", 0.4), ControllerMode::operational_space,
         {"motors.drive.peak_torque=0.5", "motors.drive.rotor_inertia=" + std::to_string(rotor),
          "limits.linear_speed=4", "limits.drive_rate=100", "limits.drive_torque=100",
          "limits.linear_acceleration=50", "controller.rolling_resistance=0"},
         [&](const ControlStep& s) {
           if (s.t > 2.55 && s.t <= 2.75) speed.emplace_back(s.t, s.state.twist[0]);
         });
    // least-squares slope of the speed over the window
    double st = 0, sv = 0, stt = 0, stv = 0;
    for (const auto& [t, v] : speed) st += t, sv += v, stt += t * t, stv += t * v;
    const double n = static_cast<double>(speed.size());
    const double measured = (n * stv - st * sv) / (n * stt - st * st);
    EXPECT_NEAR(measured / expected, 1.0, 0.05) << "rotor " << rotor;
    EXPECT_LT(speed.back().second, 1.2);  // still below the knee, 1.38 m/s
    RecordProperty("acceleration_rotor_" + std::to_string(rotor),
                   std::to_string(measured) + " (closed form " + std::to_string(expected) + ")");
  }
}

// 3. the rotors' energy: Bullet's bodies plus ½ G² J q̇² against ½ ẋᵀ Λ_aug ẋ at random states,
//    with rotors that raise the effective mass by 42%; and along a run, the planar part
TEST(Motors, KineticEnergyWithHeavyRotorsIsTheTaskSpaceInertias) {
  const RobotParams p = robot({"motors.drive.rotor_inertia=6e-5"});
  const double x_drive = 30.0 * 30.0 * 6e-5;
  ASSERT_GT(4 * x_drive / (kWheelRadius * kWheelRadius), 0.3 * kVehicleMass);
  Vehicle v(p);
  std::mt19937 rng(19);
  std::uniform_real_distribution<> angle(-kPi, kPi), speed(-0.8, 0.8), yaw(-1.5, 1.5);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    ModuleVector steer(4);
    for (int i = 0; i < 4; ++i) steer[i] = angle(rng);
    const Twist twist(speed(rng), speed(rng), yaw(rng));
    v.set_motion(Pose2::Zero(), steer, twist, kinematic_joint_rates(p, steer, twist));
    const double model = kinetic_energy(task_space_inertia(p, steer), twist);
    worst = std::max(worst, std::abs(v.kinetic_energy() / model - 1));
    EXPECT_NEAR(v.kinetic_energy(), model, 0.01 * model) << "state " << k;
  }
  RecordProperty("worst_relative_error_random_states", std::to_string(worst));
  // the figure-8 on those rotors: the armature is in the dynamics, not only in the bookkeeping
  DemoScript script =
      load_demo_script(fs::path(OMNICASTER_ASSET_DIR) / "demos/figure8.toml", "paper-4-motors");
  Simulation sim(script, {"motors.drive.rotor_inertia=6e-5"});
  RunStatistics stats;
  while (!sim.done()) {
    sim.step();
    stats.add(sim.last(), 4, sim.dt());
  }
  ASSERT_FALSE(sim.divergence());
  EXPECT_LT(stats.max_energy_error, 0.02);
  RecordProperty("worst_relative_error_figure8", std::to_string(stats.max_energy_error));
}

// ---- 4. the velocity loop

// The −3 dB bandwidth [Hz] of a step response from 0 to 1 sampled every dt (the impulse
// response's spectrum from the step's differences).
double bandwidth_of_step(const std::vector<double>& step, double dt) {
  const auto gain = [&](double f) {
    std::complex<double> h = 0.0;
    double previous = 0.0;
    for (std::size_t k = 0; k < step.size(); ++k) {
      h += (step[k] - previous) * std::polar(1.0, -2.0 * kPi * f * dt * double(k));
      previous = step[k];
    }
    return std::abs(h);
  };
  double lo = 0.0, hi = 0.1;
  while (gain(hi) > std::sqrt(0.5) && hi < 1e4) lo = hi, hi *= 1.2;
  for (int k = 0; k < 50; ++k) {
    const double mid = 0.5 * (lo + hi);
    (gain(mid) > std::sqrt(0.5) ? lo : hi) = mid;
  }
  return lo;
}

// Every drive stepped to `rate` from rest with the casters trailing along x (on the ground, the
// base moves with them) or with the base lifted 3 m (in the air, each wheel spins alone); wheel 0's
// rate over `seconds`, as a fraction of the step.
std::vector<double> drive_step(double dt, bool in_the_air, double rate, double seconds,
                               const StepOptions& options = {}) {
  const RobotParams p = robot();
  Vehicle v(p, World{}, Pose2::Zero(), dt, {}, options);
  ModuleVector steer(4);
  for (int i = 0; i < 4; ++i) steer[i] = -p.geometry.beta[static_cast<std::size_t>(i)];
  v.set_motion(Pose2::Zero(), steer, Twist::Zero(), JointVector::Zero(8), in_the_air ? 3.0 : 0.0);
  JointVector command = JointVector::Zero(8);
  for (int i = 0; i < 4; ++i) command[drive_index(i)] = rate;
  v.command_joint_rates(command);
  std::vector<double> out;
  for (int k = 0; k < std::lround(seconds / dt); ++k) {
    v.step();
    const VehicleState s = v.state();
    EXPECT_TRUE(std::isfinite(s.drive_rate[0]));
    if (s.time > 0.02) {
      EXPECT_EQ(s.in_contact[0], !in_the_air) << "t " << s.time;
    }
    out.push_back(s.drive_rate[0] / rate);
  }
  return out;
}

TEST(Motors, TheVelocityLoopHasItsStatedBandwidthOnTheGroundAndInTheAir) {
  const DriveMotor m;
  for (const bool air : {false, true}) {
    const double dt = 1e-3;
    const std::vector<double> step = drive_step(dt, air, 4.0, 0.7);
    const double measured = bandwidth_of_step(step, dt);
    EXPECT_NEAR(measured / m.bandwidth, 1.0, 0.2) << (air ? "in the air" : "on the ground");
    EXPECT_NEAR(step.back(), 1.0, 0.05);
    RecordProperty(std::string("bandwidth_hz_") + (air ? "air" : "ground"),
                   std::to_string(measured));
  }
}

TEST(Motors, TheVelocityLoopIsStableAtEveryPhysicsRate) {
  for (const double rate : {100.0, 1000.0, 10000.0}) {
    for (const bool air : {false, true}) {
      SCOPED_TRACE(std::to_string(rate) + " Hz" + (air ? ", in the air" : ""));
      // a step to past the top speed: the stall line binds as well
      const std::vector<double> step = drive_step(1.0 / rate, air, 40.0, air ? 0.6 : 1.5);
      double worst = 0;
      for (const double v : step) worst = std::max(worst, std::abs(v));
      EXPECT_LT(worst, 1.0);  // 40 rad/s is beyond ω₀/G = 33.2: never reached, never passed
      // settled: the last tenth of the run moves less than 1% of the step
      const std::size_t tail = step.size() / 10;
      EXPECT_LT(std::abs(step.back() - step[step.size() - tail]), 0.01);
    }
  }
}

// The loops as explicit torques (the default) against the same loops as soft solver rows: the
// same step response to 4% of the step, on the ground (where the base's coupling makes the inertia
// the model's only on average) and in the air (whose first steps still take the ground's gains,
// from the contact before the lift, where a row and a torque differ most); one row a
// step per loop fewer where the step allows it (1 kHz), the rows kept where it does not (100 Hz,
// where the ground's gain would overshoot a joint that just left the floor).
TEST(Motors, TheVelocityLoopsAreTorquesWhereTheStepAllowsTheRowsElsewhere) {
  for (const bool air : {false, true}) {
    SCOPED_TRACE(air ? "in the air" : "on the ground");
    const std::vector<double> torques = drive_step(1e-3, air, 4.0, 0.3);
    const std::vector<double> rows = drive_step(1e-3, air, 4.0, 0.3, {.explicit_servos = false});
    double worst = 0;
    for (std::size_t k = 0; k < rows.size(); ++k)
      worst = std::max(worst, std::abs(torques[k] - rows[k]));
    EXPECT_LT(worst, 0.04);
    EXPECT_GT(torques[torques.size() / 2], 0.5);  // both really moved
  }
  const auto joint_rows_per_step = [](double dt, const StepOptions& options) {
    Vehicle v(robot(), World{}, Pose2::Zero(), dt, {}, options);
    JointVector command = JointVector::Zero(8);
    command[drive_index(0)] = 2.0;
    v.command_joint_rates(command);
    const SolverStatistics before = v.solver_statistics();
    for (int k = 0; k < 50; ++k) v.step();
    const SolverStatistics after = v.solver_statistics();
    return static_cast<double>(after.joint_rows - before.joint_rows) /
           static_cast<double>(after.steps - before.steps);
  };
  EXPECT_EQ(joint_rows_per_step(1e-3, {}), 4.0);  // the springs' rows only
  EXPECT_EQ(joint_rows_per_step(1e-3, {.explicit_servos = false}), 12.0);
  EXPECT_EQ(joint_rows_per_step(1e-2, {}), 12.0);  // the loops' rows are back
}

// ---- 5. the swerve: the wheels do not fight

// An asymmetric base of 264 kg (β 0/100/160/250°, a 60 kg chassis on paper-4's module shares, its
// centre of mass 0.2 m up) on 20:1 drives and 30:1 steers with 5 Hz velocity loops, swerving
// sideways at 0.8 m/s for 2 s, back for 2 s, then stopping, on the dry floor, default limits.
const std::vector<std::string> kSwerveBase = {"geometry.angles_deg=[0, 100, 160, 250]",
                                              "mass.chassis=60",
                                              "mass.com_height=0.2",
                                              "motors.drive.gear_ratio=20",
                                              "motors.drive.rotor_inertia=9e-6",
                                              "motors.steer.gear_ratio=30",
                                              "motors.steer.no_load_speed=5000",
                                              "motors.drive.velocity_bandwidth=5",
                                              "motors.steer.velocity_bandwidth=5"};
const std::string kSwerve =
    "duration = 6.0\n[[event]]\nt = 0.0\ntwist = [0.0, 0.8, 0.0]\n[[event]]\nt = 2.0\n"
    "twist = [0.0, -0.8, 0.0]\n[[event]]\nt = 4.0\ntwist = [0.0, 0.0, 0.0]\n";

RunStatistics swerve(ControllerMode mode, const std::vector<std::string>& extra) {
  std::vector<std::string> overrides = kSwerveBase;
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  DemoScript script = parse_demo_script("robot = \"paper-4-motors\"\n" + kSwerve, "swerve.toml",
                                        fs::path(OMNICASTER_ASSET_DIR) / "demos");
  script.controller = mode;
  Simulation sim(script, overrides);
  RunStatistics stats;
  while (!sim.done()) {
    sim.step();
    stats.add(sim.last(), 4, sim.dt());
  }
  EXPECT_FALSE(sim.divergence()) << sim.divergence()->what;
  return stats;
}

TEST(Motors, TheSwerveOnADryFloorHasNoFight) {
  const RunStatistics kinematic = swerve(ControllerMode::kinematic, {});
  EXPECT_LT(kinematic.max_internal_force, 100.0);
  EXPECT_LT(kinematic.max_grip_use, 0.7);
  // the same base on ideal joints, for the record
  const RunStatistics ideal = swerve(ControllerMode::kinematic, {"motors.enabled=false"});
  RecordProperty("kinematic_internal_force_max_N",
                 std::to_string(kinematic.max_internal_force) + " (ideal joints " +
                     std::to_string(ideal.max_internal_force) + ")");
  RecordProperty("kinematic_max_grip_use", std::to_string(kinematic.max_grip_use) +
                                               " (ideal joints " +
                                               std::to_string(ideal.max_grip_use) + ")");
  RecordProperty("kinematic_twist_rms_mm_s", std::to_string(kinematic.linear_rms() * 1e3));
  double zero_internal = 0, grip_balanced = 0;
  for (const char* law : {"zero_internal", "min_torque", "grip_balanced"}) {
    const RunStatistics osc = swerve(ControllerMode::operational_space,
                                     {std::string("controller.torque_distribution=") + law});
    if (std::string(law) == "zero_internal") zero_internal = osc.max_grip_use;
    if (std::string(law) == "grip_balanced") grip_balanced = osc.max_grip_use;
    RecordProperty(std::string("osc_") + law,
                   "internal force max " + std::to_string(osc.max_internal_force) +
                       " N, max grip use " + std::to_string(osc.max_grip_use) + ", twist RMS " +
                       std::to_string(osc.linear_rms() * 1e3) + " mm/s");
  }
  // Every law's peak is at 2.86 s, where the reference cuts the twist as a caster's steer rate
  // meets its limit and the demand goes beyond what the base can do for some 30 ms; there
  // grip_balanced saturates to 95% of its capacity (core/analyses/capacity.hpp), the margin that
  // lets it keep its balance (saturating to the capacity itself peaks at 0.766).
  EXPECT_LE(grip_balanced, 0.8 * zero_internal);
}

}  // namespace
}  // namespace omnicaster
