// The figure-8 on both engines, side by side (README.md, Export): the shipped figure8.toml at
// 1 kHz under the project's kinematic controller, on omnicaster's Bullet vehicle and on the
// exported MJCF in MuJoCo 2.2.2 (its default solver and contact settings, the file's, and the
// file's with stiffer velocity actuators). Both loops are the same: the reference, the controller
// (q̇ = J_aug⁻¹(φ) ẋ_cmd with pose feedback on odometry), the engine's step, the joints read back,
// the odometry. One iteration is the whole 20 s run; the settling before t = 0 is not timed.
// Counters: steps_per_second, real_time_factor, the twist RMS error against the reference
// (twist_rms_mm_s linear, twist_rms_mrad_s angular), and per step the solver's rows (the
// contacts', the joints' own) and its iterations. On ideal joints (paper-4, the script's) and on
// paper-4-motors.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>

#include "app/export/mjcf_export.hpp"
#include "app/files/demo_script.hpp"
#include "app/run/simulation.hpp"
#include "core/control/control_step.hpp"
#include "core/estimation/odometry.hpp"
#include "core/planning/reference_pipeline.hpp"
#include "sim/vehicle.hpp"
#include "tests/support/mujoco_run.hpp"

namespace omnicaster {
namespace {

using testing::MujocoRunResult;
using testing::MujocoSettings;

// The figure-8 on `robot`: paper-4 (the script's, ideal joints) or paper-4-motors.
DemoScript figure_8(const std::string& robot = "") {
  return load_demo_script(std::filesystem::path(OMNICASTER_ASSET_DIR) / "demos/figure8.toml",
                          robot);
}

RobotParams robot_of(const DemoScript& script) {
  return Simulation(script, {}).params();  // the script's robot with its `set`s at t = 0
}

// the loop of testing::run_script_in_mujoco, on the Bullet vehicle
MujocoRunResult run_in_bullet(const DemoScript& script, const RobotParams& params,
                              const StepOptions& options) {
  const double dt = 1.0 / script.physics_rate;
  Vehicle vehicle(params, script.world.world, Pose2::Zero(), dt, {}, options);  // settles 0.3 s
  const int n = params.geometry.count;
  MotionRequest request;
  ReferenceState reference;
  OdometryEstimate odometry;
  odometry.module_residual = ModuleVector::Zero(n);
  const long steps = std::lround(script.duration * script.physics_rate);
  std::size_t next_event = 0;
  double linear_sq = 0.0, angular_sq = 0.0;
  VehicleState s = vehicle.state();
  const double rest_load_error = testing::rest_load_error(params, s.steer, s.normal_force);
  const SolverStatistics before = vehicle.solver_statistics();
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    while (next_event < script.events.size() && script.events[next_event].t <= t + 0.5 * dt) {
      const ScriptEvent& e = script.events[next_event++];
      if (e.twist) {
        request = {MotionRequest::Kind::twist, *e.twist, e.frame == TwistFrame::world,
                   Pose2::Zero()};
      }
    }
    const JointVector rates = measured_joint_rates(s);
    advance_reference(params, ControllerMode::kinematic, {s.steer, rates, {}, nullptr, nullptr},
                      request, dt, reference);
    const ControlReading reading{s.steer, rates, odometry.pose, odometry.twist, 0.0, 0.0,
                                 {},      {},    nullptr};
    const auto command =
        control_step(params, ControllerMode::kinematic, reference.reference, reading);
    vehicle.command_joint_rates(command->rates, command->feedforward);
    vehicle.step();
    s = vehicle.state();
    odometry = update_odometry(params, odometry, s.steer, measured_joint_rates(s), dt);
    const Twist e = s.twist - reference.reference.twist;
    linear_sq += e.head<2>().squaredNorm();
    angular_sq += e[2] * e[2];
  }
  MujocoRunResult out;
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const SolverStatistics after = vehicle.solver_statistics();
  const double per_step = 1.0 / static_cast<double>(after.steps - before.steps);
  out.contact_rows = per_step * static_cast<double>(after.normal_rows - before.normal_rows +
                                                    after.friction_rows - before.friction_rows);
  out.other_rows = per_step * static_cast<double>(after.joint_rows - before.joint_rows);
  out.iterations = per_step * static_cast<double>(after.iterations - before.iterations);
  out.steps = steps;
  out.rest_load_error = rest_load_error;
  out.final_pose = s.pose;
  out.linear_rms = std::sqrt(linear_sq / static_cast<double>(steps));
  out.angular_rms = std::sqrt(angular_sq / static_cast<double>(steps));
  return out;
}

void report(benchmark::State& state, const MujocoRunResult& r, double sim_seconds,
            double wall_total) {
  const double iterations = static_cast<double>(state.iterations());
  state.counters["steps_per_second"] = static_cast<double>(r.steps) * iterations / wall_total;
  state.counters["real_time_factor"] = sim_seconds * iterations / wall_total;
  state.counters["twist_rms_mm_s"] = 1e3 * r.linear_rms;
  state.counters["twist_rms_mrad_s"] = 1e3 * r.angular_rms;
  state.counters["contact_rows"] = r.contact_rows;
  state.counters["joint_rows"] = r.other_rows;
  state.counters["iterations"] = r.iterations;
  state.counters["rest_load_error_pct"] = 100.0 * r.rest_load_error;
}

void run_bullet(benchmark::State& state, const std::string& robot,
                const StepOptions& options = {}) {
  const DemoScript script = figure_8(robot);
  const RobotParams params = robot_of(script);
  MujocoRunResult r;
  double wall = 0.0;
  for (auto _ : state) {
    r = run_in_bullet(script, params, options);
    state.SetIterationTime(r.wall_seconds);
    wall += r.wall_seconds;
  }
  report(state, r, script.duration, wall);
}

void BM_Figure8Bullet(benchmark::State& state) {
  run_bullet(state, "");
}
BENCHMARK(BM_Figure8Bullet)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

// with paper-4-motors' motors: the rotors' armature on every row, the velocity loops' rows
void BM_Figure8BulletMotorsRows(benchmark::State& state) {
  run_bullet(state, "paper-4-motors", {.explicit_servos = false});
}
BENCHMARK(BM_Figure8BulletMotorsRows)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_Figure8BulletMotors(benchmark::State& state) {
  run_bullet(state, "paper-4-motors");
}
BENCHMARK(BM_Figure8BulletMotors)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

void run_mujoco(benchmark::State& state, MujocoSettings settings, const std::string& robot = "",
                testing::MujocoServos servos = testing::MujocoServos::velocity_actuators) {
  const DemoScript script = figure_8(robot);
  const RobotParams params = robot_of(script);
  testing::Mujoco mj = testing::load_mujoco(mjcf_text(params, script.world.world));
  if (!mj.model) {
    state.SkipWithError(mj.error.c_str());
    return;
  }
  testing::apply_settings(mj, settings);
  MujocoRunResult r;
  double wall = 0.0;
  for (auto _ : state) {
    r = testing::run_script_in_mujoco(mj, script, params, servos);
    state.SetIterationTime(r.wall_seconds);
    wall += r.wall_seconds;
  }
  report(state, r, script.duration, wall);
}

void BM_Figure8MujocoDefaults(benchmark::State& state) {
  run_mujoco(state, MujocoSettings::mujoco_defaults);
}
BENCHMARK(BM_Figure8MujocoDefaults)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Figure8MujocoExported(benchmark::State& state) {
  run_mujoco(state, MujocoSettings::exported);
}
BENCHMARK(BM_Figure8MujocoExported)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

// the exported paper-4-motors: its rotors as the joints' armature; the velocity actuators' gains
// are the export's (the loaded inertia over two steps), not the project's PI loops
void BM_Figure8MujocoExportedMotors(benchmark::State& state) {
  run_mujoco(state, MujocoSettings::exported, "paper-4-motors");
}
BENCHMARK(BM_Figure8MujocoExportedMotors)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// the exported paper-4-motors driven by the project's PI loops (the Bullet vehicle's explicit
// loops: the same gains, bandwidths and feedforward) through its motor actuators
void BM_Figure8MujocoPiLoops(benchmark::State& state) {
  run_mujoco(state, MujocoSettings::pi_loops, "paper-4-motors", testing::MujocoServos::pi_loops);
}
BENCHMARK(BM_Figure8MujocoPiLoops)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Figure8MujocoStiffActuators(benchmark::State& state) {
  run_mujoco(state, MujocoSettings::stiff_actuators);
}
BENCHMARK(BM_Figure8MujocoStiffActuators)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace omnicaster

BENCHMARK_MAIN();
