// The exported MJCF against the Bullet model, with MuJoCo as the independent check (README.md,
// Export): the same total mass, the same kinetic energy at random states (½ q̇ᵀ M q̇ from
// mj_fullM), and the same motion: the figure-8 driven through the exported velocity actuators by
// the project's own kinematic controller ends where the Bullet run ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "app/export/mjcf_export.hpp"
#include "app/files/robot_file.hpp"
#include "app/run/run_statistics.hpp"
#include "app/run/simulation.hpp"
#include "core/control/controllers.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/math/se2.hpp"
#include "sim/vehicle.hpp"
#include "tests/support/mujoco_run.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;
using testing::load_mujoco;
using testing::Mujoco;

std::vector<RobotParams> shipped_robots() {
  std::vector<RobotParams> out;
  for (const auto& entry : fs::directory_iterator(fs::path(OMNICASTER_ASSET_DIR) / "robots")) {
    if (entry.path().extension() == ".toml") out.push_back(load_robot_file(entry.path()));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

std::string sci(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", value);
  return text;
}

Mujoco load(const RobotParams& p, const World& world = World{}) {
  Mujoco mj = load_mujoco(mjcf_text(p, world));
  EXPECT_TRUE(mj.model) << mj.error;
  return mj;
}

TEST(Mujoco, TotalMassIsTheBulletModels) {
  for (const RobotParams& p : shipped_robots()) {
    Mujoco mj = load(p);
    ASSERT_TRUE(mj.model);
    const Vehicle v(p);
    const double bullet = v.masses().total_mass;
    const double mujoco = mj_getTotalmass(mj.model.get());
    RecordProperty("mass_relative_error_" + p.name, sci(std::abs(mujoco / bullet - 1)));
    EXPECT_NEAR(mujoco, bullet, 1e-9 * bullet) << p.name;
  }
}

// ½ q̇ᵀ M q̇ in MuJoCo, with qvel in MuJoCo's order: the free joint (the {B} origin's velocity in
// the world, the angular velocity in the chassis frame), then per module strut, steer, wheel
double mujoco_kinetic_energy(Mujoco& mj, const RobotParams& p, const ModuleVector& steer,
                             const Twist& twist, const JointVector& rates) {
  mjModel* m = mj.model.get();
  mjData* d = mj.data.get();
  mj_resetData(m, d);  // qpos0: the chassis at the origin, the springs at their sag
  for (int i = 0; i < p.geometry.count; ++i) {
    d->qpos[mj.steer_qpos[static_cast<std::size_t>(i)]] = steer[i];
    d->qvel[mj.steer_dof[static_cast<std::size_t>(i)]] = rates[steer_index(i)];
    d->qvel[mj.wheel_dof[static_cast<std::size_t>(i)]] = rates[drive_index(i)];
  }
  d->qvel[0] = twist[0];
  d->qvel[1] = twist[1];
  d->qvel[5] = twist[2];
  mj_forward(m, d);
  std::vector<mjtNum> M(static_cast<std::size_t>(m->nv * m->nv));
  mj_fullM(m, M.data(), d->qM);
  double energy = 0.0;
  for (int a = 0; a < m->nv; ++a) {
    for (int b = 0; b < m->nv; ++b) {
      energy += 0.5 * d->qvel[a] * M[static_cast<std::size_t>(a * m->nv + b)] * d->qvel[b];
    }
  }
  return energy;
}

TEST(Mujoco, KineticEnergyIsTheBulletModelsAtRandomStates) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<> angle(-M_PI, M_PI), speed(-0.6, 0.6), yaw_rate(-1.0, 1.0);
  double worst_bullet = 0.0, worst_analytic = 0.0;
  for (const RobotParams& p : shipped_robots()) {
    Mujoco mj = load(p);
    ASSERT_TRUE(mj.model);
    Vehicle v(p);
    for (int k = 0; k < 20; ++k) {
      ModuleVector steer(p.geometry.count);
      for (int i = 0; i < p.geometry.count; ++i) steer[i] = angle(rng);
      const Twist twist(speed(rng), speed(rng), yaw_rate(rng));
      const JointVector rates = kinematic_joint_rates(p, steer, twist);  // inverse kinematics
      v.set_motion(Pose2::Zero(), steer, twist, rates);
      const double bullet = v.kinetic_energy();
      const double mujoco = mujoco_kinetic_energy(mj, p, steer, twist, rates);
      const double analytic = kinetic_energy(task_space_inertia(p, steer), twist);
      worst_bullet = std::max(worst_bullet, std::abs(mujoco / bullet - 1));
      worst_analytic = std::max(worst_analytic, std::abs(mujoco / analytic - 1));
      EXPECT_NEAR(mujoco, bullet, 1e-6 * bullet) << p.name << " state " << k;
      // the planar model has no fork or strut mass: the tolerance the physics meets (test_vehicle)
      EXPECT_NEAR(mujoco, analytic, 0.02 * analytic) << p.name << " state " << k;
    }
  }
  RecordProperty("worst_relative_error_bullet", sci(worst_bullet));
  RecordProperty("worst_relative_error_task_space", sci(worst_analytic));
}

TEST(Mujoco, Figure8EndsWithinOneCentimetreOfTheBulletRun) {
  const DemoScript script =
      load_demo_script(fs::path(OMNICASTER_ASSET_DIR) / "demos" / "figure8.toml");
  Simulation sim(script, {});
  RunStatistics stats;
  while (!sim.done()) {
    sim.step();
    stats.add(sim.last(), sim.params().geometry.count, sim.dt());
  }
  ASSERT_FALSE(sim.divergence());
  const Pose2 bullet = sim.last().state.pose;

  Mujoco mj = load(sim.params(), script.world.world);
  ASSERT_TRUE(mj.model);
  const testing::MujocoRunResult run = testing::run_script_in_mujoco(mj, script, sim.params());
  const double distance = (run.final_pose - bullet).head<2>().norm();
  const double heading = std::abs(wrap_angle(run.final_pose[2] - bullet[2]));
  RecordProperty("final_distance_mm", sci(1e3 * distance));
  RecordProperty("final_heading_mrad", sci(1e3 * heading));
  RecordProperty("mujoco_linear_rms_mm_s", sci(1e3 * run.linear_rms));
  RecordProperty("bullet_linear_rms_mm_s", sci(1e3 * stats.linear_rms()));
  std::printf(
      "figure-8: Bullet (%.5f, %.5f, %.5f), MuJoCo (%.5f, %.5f, %.5f): %.3f mm apart; "
      "twist RMS Bullet %.4f, MuJoCo %.4f mm/s\n",
      bullet[0], bullet[1], bullet[2], run.final_pose[0], run.final_pose[1], run.final_pose[2],
      1e3 * distance, 1e3 * stats.linear_rms(), 1e3 * run.linear_rms);
  EXPECT_LT(distance, 0.01);
  EXPECT_EQ(testing::mujoco_warnings(*mj.data), 0);
}

}  // namespace
}  // namespace omnicaster
