// Speed of the physics (Google Benchmark): one 1 kHz control step of the Bullet vehicle with the
// resolved-rate controller in the loop, N casters, sprung (the default) and rigid (the first
// release's model). items_per_second = steps per second: 1000 of them are one simulated second.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/control/controllers.hpp"
#include "sim/vehicle.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

void drive_figure_8(benchmark::State& state, bool sprung) {
  RobotParams p = with_module_count(testing::paper_robot(), static_cast<int>(state.range(0)));
  p.suspension.enabled = sprung;
  Vehicle v(p);
  for (auto _ : state) {
    const double t = v.time();
    const Twist command(0.4 * std::cos(0.5 * t), 0.3 * std::sin(t), 0.0);  // a figure-8
    v.command_joint_rates(kinematic_joint_rates(p, v.state().steer, command));
    v.step();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_VehicleControlStep(benchmark::State& state) {
  drive_figure_8(state, true);
}
BENCHMARK(BM_VehicleControlStep)->Arg(3)->Arg(4)->Arg(8);

void BM_VehicleControlStepRigid(benchmark::State& state) {
  drive_figure_8(state, false);
}
BENCHMARK(BM_VehicleControlStepRigid)->Arg(4);

}  // namespace
}  // namespace omnicaster
