// Speed of a whole control step of a run (Google Benchmark): the reference, the controller, the
// Bullet step, the encoders, the odometry, and the assessment (the truss tensions, the
// elongation rates and the fault isolation), on the shipped figure-8, per controller, on paper-4's
// motors and on ideal joints (the ratio is the motors' cost: the rotors' armature in every solver
// row, the velocity loops).
// items_per_second = steps per second.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "app/files/demo_script.hpp"
#include "app/run/simulation.hpp"

namespace omnicaster {
namespace {

void run_figure_8(benchmark::State& state, ControllerMode mode,
                  const std::vector<std::string>& overrides = {}) {
  DemoScript script =
      load_demo_script(std::filesystem::path(OMNICASTER_ASSET_DIR) / "demos/figure8.toml");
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

}  // namespace
}  // namespace omnicaster
