// Speed of the hot paths (Google Benchmark; run omnicaster_bench --benchmark_format=json).
#include <benchmark/benchmark.h>

#include <array>
#include <numbers>

#include "core/analyses/ellipses.hpp"
#include "core/analyses/sweeps.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/estimation/fault_isolation.hpp"
#include "core/kinematics/platform_kinematics.hpp"

namespace omnicaster {
namespace {

RobotParams bench_robot(int count) {
  RobotParams p;
  p.geometry.count = count;
  p.geometry.beta = polar_symmetric_angles(count, 0.0);
  return p;  // the struct defaults are the paper's base
}

void BM_InverseKinematics(benchmark::State& state) {
  const RobotParams p = bench_robot(static_cast<int>(state.range(0)));
  const ModuleVector steer = parallel_steer(p, 0.3);
  Twist twist(0.3, 0.1, 0.2);
  for (auto _ : state) {
    benchmark::DoNotOptimize(twist);
    JointVector q = inverse_kinematics(p, steer, twist);
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_InverseKinematics)->Arg(4);

void BM_ForwardKinematics(benchmark::State& state) {
  const RobotParams p = bench_robot(static_cast<int>(state.range(0)));
  const ModuleVector steer = parallel_steer(p, 0.3);
  const InverseJacobian Jinv = augmented_inverse_jacobian(p, steer);
  JointVector q = Jinv * Twist(0.3, 0.1, 0.2);
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    // odometry builds J_aug⁻¹ from the measured steer angles every step
    auto fk = forward_kinematics(augmented_inverse_jacobian(p, steer), q);
    benchmark::DoNotOptimize(fk);
  }
}
BENCHMARK(BM_ForwardKinematics)->Arg(4);

// The zero-internal torque law of a step: the contact-force maps at the measured steer angles,
// then τ = Bᵀ(W⁺F + E t_d) with the damping's tensions.
void BM_TorqueDistribution(benchmark::State& state) {
  const RobotParams p = bench_robot(static_cast<int>(state.range(0)));
  const ModuleVector steer = parallel_steer(p, 0.3);
  const JointVector rates = inverse_kinematics(p, steer, Twist(0.3, 0.1, 0.2));
  Wrench force(120.0, -40.0, 8.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(force);
    const auto maps = contact_force_maps(p, steer);
    const TensionVector tensions = -50.0 * elongation_rates(*maps, rates);
    JointVector tau = distribute_torques(*maps, force, tensions);
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK(BM_TorqueDistribution)->Arg(4)->Arg(8);

// What each step adds to find a faulty module: the two leave-one-out fits.
void BM_FaultIsolation(benchmark::State& state) {
  const RobotParams p = bench_robot(static_cast<int>(state.range(0)));
  const ModuleVector steer = parallel_steer(p, 0.3);
  const InverseJacobian jinv = augmented_inverse_jacobian(p, steer);
  JointVector rates = jinv * Twist(0.3, 0.1, 0.2);
  const ContactForces forces = JointVector::Constant(rates.size(), 20.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(rates);
    const auto maps = contact_force_maps(p, steer);
    auto by_rates = leave_one_out_residuals(jinv, rates);
    auto by_forces = leave_one_out_internal_forces(*maps, forces);
    benchmark::DoNotOptimize(by_rates);
    benchmark::DoNotOptimize(by_forces);
  }
}
BENCHMARK(BM_FaultIsolation)->Arg(4);

void BM_TaskSpaceAnalysis(benchmark::State& state) {
  const RobotParams p = bench_robot(static_cast<int>(state.range(0)));
  ModuleVector steer = parallel_steer(p, 0.3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(steer);
    TaskSpaceAnalysis a = analyze_task_space(p, steer);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_TaskSpaceAnalysis)->Arg(4);

void BM_PolarSweep(benchmark::State& state) {
  const RobotParams p = bench_robot(4);
  const std::array<int, 3> counts{3, 4, 5};
  for (auto _ : state) {
    auto rows = polar_sweep(p, counts, 2.0 * std::numbers::pi / 3600);
    benchmark::DoNotOptimize(rows.data());
  }
}
BENCHMARK(BM_PolarSweep)->Unit(benchmark::kMillisecond);

void BM_DesignGrid(benchmark::State& state) {
  const RobotParams p = bench_robot(4);
  for (auto _ : state) {
    auto rows = design_grid(p, Range{0.02, 0.15, 200}, Range{0.002, 0.1, 200}, 0.3);
    benchmark::DoNotOptimize(rows.data());
  }
}
BENCHMARK(BM_DesignGrid)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace omnicaster

BENCHMARK_MAIN();
