// Statics of the sprung model (core/README.md, Wheel loads), the controllers' gravity and rolling
// resistance feedforward, and the world's geometry, each against an independent check: force and
// moment balance, the compatibility of a rigid chassis on equal springs, explicit rotations.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "core/control/controllers.hpp"
#include "core/dynamics/mass_distribution.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/dynamics/suspension.hpp"
#include "core/dynamics/wheel_loads.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/model/world.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::deg;
using testing::paper_robot;
using testing::RandomRobots;

// Contact points C_i in {B}.
std::vector<Eigen::Vector2d> contacts(const RobotParams& p, const ModuleVector& steer) {
  std::vector<Eigen::Vector2d> c;
  for (int i = 0; i < p.geometry.count; ++i)
    c.push_back(contact_point(module_geometry(p, i), steer[i]));
  return c;
}

RobotParams asymmetric_robot() {
  RobotParams p = paper_robot(4);
  p.geometry.beta = {0.0, deg(80), deg(170), deg(260)};
  p.mass.chassis = 40.0;
  p.mass.chassis_offset = {0.1, -0.05};
  p.mass.com_height = 0.3;
  return p;
}

TEST(MassDistribution, AddsUpBodyByBody) {
  const RobotParams p = asymmetric_robot();
  const ModuleVector steer = parallel_steer(p, deg(30));
  const MassDistribution m = mass_distribution(p, steer);
  EXPECT_DOUBLE_EQ(m.sprung_mass, 4 * 50.0 + 40.0);
  EXPECT_DOUBLE_EQ(m.unsprung_mass, 1.0 * (1 + kForkMassFraction + kStrutMassFraction));
  EXPECT_DOUBLE_EQ(m.total_mass, m.sprung_mass + 4 * m.unsprung_mass);
  // the whole vehicle's centre, summed here point by point
  Eigen::Vector3d moment = 40.0 * Eigen::Vector3d(0.1, -0.05, 0.3);
  for (int i = 0; i < 4; ++i) {
    const double beta = p.geometry.beta[static_cast<std::size_t>(i)];
    moment += 50.0 * Eigen::Vector3d(0.325 * std::cos(beta), 0.325 * std::sin(beta), 0.3);
    const Eigen::Vector2d c = contact_point(module_geometry(p, i), steer[i]);
    moment += 1.0 * Eigen::Vector3d(c.x(), c.y(), 0.05);
    moment += 0.02 * Eigen::Vector3d(0.325 * std::cos(beta), 0.325 * std::sin(beta), 0.05);
  }
  EXPECT_TRUE(m.center_of_mass.isApprox(moment / m.total_mass, 1e-12));
  // without the suspension there is no strut
  RobotParams rigid = p;
  rigid.suspension.enabled = false;
  EXPECT_DOUBLE_EQ(mass_distribution(rigid, steer).strut_mass, 0.0);
}

TEST(Suspension, DefaultsSagOneCentimetreWithDampingRatio07) {
  const RobotParams p = paper_robot();
  const SuspensionSpring s = resolve_suspension(p);
  EXPECT_NEAR(s.sag, 0.01, 1e-12);
  EXPECT_NEAR(s.stiffness, 50.0 * kGravity / 0.01, 1e-9);
  EXPECT_NEAR(s.damping / (2 * std::sqrt(s.stiffness * 50.0)), 0.7, 1e-12);
  RobotParams q = p;
  q.suspension.stiffness = 20000.0;
  q.suspension.damping = 900.0;
  EXPECT_NEAR(resolve_suspension(q).sag, 50.0 * kGravity / 20000.0, 1e-12);
  EXPECT_EQ(resolve_suspension(q).damping, 900.0);
}

// At rest and accelerating: the loads balance the weight and the moments, and the springs'
// compressions (N − m_u g)/k lie on one plane over the contact points (a rigid chassis).
TEST(WheelLoads, BalanceTheVehicleAndFitARigidChassis) {
  RandomRobots random(11);
  for (int trial = 0; trial < 40; ++trial) {
    RobotParams p = random.robot();
    if (p.geometry.count < 3) continue;
    p.mass.com_height = random.uniform(0.05, 0.5);
    p.mass.chassis = random.uniform(0, 30);
    p.mass.chassis_offset = {random.uniform(-0.05, 0.05), random.uniform(-0.05, 0.05)};
    const ModuleVector steer = random.steer(p.geometry.count);
    const Eigen::Vector2d a(random.uniform(-1, 1), random.uniform(-1, 1));
    const Eigen::Vector3d g(random.uniform(-1, 1), random.uniform(-1, 1), -9.81);
    const ModuleVector N = wheel_loads(p, steer, a, g);
    const MassDistribution m = mass_distribution(p, steer);
    const std::vector<Eigen::Vector2d> c = contacts(p, steer);
    // force and moment balance of the whole vehicle (d'Alembert), about the floor under {B}
    const Eigen::Vector3d g_eff = g - Eigen::Vector3d(a.x(), a.y(), 0.0);
    double sum = 0;
    Eigen::Vector2d first = Eigen::Vector2d::Zero();
    for (int i = 0; i < p.geometry.count; ++i) {
      sum += N[i];
      first += N[i] * c[static_cast<std::size_t>(i)];
    }
    const Eigen::Vector3d G = m.center_of_mass;
    EXPECT_NEAR(sum, -m.total_mass * g_eff.z(), 1e-8);
    EXPECT_NEAR(first.x(), m.total_mass * (-G.x() * g_eff.z() + G.z() * g_eff.x()), 1e-8);
    EXPECT_NEAR(first.y(), m.total_mass * (-G.y() * g_eff.z() + G.z() * g_eff.y()), 1e-8);
    // compatibility: the compressions are an affine function of the contact points
    Eigen::MatrixXd A(p.geometry.count, 3);
    Eigen::VectorXd q(p.geometry.count);
    for (int i = 0; i < p.geometry.count; ++i) {
      A.row(i) << 1.0, c[static_cast<std::size_t>(i)].x(), c[static_cast<std::size_t>(i)].y();
      q[i] = N[i] + m.unsprung_mass * g_eff.z();  // k × compression
    }
    const Eigen::Vector3d plane = A.colPivHouseholderQr().solve(q);
    EXPECT_LT((A * plane - q).cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial;
  }
}

TEST(WheelLoads, SymmetricBaseAtRestLoadsEveryWheelAlike) {
  const RobotParams p = paper_robot();
  const ModuleVector N = wheel_loads(p, ModuleVector::Zero(4));  // radial: contacts symmetric
  const double weight = mass_distribution(p, ModuleVector::Zero(4)).total_mass * 9.81;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(N[i], weight / 4, 1e-9);
}

TEST(GravityCompensation, CancelsTheWeightsInPlanePart) {
  RandomRobots random(3);
  for (int trial = 0; trial < 20; ++trial) {
    const double roll = random.uniform(-0.3, 0.3), pitch = random.uniform(-0.3, 0.3);
    const double yaw = random.uniform(-3, 3);
    const Eigen::Vector2d com(random.uniform(-0.1, 0.1), random.uniform(-0.1, 0.1));
    const double mass = random.uniform(10, 300);
    // gravity in the chassis's frame by explicit rotation
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    const Eigen::Vector3d weight_B = R.transpose() * Eigen::Vector3d(0, 0, -mass * kGravity);
    const Wrench w = gravity_compensation(mass, com, roll, pitch);
    EXPECT_NEAR(w.x(), -weight_B.x(), 1e-9);
    EXPECT_NEAR(w.y(), -weight_B.y(), 1e-9);
    // its moment about the {B} origin: r × F with the force acting at the centre of mass
    EXPECT_NEAR(w.z(), com.x() * w.y() - com.y() * w.x(), 1e-9);
  }
  EXPECT_TRUE(gravity_compensation(100, Eigen::Vector2d(0.1, 0.2), 0, 0).isZero(0.0));
}

TEST(RollingResistanceCompensation, PushesEachWheelTheWayItRolls) {
  const RobotParams p = paper_robot();
  const ModuleVector steer = parallel_steer(p, 0.0);
  const ModuleVector loads = ModuleVector::Constant(4, 500.0);
  const JointVector forward =
      rolling_resistance_compensation(p, steer, loads, Twist(0.3, 0, 0), 0.01);
  const JointVector back =
      rolling_resistance_compensation(p, steer, loads, Twist(-0.3, 0, 0), 0.01);
  for (int i = 0; i < 4; ++i) {
    // 0.3 m/s is 6 rad/s: the smoothing has all but saturated
    EXPECT_NEAR(forward[drive_index(i)], 0.01 * 500.0 * 0.05, 1e-6);
    EXPECT_NEAR(back[drive_index(i)], -forward[drive_index(i)], 1e-12);
    EXPECT_EQ(forward[steer_index(i)], 0.0);
  }
  EXPECT_TRUE(rolling_resistance_compensation(p, steer, loads, Twist::Zero(), 0.01).isZero(0.0));
}

// ---- the world's geometry

TEST(World, RampProfileRisesAlongItsSlopes) {
  Obstacle ramp;
  ramp.kind = ObstacleKind::ramp;
  ramp.position = {4.5, 0.0};
  ramp.length = 3.0;
  ramp.top = 1.0;
  ramp.width = 1.6;
  ramp.height = 0.3;
  const double slope = 0.3 / 3.0;
  for (double x = 0.5; x < 8.5; x += 0.25) {
    double expected = 0;
    if (x >= 1.0 && x <= 4.0) expected = (x - 1.0) * slope;
    if (x > 4.0 && x < 5.0) expected = 0.3;
    if (x >= 5.0 && x <= 8.0) expected = (8.0 - x) * slope;
    EXPECT_NEAR(surface_height(ramp, Eigen::Vector2d(x, 0.3)), expected, 1e-12) << x;
  }
  EXPECT_EQ(surface_height(ramp, Eigen::Vector2d(4.5, 0.81)), 0.0);  // beside it
  // turned: the same profile along the yaw
  Obstacle turned = ramp;
  turned.position = {0, 4.5};
  turned.yaw = testing::kPi / 2;
  EXPECT_NEAR(surface_height(turned, Eigen::Vector2d(0.2, 2.5)), 1.5 * slope, 1e-12);
}

TEST(World, BumpIsAHalfCylinderAndPatchesSetTheFriction) {
  World w;
  Obstacle bump;
  bump.kind = ObstacleKind::bump;
  bump.position = {1, 1};
  bump.radius = 0.03;
  bump.length = 2;
  Obstacle wet;
  wet.kind = ObstacleKind::patch;
  wet.position = {3, 0};
  wet.size = {2, 2};
  wet.friction = 0.15;
  w.obstacles = {bump, wet};
  EXPECT_NEAR(surface_height(w, Eigen::Vector2d(1.0, 1.5)), 0.03, 1e-12);
  EXPECT_NEAR(surface_height(w, Eigen::Vector2d(1.018, 0.5)), 0.024, 1e-12);
  EXPECT_EQ(surface_height(w, Eigen::Vector2d(3.0, 0.0)), 0.0);  // a patch is floor
  EXPECT_EQ(friction_at(w, Eigen::Vector2d(3.9, -0.9)), 0.15);
  EXPECT_EQ(friction_at(w, Eigen::Vector2d(4.1, 0.0)), w.ground.friction);
  // near the start: the bump reaches within 1.5 m of the origin, the patch does not count
  EXPECT_EQ(obstacle_near(w, Eigen::Vector2d::Zero(), 1.5), std::optional<std::size_t>(0));
  EXPECT_EQ(obstacle_near(w, Eigen::Vector2d(3, 0), 0.5), std::nullopt);
}

TEST(World, ValidateNamesEveryNonPositiveField) {
  World w;
  Obstacle step;
  step.kind = ObstacleKind::step;
  step.size = {0.05, 2.0};
  step.height = 0.0;
  w.obstacles = {step};
  w.ground.friction = -1;
  const std::vector<ParamProblem> problems = validate(w);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].key, "ground.friction");
  EXPECT_EQ(problems[1].key, "obstacle[0].height");
}

}  // namespace
}  // namespace omnicaster
