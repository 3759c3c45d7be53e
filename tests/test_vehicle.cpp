// The Bullet vehicle (sim/README.md) against the analytic model of core (core/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/control/controllers.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/math/se2.hpp"
#include "sim/vehicle.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::deg;
using testing::paper_robot;

constexpr double kGravity = 9.81;

// N = 3, modules off polar symmetry, chassis share off the steer axes, chassis extras: the
// chassis centre of mass is not at the {B} origin.
RobotParams lopsided_robot() {
  RobotParams p = paper_robot(3);
  p.name = "lopsided";
  p.geometry.beta = {0.0, deg(100), deg(230)};
  p.geometry.wheel_radius = 0.075;
  p.geometry.caster_offset = 0.05;
  p.mass.module_radius = 0.8 * p.geometry.base_radius;
  p.mass.module_yaw_inertia = 0.3;
  p.mass.chassis = 10.0;
  p.mass.chassis_yaw_inertia = 0.5;
  return p;
}

// Resolved-rate control q̇ = J_aug⁻¹(φ_measured) ẋ for `seconds`; `after_step` sees each state.
void drive_kinematic(
    Vehicle& v, const std::function<Twist(double)>& twist, double seconds,
    const std::function<void(const VehicleState&, const Twist&)>& after_step = {}) {
  const int steps = static_cast<int>(std::lround(seconds / v.dt()));
  for (int k = 0; k < steps; ++k) {
    const Twist cmd = twist(v.time());
    v.command_joint_rates(kinematic_joint_rates(v.params(), v.state().steer, cmd));
    v.step();
    if (after_step) after_step(v.state(), cmd);
  }
}

// The mass model in rigid bodies: chassis = N m2 + chassis extra, parallel-axis yaw inertia, disc
// wheels
TEST(VehicleMasses, FollowTheSection4Model) {
  const RobotParams p = paper_robot();
  const ModuleInertia m = resolve_module_inertia(p);
  const VehicleMasses masses = vehicle_masses(p);
  EXPECT_DOUBLE_EQ(masses.base_mass, 4 * 50.0);
  EXPECT_TRUE(masses.base_com.head<2>().isZero(1e-15));            // polar symmetry
  EXPECT_DOUBLE_EQ(masses.base_com.z(), p.geometry.wheel_radius);  // the default com_height
  const double yaw = 4 * (m.module_yaw_inertia + 50.0 * 0.325 * 0.325);
  EXPECT_NEAR(masses.base_inertia.z(), yaw, 1e-12);
  EXPECT_EQ(masses.wheel_inertia,
            Eigen::Vector3d(m.wheel_yaw_inertia, m.wheel_spin_inertia, m.wheel_yaw_inertia));
  EXPECT_DOUBLE_EQ(masses.fork_mass, kForkMassFraction * 1.0);
  EXPECT_DOUBLE_EQ(masses.strut_mass, kStrutMassFraction * 1.0);
  EXPECT_DOUBLE_EQ(masses.total_mass, 200.0 + 4 * (1.0 + masses.fork_mass + masses.strut_mass));

  // off-centre chassis: yaw inertia about the centre of mass, by the parallel axis theorem
  const RobotParams q = lopsided_robot();
  const ModuleInertia mq = resolve_module_inertia(q);
  const VehicleMasses lop = vehicle_masses(q);
  Eigen::Vector2d first_moment = Eigen::Vector2d::Zero();
  double about_origin = q.mass.chassis_yaw_inertia;
  for (int i = 0; i < 3; ++i) {
    const double beta = q.geometry.beta[static_cast<std::size_t>(i)];
    first_moment +=
        mq.module_mass * mq.module_radius * Eigen::Vector2d(std::cos(beta), std::sin(beta));
    about_origin += mq.module_yaw_inertia + mq.module_mass * mq.module_radius * mq.module_radius;
  }
  EXPECT_DOUBLE_EQ(lop.base_mass, 3 * 50.0 + 10.0);
  EXPECT_TRUE(lop.base_com.head<2>().isApprox(first_moment / lop.base_mass, 1e-14));
  EXPECT_GT(lop.base_com.head<2>().norm(), 0.01);
  EXPECT_NEAR(lop.base_inertia.z(),
              about_origin - lop.base_mass * lop.base_com.head<2>().squaredNorm(), 1e-12);
}

TEST(Vehicle, StartsAtTheStartPoseWithZeroSteer) {
  for (const RobotParams& p : {paper_robot(), lopsided_robot()}) {
    const Pose2 start(1.0, -2.0, 0.7);
    const Vehicle v(p, World{}, start);
    const VehicleState s = v.state();
    // settled on its suspension at t = 0: within 0.1 mm of the start, all but still
    EXPECT_EQ(v.time(), 0.0);
    EXPECT_LT((s.pose - start).cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_LT(s.steer.cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_LT(v.kinetic_energy(), 1e-6);
    EXPECT_EQ(v.mode(), ActuationMode::velocity);
  }
}

TEST(Vehicle, MovesWithItsWorld) {
  Vehicle a(paper_robot());
  for (int k = 0; k < 10; ++k) a.step();
  const std::vector<double> before = a.state_vector();
  Vehicle b = std::move(a);
  EXPECT_EQ(b.state_vector(), before);
  b.step();
  EXPECT_EQ(b.steps(), 11);
  a = std::move(b);
  EXPECT_DOUBLE_EQ(a.time(), 11 * a.dt());
}

TEST(Vehicle, RefusesInvalidParameters) {
  RobotParams p = paper_robot();
  p.geometry.caster_offset = 0.0;
  EXPECT_THROW(Vehicle{p}, std::invalid_argument);
  EXPECT_THROW(Vehicle(paper_robot(), World{}, Pose2::Zero(), 0.0), std::invalid_argument);
}

// (1) at rest the wheels carry the whole weight and the base stays put
TEST(Vehicle, SettlesOnItsWheelsAtRest) {
  for (const RobotParams& p : {paper_robot(), lopsided_robot()}) {
    Vehicle v(p);
    for (int k = 0; k < 2000; ++k) v.step();
    const VehicleState s = v.state();
    const double weight = v.masses().total_mass * kGravity;
    EXPECT_NEAR(s.normal_force.sum(), weight, 0.01 * weight);
    for (int i = 0; i < p.geometry.count; ++i) {
      EXPECT_TRUE(s.in_contact[static_cast<std::size_t>(i)]) << p.name << " wheel " << i;
      EXPECT_GT(s.normal_force[i], 0.0) << p.name << " wheel " << i;
      EXPECT_LT(s.slip_speed[i], 1e-4) << p.name << " wheel " << i;
    }
    RecordProperty("rest_drift_m_" + p.name, std::to_string(s.pose.head<2>().norm()));
    // what is left is the solver's residual creep, measured 0.03–0.04 mm/s with 10 iterations
    EXPECT_LT(s.pose.head<2>().norm(), 2e-4);
    EXPECT_LT(std::abs(s.pose[2]), 1e-4);
    EXPECT_LT(s.twist.head<2>().norm(), 1e-4);
    EXPECT_LT(std::abs(s.twist[2]), 1e-4);
  }
}

// (2) velocity mode with the resolved-rate controller tracks straight, sideways and spin
class Tracking : public ::testing::TestWithParam<Twist> {};

TEST_P(Tracking, GroundTruthTwistMatchesTheCommand) {
  const Twist command = GetParam();
  Vehicle v(paper_robot());
  double linear_sq = 0.0, angular_sq = 0.0, max_slip = 0.0;
  int samples = 0;
  drive_kinematic(
      v, [&](double) { return command; }, 5.0,
      [&](const VehicleState& s, const Twist&) {
        if (s.time < 0.5) return;  // settling: the trailing casters swing round
        const Twist e = s.twist - command;
        linear_sq += e.head<2>().squaredNorm();
        angular_sq += e[2] * e[2];
        ++samples;
        // a leading caster (φ = π for a straight line) is the unstable equilibrium: it flips round
        // by t ≈ 1 s, slipping a few mm/s meanwhile; after that the wheels roll
        if (s.time > 1.5) max_slip = std::max(max_slip, s.slip_speed.maxCoeff());
      });
  const double rms_linear = std::sqrt(linear_sq / samples);
  const double rms_angular = std::sqrt(angular_sq / samples);
  RecordProperty("rms_linear_mm_s", std::to_string(1e3 * rms_linear));
  RecordProperty("rms_angular_mrad_s", std::to_string(1e3 * rms_angular));
  EXPECT_LT(rms_linear, 2e-3);
  EXPECT_LT(rms_angular, 2e-3);
  EXPECT_LT(max_slip, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Vehicle, Tracking,
                         ::testing::Values(Twist(0.3, 0.0, 0.0), Twist(0.0, 0.3, 0.0),
                                           Twist(0.0, 0.0, 0.5)));

// while the casters steer all the time: a figure-8 commanded in the world frame. This is the case
// that needs the solver iterations (10 iterations: 1.2 mm/s; 30: 0.34 mm/s).
TEST(Vehicle, TracksAFigureEight) {
  Vehicle v(paper_robot());
  auto world_twist = [](double t) {
    return Twist(0.4 * std::cos(0.5 * t), 0.3 * std::cos(t), 0.0);
  };
  double linear_sq = 0.0;
  int samples = 0;
  Pose2 integral = Pose2::Zero();
  const int steps = 10000;
  for (int k = 0; k < steps; ++k) {
    const VehicleState measured = v.state();
    const Twist cmd = world_to_base(world_twist(v.time()), measured.pose[2]);
    v.command_joint_rates(kinematic_joint_rates(v.params(), measured.steer, cmd));
    v.step();
    const VehicleState s = v.state();
    if (s.time < 2.0) {
      integral = s.pose;  // after the start-up swing of the casters
      continue;
    }
    integral = integrate_twist(integral, cmd, v.dt());
    linear_sq += (s.twist - cmd).head<2>().squaredNorm();
    ++samples;
  }
  const double rms_linear = std::sqrt(linear_sq / samples);
  const double drift = (v.state().pose.head<2>() - integral.head<2>()).norm();
  RecordProperty("rms_linear_mm_s", std::to_string(1e3 * rms_linear));
  RecordProperty("drift_mm", std::to_string(1e3 * drift));
  EXPECT_LT(rms_linear, 1e-3);
  EXPECT_LT(drift, 5e-3);
}

// (3) kinetic energy summed body by body in Bullet = ½ ẋᵀ Λ_aug ẋ (core/README.md, Mass model), on
// a curved path
TEST(Vehicle, KineticEnergyMatchesTaskSpaceInertia) {
  for (const RobotParams& p : {paper_robot(), lopsided_robot()}) {
    Vehicle v(p);
    double worst = 0.0;
    auto twist = [](double t) { return Twist(0.3, 0.1 * std::sin(t), 0.4 * std::cos(0.5 * t)); };
    drive_kinematic(v, twist, 5.0, [&](const VehicleState& s, const Twist&) {
      if (s.time < 0.5) return;
      const double analytic = kinetic_energy(task_space_inertia(p, s.steer), s.twist);
      worst = std::max(worst, std::abs(v.kinetic_energy() - analytic) / analytic);
    });
    RecordProperty("worst_relative_energy_error_" + p.name, std::to_string(worst));
    EXPECT_LT(worst, 0.02) << p.name;
  }
}

// (4) the same commands give the same state, bit for bit, sequentially and interleaved
TEST(Vehicle, IsDeterministic) {
  const RobotParams p = paper_robot();
  auto twist = [](double t) { return Twist(0.3 * std::cos(t), 0.2 * std::sin(2 * t), 0.3); };
  auto run = [&] {
    Vehicle v(p, World{}, Pose2(0.5, 0.2, 0.1));
    drive_kinematic(v, twist, 2.0);
    return v.state_vector();
  };
  const std::vector<double> first = run();
  EXPECT_EQ(first, run());

  Vehicle a(p, World{}, Pose2(0.5, 0.2, 0.1)), b(p, World{}, Pose2(0.5, 0.2, 0.1));
  for (int k = 0; k < 2000; ++k) {
    for (Vehicle* v : {&a, &b}) {
      v->command_joint_rates(kinematic_joint_rates(p, v->state().steer, twist(v->time())));
      v->step();
    }
  }
  EXPECT_EQ(a.state_vector(), first);
  EXPECT_EQ(b.state_vector(), first);
  EXPECT_EQ(first.size(), 13u + 2u * 3u * p.geometry.count);  // 3 links per module
}

// (5) torque mode: τ = J_LPIᵀ Λ_aug ẍ_d from rest accelerates the base along ẍ_d
class TorqueMode : public ::testing::TestWithParam<Twist> {};

TEST_P(TorqueMode, AcceleratesTheBaseInTheDesiredDirection) {
  const Twist accel = GetParam();
  const RobotParams p = paper_robot();
  Vehicle v(p);
  const double duration = 0.2;
  while (v.time() < duration - 1e-9) {
    const ModuleVector steer = v.state().steer;
    const auto J_LPI = left_pseudo_inverse(augmented_inverse_jacobian(p, steer));
    ASSERT_TRUE(J_LPI.has_value());
    const JointVector tau = joint_torques(*J_LPI, task_space_inertia(p, steer) * accel);
    v.command_joint_torques(tau);
    v.step();
    EXPECT_EQ(v.mode(), ActuationMode::torque);
    EXPECT_TRUE(applied_joint_torques(v.state()).isApprox(tau, 1e-12));  // within the limits
  }
  const Twist reached = v.state().twist;
  const Twist expected = accel * duration;
  RecordProperty("reached", std::to_string(reached[0]) + " " + std::to_string(reached[1]) + " " +
                                std::to_string(reached[2]));
  // right direction and about the right size (the casters swing while it accelerates)
  EXPECT_GT(reached.dot(expected), 0.8 * expected.squaredNorm());
  EXPECT_LT((reached - expected).norm(), 0.2 * expected.norm());
}

INSTANTIATE_TEST_SUITE_P(Vehicle, TorqueMode,
                         ::testing::Values(Twist(0.5, 0.0, 0.0), Twist(0.0, 0.5, 0.0),
                                           Twist(0.3, -0.3, 0.0), Twist(0.0, 0.0, 1.0)));

// applied torques: what the motor did, with the sign of the joint's acceleration
TEST(Vehicle, VelocityModeReportsTheMotorTorque) {
  const RobotParams p = paper_robot();
  Vehicle v(p);
  v.command_joint_rates(kinematic_joint_rates(p, v.state().steer, Twist(0.3, 0.0, 0.0)));
  v.step();
  const VehicleState s = v.state();
  // module 0 rolls forward (+u = +x) and module 2 backward: saturated at the start
  EXPECT_NEAR(s.drive_torque[0], p.limits.drive_torque, 1e-9);
  EXPECT_NEAR(s.drive_torque[2], -p.limits.drive_torque, 1e-9);
  EXPECT_GT(s.drive_rate[0], 0.0);
  EXPECT_LT(s.drive_rate[2], 0.0);
}

// two wheels pulling against each other must slip, and the slip sensor shows it
TEST(Vehicle, InconsistentRatesShowUpAsSlip) {
  const RobotParams p = paper_robot();
  Vehicle v(p);
  JointVector q = JointVector::Zero(2 * p.geometry.count);
  // modules 1 (u = +y) and 3 (u = −y) roll apart; they carry the lighter share of the weight here,
  // so friction (0.9 N) is weaker than the drive (drive_torque / r)
  q[drive_index(1)] = 4.0;
  q[drive_index(3)] = 4.0;
  for (int k = 0; k < 200; ++k) {
    v.command_joint_rates(q);
    v.step();
  }
  const VehicleState s = v.state();
  for (int i : {1, 3}) {
    EXPECT_GT(s.slip_speed[i], 0.05) << "wheel " << i;
    EXPECT_NEAR(s.friction_force[i], 0.9 * s.normal_force[i], 0.05 * s.normal_force[i])
        << "wheel " << i;
  }
}

}  // namespace
}  // namespace omnicaster
