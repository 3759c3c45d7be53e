// Speed of `analyze --capacity` (Google Benchmark): paper-4 with its motors, at rest, the wheels
// radial and all along 30°: the sets along 36 directions and yaw, their worst directions, and the
// steepest slope along 36 headings (core/analyses/capacity.hpp). The budget is 2 ms for N
// = 4.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "app/files/robot_file.hpp"
#include "core/analyses/capacity.hpp"
#include "core/analyses/capacity_sweeps.hpp"
#include "core/kinematics/platform_kinematics.hpp"

namespace omnicaster {
namespace {

RobotParams paper_4() {
  return load_robot_file(std::filesystem::path(OMNICASTER_ASSET_DIR) / "robots/paper-4.toml", {});
}

void capacity_report_at(benchmark::State& state, const ModuleVector& steer, bool slopes) {
  const RobotParams p = paper_4();
  const ModuleVector friction = ModuleVector::Constant(p.geometry.count, 0.9);
  const std::vector<double> directions = every_ten_degrees();
  const std::vector<double> headings = slopes ? directions : std::vector<double>{};
  for (auto _ : state) {
    auto r = capacity_report(p, steer, Twist::Zero(), friction, directions, headings);
    benchmark::DoNotOptimize(r);
  }
}

void BM_CapacityReportRadial(benchmark::State& state) {
  capacity_report_at(state, ModuleVector::Zero(4), true);
}
BENCHMARK(BM_CapacityReportRadial)->Unit(benchmark::kMillisecond);

void BM_CapacityReportParallel(benchmark::State& state) {
  capacity_report_at(state, parallel_steer(paper_4(), 30.0 * std::numbers::pi / 180.0), true);
}
BENCHMARK(BM_CapacityReportParallel)->Unit(benchmark::kMillisecond);

// the sets alone, without the slopes
void BM_CapacitySetsParallel(benchmark::State& state) {
  capacity_report_at(state, parallel_steer(paper_4(), 30.0 * std::numbers::pi / 180.0), false);
}
BENCHMARK(BM_CapacitySetsParallel)->Unit(benchmark::kMillisecond);

// one point of `sweep polar --metric capacity`: the three isotropic accelerations at one heading
void BM_IsotropicAccelerationParallel(benchmark::State& state) {
  const RobotParams p = paper_4();
  const ModuleVector steer = parallel_steer(p, 30.0 * std::numbers::pi / 180.0);
  for (auto _ : state) {
    for (const ForceSet set : {ForceSet::actuators, ForceSet::grip, ForceSet::achievable}) {
      benchmark::DoNotOptimize(isotropic_acceleration(p, steer, 0.9, set));
    }
  }
}
BENCHMARK(BM_IsotropicAccelerationParallel)->Unit(benchmark::kMillisecond);

// what a control step pays for the capacity at its state: the problem at the joint speeds of a
// 0.5 m/s twist with the static grip, and the achievable acceleration's extent along one direction
void BM_AchievableAccelerationOneDirection(benchmark::State& state) {
  const RobotParams p = paper_4();
  const ModuleVector steer = parallel_steer(p, 30.0 * std::numbers::pi / 180.0);
  const ModuleVector grip = ModuleVector::Constant(4, 0.9 * 500.0);
  const Twist twist(0.5, 0.1, 0.2);
  for (auto _ : state) {
    const auto problem = capacity_problem(p, steer, capacity_limits(p, steer, twist, grip));
    benchmark::DoNotOptimize(
        acceleration_extent(*problem, ForceSet::achievable, TwistRate(0.8, 0.6, 0.0)));
  }
}
BENCHMARK(BM_AchievableAccelerationOneDirection)->Unit(benchmark::kMicrosecond);

void BM_CapacityProblemOnly(benchmark::State& state) {
  const RobotParams p = paper_4();
  const ModuleVector steer = parallel_steer(p, 30.0 * std::numbers::pi / 180.0);
  const ModuleVector grip = ModuleVector::Constant(4, 0.9 * 500.0);
  const Twist twist(0.5, 0.1, 0.2);
  for (auto _ : state) {
    benchmark::DoNotOptimize(capacity_problem(p, steer, capacity_limits(p, steer, twist, grip)));
  }
}
BENCHMARK(BM_CapacityProblemOnly)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace omnicaster
