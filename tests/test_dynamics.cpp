// Dynamics against independent checks: kinetic energy summed body by body, closed forms for
// parallel wheels, the literal inverse forms of Eq 17/19, and r-invariance (core/README.md, Mass
// model).
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/LU>

#include "core/dynamics/module_dynamics.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::RandomRobots;

Eigen::Vector2d cross_z(double w, const Eigen::Vector2d& p) {
  return w * Eigen::Vector2d(-p[1], p[0]);
}

// Kinetic energy of module i, body by body, from rigid-body velocities: the chassis share at
// P2 = d2 (cos β, sin β) moves with the base; the fork yaws at σ̇ about S; the wheel centre (above
// C) moves with the fork and spins at (v_wheel · u) / r.
double module_energy_body_by_body(const RobotParams& p, int i, double steer, const Twist& twist) {
  const ModuleGeometry g = module_geometry(p, i);
  const ModuleInertia m = resolve_module_inertia(p);
  const Eigen::Vector2d v = twist.head<2>();
  const double w = twist[2];
  const double sigma_rate = module_rates(g, steer, twist).twist_rate;

  const Eigen::Vector2d S = steer_axis(g);
  const Eigen::Vector2d C = contact_point(g, steer);
  const Eigen::Vector2d P2 = m.module_radius * Eigen::Vector2d(std::cos(g.beta), std::sin(g.beta));
  const Eigen::Vector2d v_steer_axis = v + cross_z(w, S);
  const Eigen::Vector2d v_wheel = v_steer_axis + cross_z(sigma_rate, C - S);
  const double psi = heading(g, steer);
  const double spin = v_wheel.dot(Eigen::Vector2d(std::cos(psi), std::sin(psi))) / g.wheel_radius;
  const Eigen::Vector2d v_module = v + cross_z(w, P2);

  // the motors' rotors turn G times faster than their joints: ½ J (G ρ̇)² and ½ J (G φ̇)², with
  // the steer rate φ̇ = σ̇ − w (the fork against the chassis)
  double rotors = 0.0;
  if (const Motor* d = drive_motor(p))
    rotors += 0.5 * d->rotor_inertia * std::pow(d->gear_ratio * spin, 2);
  if (const Motor* s = steer_motor(p)) {
    rotors += 0.5 * s->rotor_inertia * std::pow(s->gear_ratio * (sigma_rate - w), 2);
  }
  return 0.5 * m.wheel_mass * v_wheel.squaredNorm() + 0.5 * m.wheel_spin_inertia * spin * spin +
         0.5 * m.wheel_yaw_inertia * sigma_rate * sigma_rate +
         0.5 * m.module_mass * v_module.squaredNorm() + 0.5 * m.module_yaw_inertia * w * w + rotors;
}

TEST(Dynamics, ModuleTaskSpaceInertiaIsKineticEnergy) {
  RandomRobots random(11);
  for (int trial = 0; trial < 200; ++trial) {
    // every other robot with motors: their rotors' energy too
    const RobotParams p = trial % 2 ? random.with_motors(random.robot()) : random.robot();
    const double steer = random.uniform(-3, 3);
    const Twist twist = random.twist();
    const Eigen::Matrix3d lambda =
        module_task_space_inertia(module_geometry(p, 0), resolve_module_inertia(p), steer);
    const double expected = module_energy_body_by_body(p, 0, steer, twist);
    EXPECT_NEAR(0.5 * twist.dot(lambda * twist), expected, 1e-9 * (1 + expected));
    EXPECT_TRUE(lambda.isApprox(lambda.transpose(), 1e-12));
  }
}

TEST(Dynamics, AugmentedInertiaIsPlatformKineticEnergy) {
  RandomRobots random(12);
  for (int trial = 0; trial < 100; ++trial) {
    const RobotParams p = trial % 2 ? random.with_motors(random.robot()) : random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const Twist twist = random.twist();
    double expected = 0.5 * p.mass.chassis * twist.head<2>().squaredNorm() +
                      0.5 * p.mass.chassis_yaw_inertia * twist[2] * twist[2];
    for (int i = 0; i < p.geometry.count; ++i) {
      expected += module_energy_body_by_body(p, i, steer[i], twist);
    }
    EXPECT_NEAR(kinetic_energy(task_space_inertia(p, steer), twist), expected, 1e-9 * expected);
  }
}

TEST(Dynamics, JointSpaceInertiaClosedFormForModuleAtSteerAxis) {
  // core/README.md, Mass model with d2 = h: A = [[I_yaw + m2 b² + I2, 0, −I2], [0, (m1+m2) r² +
  // I_spin, 0], [−I2, 0, I2]]
  const RobotParams p = testing::paper_robot();
  const ModuleInertia m = resolve_module_inertia(p);
  const double r = 0.05, b = 0.02, I2 = m.module_yaw_inertia;
  Eigen::Matrix3d expected;
  expected << m.wheel_yaw_inertia + m.module_mass * b * b + I2, 0, -I2,     //
      0, (m.wheel_mass + m.module_mass) * r * r + m.wheel_spin_inertia, 0,  //
      -I2, 0, I2;
  for (double steer : {-2.0, 0.0, 0.7}) {
    EXPECT_TRUE(joint_space_inertia(module_geometry(p, 1), m, steer).isApprox(expected, 1e-14));
  }
  EXPECT_DOUBLE_EQ(m.wheel_spin_inertia, 1.0 * r * r / 2);
  EXPECT_DOUBLE_EQ(m.wheel_yaw_inertia, 1.0 * r * r / 4);
  EXPECT_DOUBLE_EQ(m.module_yaw_inertia, 50.0 * 0.01);
}

TEST(Dynamics, ParallelWheelsClosedForms) {
  // all wheels along ψ, d2 = h: translating along u costs m1 + m2 + I_spin/r² per module, sideways
  // m2 + I_yaw/b² (the fork pivots about the contact point); pure yaw sums the rolling and
  // pivoting energies of each module
  RandomRobots random(13);
  for (int trial = 0; trial < 20; ++trial) {
    RobotParams p = testing::paper_robot(random.uniform(0, 1) < 0.5 ? 3 : 4);
    p.geometry.caster_offset = random.uniform(0.005, 0.1);
    p.geometry.wheel_radius = random.uniform(0.02, 0.1);
    const ModuleInertia m = resolve_module_inertia(p);
    const double r = p.geometry.wheel_radius, b = p.geometry.caster_offset,
                 h = p.geometry.base_radius;
    const int n = p.geometry.count;
    const double psi = random.uniform(-3, 3);
    const ModuleVector steer = parallel_steer(p, psi);
    const PlatformInertias in = platform_inertias(p, steer);

    const Eigen::Vector2d u(std::cos(psi), std::sin(psi)), u_perp(-u[1], u[0]);
    const double along = n * (m.wheel_mass + m.module_mass + m.wheel_spin_inertia / (r * r));
    const double across = n * (m.module_mass + m.wheel_yaw_inertia / (b * b));
    EXPECT_NEAR(u.dot(in.trans_locked * u), along, 1e-9 * along);
    EXPECT_NEAR(u_perp.dot(in.trans_locked * u_perp), across, 1e-9 * across);
    EXPECT_NEAR(u.dot(in.trans_locked * u_perp), 0.0, 1e-9 * along);

    double yaw = 0;
    for (int i = 0; i < n; ++i) {
      const double sf = std::sin(steer[i]), cf = std::cos(steer[i]);
      yaw += ((m.wheel_mass + m.module_mass) * r * r + m.wheel_spin_inertia) *
                 std::pow(h * sf / r, 2) +
             (m.wheel_yaw_inertia + m.module_mass * b * b) * std::pow(h * cf / b, 2) +
             m.module_yaw_inertia;
    }
    EXPECT_NEAR(in.rot_locked, yaw, 1e-9 * yaw);
  }
}

TEST(Dynamics, SchurFormsMatchLiteralInverseFormsOfEq17And19) {
  RandomRobots random(14);
  for (int trial = 0; trial < 50; ++trial) {
    RobotParams p = random.robot();
    p.mass.module_yaw_inertia = random.uniform(0.05, 1.0);  // A invertible for the literal forms
    const ModuleVector steer = random.steer(p.geometry.count);
    const ModuleInertia m = resolve_module_inertia(p);
    Eigen::Matrix2d trans = p.mass.chassis * Eigen::Matrix2d::Identity();
    double rot = p.mass.chassis_yaw_inertia;
    for (int i = 0; i < p.geometry.count; ++i) {
      const ModuleGeometry g = module_geometry(p, i);
      const Eigen::Matrix3d J = module_jacobian(g, steer[i]);
      const Eigen::Matrix3d A_inv = joint_space_inertia(g, m, steer[i]).inverse();
      // Eq 17 with J: (J A⁻¹ Jᵀ)⁻¹
      EXPECT_TRUE((J * A_inv * J.transpose())
                      .inverse()
                      .isApprox(module_task_space_inertia(g, m, steer[i]), 1e-8));
      // Eq 19: (J_v A⁻¹ J_vᵀ)⁻¹ and (J_ω A⁻¹ J_ωᵀ)⁻¹
      const Eigen::Matrix<double, 2, 3> Jv = J.topRows<2>();
      const Eigen::RowVector3d Jw = J.row(2);
      trans += (Jv * A_inv * Jv.transpose()).inverse();
      rot += 1.0 / (Jw * A_inv * Jw.transpose())(0, 0);
    }
    const PlatformInertias in = platform_inertias(p, steer);
    EXPECT_TRUE(in.trans_paper.isApprox(trans, 1e-8));
    EXPECT_NEAR(in.rot_paper, rot, 1e-8 * rot);
    EXPECT_TRUE(
        in.trans_free.isApprox(in.task_space.inverse().topLeftCorner<2, 2>().inverse(), 1e-8));
  }
}

TEST(Dynamics, SingularJointInertiaStillGivesFiniteTaskInertias) {
  RobotParams p = testing::paper_robot();
  p.mass.module_yaw_inertia = 0.0;  // A singular: the Eq 17 inverse form would fail
  const PlatformInertias in = platform_inertias(p, parallel_steer(p, 0.4));
  EXPECT_TRUE(in.task_space.allFinite());
  EXPECT_TRUE(in.trans_paper.allFinite());
  EXPECT_TRUE(std::isfinite(in.rot_paper));
  EXPECT_GT(in.trans_paper.determinant(), 0.0);
  // each module alone can translate so its fork stays still while the base turns above the steer
  // axis: only I2 resists, and here I2 = 0
  EXPECT_NEAR(in.rot_paper, 0.0, 1e-12);
  EXPECT_GT(in.rot_locked, 1.0);
}

TEST(Dynamics, PaperRotationalInertiaIsTheChassisShareYawInertia) {
  // closed form of Eq 19 (ω) summed, for d2 = h: the argument above gives Σ I2 at any steer angles
  RandomRobots random(15);
  for (int trial = 0; trial < 20; ++trial) {
    RobotParams p = random.robot();
    p.mass.module_radius.reset();  // d2 = h
    const PlatformInertias in = platform_inertias(p, random.steer(p.geometry.count));
    const double expected =
        p.geometry.count * *p.mass.module_yaw_inertia + p.mass.chassis_yaw_inertia;
    EXPECT_NEAR(in.rot_paper, expected, 1e-9 * (1 + expected));
  }
}

TEST(Dynamics, PointMassWheelsMakeInertiaIndependentOfWheelRadius) {
  RobotParams p = testing::paper_robot();
  p.mass.wheel_spin_inertia = 0.0;
  p.mass.wheel_yaw_inertia = 0.0;
  const ModuleVector steer = parallel_steer(p, 0.9);
  p.geometry.wheel_radius = 0.03;
  const Eigen::Matrix3d small = task_space_inertia(p, steer);
  p.geometry.wheel_radius = 0.1;
  const Eigen::Matrix3d large = task_space_inertia(p, steer);
  EXPECT_TRUE(small.isApprox(large, 1e-12));
  // with the default disc inertias the radius matters
  RobotParams disc = testing::paper_robot();
  disc.geometry.wheel_radius = 0.03;
  const Eigen::Matrix3d disc_small = task_space_inertia(disc, steer);
  disc.geometry.wheel_radius = 0.1;
  EXPECT_FALSE(disc_small.isApprox(task_space_inertia(disc, steer), 1e-6));
}

}  // namespace
}  // namespace omnicaster
