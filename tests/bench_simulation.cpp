// Speed of a whole control step of a run (Google Benchmark): the reference, the controller, the
// Bullet step, the encoders, the odometry, and the assessment (the truss tensions, the
// elongation rates and the fault isolation), on the shipped figure-8, per controller, on
// paper-4-motors and on ideal joints (the ratio is the motors' cost: the rotors' armature in every
// solver row, the velocity loops and their feedforward).
// items_per_second = steps per second.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "app/files/demo_script.hpp"
#include "app/run/simulation.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/planning/reference_pipeline.hpp"

namespace omnicaster {
namespace {

void run_figure_8(benchmark::State& state, ControllerMode mode,
                  const std::vector<std::string>& overrides = {}) {
  DemoScript script = load_demo_script(
      std::filesystem::path(OMNICASTER_ASSET_DIR) / "demos/figure8.toml", "paper-4-motors");
  script.controller = mode;
  Simulation sim(script, overrides);
  sim.run_open_ended();
  for (auto _ : state) sim.step();
  state.SetItemsProcessed(state.iterations());
}

void BM_SimulationStepKinematic(benchmark::State& state) {
  run_figure_8(state, ControllerMode::kinematic);
}
BENCHMARK(BM_SimulationStepKinematic)->Iterations(20000);  // the figure-8 is 20 s at 1 kHz

void BM_SimulationStepOperationalSpace(benchmark::State& state) {
  run_figure_8(state, ControllerMode::operational_space);
}
BENCHMARK(BM_SimulationStepOperationalSpace)->Iterations(20000);

void BM_SimulationStepKinematicIdealJoints(benchmark::State& state) {
  run_figure_8(state, ControllerMode::kinematic, {"motors.enabled=false"});
}
BENCHMARK(BM_SimulationStepKinematicIdealJoints)->Iterations(20000);

// the reference pipeline alone, one step of it, on paper-4-motors rolling at 0.5 m/s: in cruise
// (nothing binds), asked to reverse (the swing ahead of the request), and while the casters swing
// (the wheels 2.5 rad off trailing: the step refused and bisected)
void reference_step(benchmark::State& state, double heading_offset, const Twist& asked) {
  const RobotParams p = Simulation(load_demo_script(std::filesystem::path(OMNICASTER_ASSET_DIR) /
                                                        "demos/figure8.toml",
                                                    "paper-4-motors"),
                                   {})
                            .params();
  ModuleVector steer(4);
  for (int i = 0; i < 4; ++i)
    steer[i] = heading_offset - p.geometry.beta[static_cast<std::size_t>(i)];
  const JointVector rates = inverse_kinematics(p, steer, Twist(0.5, 0.0, 0.0));
  const ModuleVector grip = ModuleVector::Constant(4, 0.9 * 500.0);
  MotionRequest request;
  request.twist = asked;
  for (auto _ : state) {
    ReferenceState s;
    s.reference.twist = Twist(0.5, 0.0, 0.0);
    benchmark::DoNotOptimize(advance_reference(
        p, ControllerMode::kinematic, {steer, rates, grip, nullptr, nullptr}, request, 1e-3, s));
  }
}
void BM_ReferenceStepCruise(benchmark::State& state) {
  reference_step(state, 0.0, Twist(0.5, 0.0, 0.0));
}
BENCHMARK(BM_ReferenceStepCruise)->Unit(benchmark::kMicrosecond);
void BM_ReferenceStepReversal(benchmark::State& state) {
  reference_step(state, 0.0, Twist(-0.5, 0.1, 0.0));
}
BENCHMARK(BM_ReferenceStepReversal)->Unit(benchmark::kMicrosecond);
void BM_ReferenceStepSwing(benchmark::State& state) {
  reference_step(state, 2.5, Twist(-0.5, 0.1, 0.0));
}
BENCHMARK(BM_ReferenceStepSwing)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace omnicaster
