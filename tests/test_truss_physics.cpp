// The torque laws on the Bullet vehicle (core/README.md, Internal forces): from rest with radial
// wheels (the internal-forces demo), the zero-internal law carries a fraction of the least-torque
// law's internal force and grip; on a floor of μ = 0.2 the least-torque law slides the sideways
// wheels and the zero-internal law does not; the tensions read from Bullet's contact forces are
// those the law commanded; the internal-velocity damping lowers the slip on the wet floor. The
// slides are asked for on purpose: the demos' motion as an unshaped trajectory (the first
// releases' reference, tests/support/unshaped_trajectory.hpp), since the reference pipeline would
// keep it within what each law can do (the test of that: PipelineKeepsEachLawWithinItsGrip).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "app/files/demo_script.hpp"
#include "app/run/run_statistics.hpp"
#include "app/run/simulation.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "tests/support/unshaped_trajectory.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;

std::string law_override(const char* law) {
  return std::string("controller.torque_distribution=") + law;
}

// Plays a shipped demo with `overrides`, in `world` if given, handing every step to `each`; its
// motion as the unshaped trajectory when `unshaped`.
RunStatistics play(const std::string& demo, const std::vector<std::string>& overrides,
                   const std::string& world,
                   const std::function<void(const ControlStep&)>& each = {},
                   std::optional<ControllerMode> mode = std::nullopt, bool unshaped = false) {
  DemoScript script = load_demo_script(fs::path(OMNICASTER_ASSET_DIR) / "demos" / (demo + ".toml"));
  if (unshaped) script = testing::with_unshaped_trajectory(script, overrides);
  if (!world.empty()) use_world(script, world);
  if (mode) script.controller = *mode;
  // the laws' contact forces are the torques' through massless wheels (core/README.md, Internal
  // forces): on the paper's ideal joints, without the rotors' inertia in between
  std::vector<std::string> ideal = {"motors.enabled=false"};
  ideal.insert(ideal.end(), overrides.begin(), overrides.end());
  Simulation sim(script, ideal);
  RunStatistics stats;
  while (!sim.done()) {
    sim.step();
    stats.add(sim.last(), sim.params().geometry.count, sim.dt());
    if (each) each(sim.last());
  }
  EXPECT_FALSE(sim.divergence().has_value());
  return stats;
}

struct Start {
  double max_internal_force = 0;  // [N]
  double max_grip_use = 0;
  double max_sideways_slip = 0;  // modules 0 and 2, which face across the push [m/s]
  double sideways_slide = 0;     // how far they slid, ∫ slip dt summed over the two [m]
};

// The first second of the internal-forces demo under `law`, asked as the unshaped trajectory.
Start first_second(const char* law, const std::string& world) {
  Start s;
  const auto each = [&](const ControlStep& step) {
    if (step.t > 1.0) return;
    s.max_internal_force = std::max(s.max_internal_force, step.internal_force);
    s.max_grip_use = std::max(s.max_grip_use, step.state.grip_use.maxCoeff());
    s.max_sideways_slip =
        std::max({s.max_sideways_slip, step.state.slip_speed[0], step.state.slip_speed[2]});
    s.sideways_slide += (step.state.slip_speed[0] + step.state.slip_speed[2]) * 1e-3;  // 1 kHz
  };
  play("internal-forces", {law_override(law)}, world, each, std::nullopt, true);
  return s;
}

TEST(TorqueLaws, FromRestTheZeroInternalLawLeavesTheWheelsAlone) {
  const Start least = first_second("min_torque", "");
  const Start zero = first_second("zero_internal", "");
  EXPECT_LE(zero.max_internal_force, 0.10 * least.max_internal_force);
  EXPECT_LE(zero.max_grip_use, 0.75 * least.max_grip_use);
  RecordProperty("internal_force_max_N",
                 std::to_string(least.max_internal_force) + " min_torque, " +
                     std::to_string(zero.max_internal_force) + " zero_internal");
  RecordProperty("max_grip_use", std::to_string(least.max_grip_use) + " min_torque, " +
                                     std::to_string(zero.max_grip_use) + " zero_internal");
}

TEST(TorqueLaws, OnAPolishedFloorTheLeastTorqueLawSlidesTheSidewaysWheels) {
  const Start least = first_second("min_torque", "polished");
  const Start zero = first_second("zero_internal", "polished");
  EXPECT_GT(least.max_sideways_slip, 0.05);
  EXPECT_LT(zero.max_sideways_slip, 0.5 * least.max_sideways_slip);
  EXPECT_LT(zero.sideways_slide, 0.25 * least.sideways_slide);
  RecordProperty("sideways_slip_m_per_s",
                 std::to_string(least.max_sideways_slip) + " min_torque, " +
                     std::to_string(zero.max_sideways_slip) + " zero_internal");
  RecordProperty("sideways_slide_mm",
                 std::to_string(least.sideways_slide * 1000) + " min_torque, " +
                     std::to_string(zero.sideways_slide * 1000) + " zero_internal");
}

// The same start asked through the reference pipeline: each law's reference is held back to what
// that law can give on the polished floor's grip, so neither slides, and the least-torque law,
// whose internal force spends grip on nothing, is held back longer.
TEST(TorqueLaws, PipelineKeepsEachLawWithinItsGrip) {
  const auto held = [](const char* law) {
    double slip = 0;
    const RunStatistics stats =
        play("internal-forces", {law_override(law)}, "polished", [&](const ControlStep& step) {
          if (step.t <= 1.0) slip = std::max({slip, step.state.slip_speed.maxCoeff()});
        });
    return std::pair{stats.limit_seconds[static_cast<std::size_t>(ReferenceLimit::grip)], slip};
  };
  const auto [least_held, least_slip] = held("min_torque");
  const auto [zero_held, zero_slip] = held("zero_internal");
  EXPECT_LT(least_slip, 0.02);
  EXPECT_LT(zero_slip, 0.02);
  EXPECT_GT(least_held, zero_held);
  RecordProperty("held_back_by_grip_s",
                 std::to_string(least_held) + " min_torque, " + std::to_string(zero_held) +
                     " zero_internal");
}

// The tensions Ē f of Bullet's contact forces against T τ of the commanded torques, while the
// base gathers speed from rest (quasi-static: the wheels' own inertia is a small share).
TEST(TorqueLaws, TheMeasuredTensionsAreTheCommandedOnes) {
  double worst = 0, commanded_norm = 0;
  int samples = 0;
  play("internal-forces", {law_override("min_torque")}, "", [&](const ControlStep& step) {
    // until the casters have swung round (about 0.2 s), when the law has nothing left to push
    if (step.t > 0.3 || step.command_tensions.size() != step.tensions.size()) return;
    const double norm = step.command_tensions.norm();
    if (norm < 20.0) return;
    worst = std::max(worst, (step.tensions - step.command_tensions).norm() / norm);
    commanded_norm += norm;
    ++samples;
  });
  ASSERT_GT(samples, 150);
  EXPECT_GT(commanded_norm / samples, 79.0);  // the ±39.6 N of the start (79 N), and more
  EXPECT_LT(worst, 0.10);
  RecordProperty("worst_relative_tension_error", std::to_string(worst));
}

TEST(InternalDamping, AtHalfItsBoundTheWetFloorSlipsLess) {
  // the wet-floor demo under the operational-space controller, where the damping acts
  const auto run = [](double damping) {
    return play("wet-floor", {"controller.internal_damping=" + std::to_string(damping)}, "", {},
                ControllerMode::operational_space, true);
  };
  const DemoScript script =
      load_demo_script(fs::path(OMNICASTER_ASSET_DIR) / "demos/wet-floor.toml");
  const double half_bound =
      0.5 * internal_damping_bound(Simulation(script, {"motors.enabled=false"}).params(),
                                   1.0 / script.physics_rate);
  const RunStatistics undamped = run(0.0);
  const RunStatistics damped = run(0.999 * half_bound);
  EXPECT_LT(damped.max_slip, 0.8 * undamped.max_slip);
  RecordProperty("max_slip_m_per_s", std::to_string(undamped.max_slip) + " undamped, " +
                                         std::to_string(damped.max_slip) + " at K_E " +
                                         std::to_string(0.999 * half_bound) + " N s/m");
}

}  // namespace
}  // namespace omnicaster
