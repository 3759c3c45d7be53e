// The leave-one-module-out residuals and the suspect (core/estimation/fault_isolation), against
// fits done here another way: each removal as its own least squares over the remaining rows (a QR
// solve, not the downdated normal equations of the code), and each force removal as the internal
// force of a base built without that module.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/dynamics/internal_forces.hpp"
#include "core/estimation/fault_isolation.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::paper_robot;
using testing::RandomRobots;

// The residual of the rows of every module but k, fitted by QR.
double residual_without(const InverseJacobian& rows, const JointVector& values, int k) {
  const int n = static_cast<int>(rows.rows()) / 2;
  Eigen::MatrixXd a(2 * (n - 1), 3);
  Eigen::VectorXd b(2 * (n - 1));
  for (int i = 0, r = 0; i < n; ++i) {
    if (i == k) continue;
    a.middleRows(2 * r, 2) = rows.middleRows(2 * i, 2);
    b.segment(2 * r, 2) = values.segment(2 * i, 2);
    ++r;
  }
  const Eigen::Vector3d fit = a.colPivHouseholderQr().solve(b);
  return (b - a * fit).norm();
}

TEST(LeaveOneOut, ConsistentRatesLeaveNothingAndEachRemovalIsItsOwnFit) {
  RandomRobots random(11);
  for (int trial = 0; trial < 40; ++trial) {
    RobotParams p = random.robot();
    if (p.geometry.count < 3) continue;
    const ModuleVector steer = random.steer(p.geometry.count);
    const InverseJacobian jinv = augmented_inverse_jacobian(p, steer);
    const Twist twist(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-2, 2));
    JointVector rates = jinv * twist;
    const auto clean = leave_one_out_residuals(jinv, rates);
    ASSERT_TRUE(clean.has_value());
    EXPECT_LT(clean->maxCoeff(), 1e-9);
    // one module's rates off: only its removal leaves the rest consistent
    const int k = trial % p.geometry.count;
    rates.segment<2>(2 * k) += Eigen::Vector2d(random.uniform(0.5, 1), random.uniform(-1, 1));
    const auto faulty = leave_one_out_residuals(jinv, rates);
    ASSERT_TRUE(faulty.has_value());
    for (int i = 0; i < p.geometry.count; ++i) {
      EXPECT_NEAR((*faulty)[i], residual_without(jinv, rates, i), 1e-9) << "module " << i;
      if (i != k) {
        EXPECT_GT((*faulty)[i], 1e-3);
      }
    }
    EXPECT_LT((*faulty)[k], 1e-9);
  }
}

TEST(LeaveOneOut, ForcesWithoutModuleKAreTheInternalForceOfTheBaseWithoutIt) {
  RandomRobots random(12);
  for (int trial = 0; trial < 30; ++trial) {
    const RobotParams p = random.robot();
    const int n = p.geometry.count;
    if (n < 3) continue;
    const ModuleVector steer = random.steer(n);
    const auto maps = contact_force_maps(p, steer);
    ASSERT_TRUE(maps.has_value());
    ContactForces f(2 * n);
    for (int j = 0; j < 2 * n; ++j) f[j] = random.uniform(-100, 100);
    const auto residuals = leave_one_out_internal_forces(*maps, f);
    ASSERT_TRUE(residuals.has_value());
    for (int k = 0; k < n; ++k) {
      // the same contact points, one module fewer
      RobotParams without = p;
      without.geometry.count = n - 1;
      ModuleVector steer_without(n - 1);
      ContactForces f_without(2 * (n - 1));
      for (int i = 0, r = 0; i < n; ++i) {
        if (i == k) continue;
        without.geometry.beta[static_cast<std::size_t>(r)] =
            p.geometry.beta[static_cast<std::size_t>(i)];
        steer_without[r] = steer[i];
        f_without.segment<2>(2 * r) = f.segment<2>(2 * i);
        ++r;
      }
      const auto sub = contact_force_maps(without, steer_without);
      ASSERT_TRUE(sub.has_value());
      EXPECT_NEAR((*residuals)[k], internal_force_norm(*sub, f_without), 1e-7) << "module " << k;
    }
  }
}

TEST(LeaveOneOut, TwoModulesCannotBeChecked) {
  const RobotParams p = paper_robot(2);
  const ModuleVector steer = ModuleVector::Zero(2);
  const InverseJacobian jinv = augmented_inverse_jacobian(p, steer);
  EXPECT_FALSE(leave_one_out_residuals(jinv, jinv * Twist(0.1, 0, 0)).has_value());
  const auto maps = contact_force_maps(p, steer);
  ASSERT_TRUE(maps.has_value());
  EXPECT_FALSE(leave_one_out_internal_forces(*maps, ContactForces::Ones(4)).has_value());
}

TEST(Suspect, OneModuleMustStandOutAboveTheFloor) {
  ModuleVector rms(4);
  rms << 0.20, 0.01, 0.22, 0.19;
  EXPECT_EQ(suspect_module(rms, 0.25, kRateIsolationFloor), 1);
  // nothing wrong enough to name
  EXPECT_FALSE(suspect_module(rms, 0.5 * kRateIsolationFloor, kRateIsolationFloor).has_value());
  // two modules alike: neither stands out against the other
  rms << 0.20, 0.01, 0.015, 0.19;
  EXPECT_FALSE(suspect_module(rms, 0.25, kRateIsolationFloor).has_value());
  // just inside and just outside the ratio
  rms << 0.20, 0.19 * kIsolationRatio * 0.99, 0.22, 0.19;
  EXPECT_EQ(suspect_module(rms, 0.25, kRateIsolationFloor), 1);
  rms << 0.20, 0.19 * kIsolationRatio * 1.01, 0.22, 0.19;
  EXPECT_FALSE(suspect_module(rms, 0.25, kRateIsolationFloor).has_value());
  EXPECT_FALSE(suspect_module(ModuleVector::Constant(2, 1.0), 1.0, 0.0).has_value());
}

TEST(Suspect, RatesAndForcesAreAskedEachAndTheClearerWins) {
  ModuleVector rates(3), forces(3);
  const double fr = kRateIsolationFloor, ff = kForceIsolationFloor;
  // a drive fault: the rates name module 2, the forces no one
  rates << 10 * fr, 10 * fr, 0.5 * fr;
  forces << ff, ff, 0.8 * ff;
  EXPECT_EQ(suspect_module(IsolationEvidence{rates, 10 * fr, forces, 0.9 * ff}), 2);
  // a steering fault under rate servos: the rates agree, the fight names module 1
  rates << 0.7 * fr, 0.7 * fr, 0.7 * fr;
  forces << 5 * ff, ff, 5 * ff;
  EXPECT_EQ(suspect_module(IsolationEvidence{rates, 2 * fr, forces, 6 * ff}), 1);
  // they disagree: the rates' suspect at 0.4 of the next, the forces' at 0.2
  rates << 0.4 * fr, fr, fr;
  forces << 5 * ff, ff, 5 * ff;
  EXPECT_EQ(suspect_module(IsolationEvidence{rates, 2 * fr, forces, 6 * ff}), 1);
  forces << 5 * ff, 0.45 * 5 * ff, 5 * ff;
  EXPECT_EQ(suspect_module(IsolationEvidence{rates, 2 * fr, forces, 6 * ff}), 0);
  // neither above its floor: nobody
  EXPECT_FALSE(suspect_module(IsolationEvidence{rates, 0.9 * fr, forces, 0.9 * ff}).has_value());
}

}  // namespace
}  // namespace omnicaster
