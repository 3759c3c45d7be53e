// The hot paths run without heap allocation: fixed-capacity Eigen types for N ≤ 8.
// core is compiled with EIGEN_RUNTIME_NO_MALLOC, so Eigen asserts on any allocation here.
#include <gtest/gtest.h>

#include "core/analyses/ellipses.hpp"
#include "core/analyses/sweeps.hpp"
#include "core/control/controllers.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/estimation/fault_isolation.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "core must be compiled with EIGEN_RUNTIME_NO_MALLOC for this test to mean anything"
#endif

TEST(NoMalloc, HotPathsDoNotAllocate) {
  const RobotParams p = testing::paper_robot(8);
  const ModuleVector steer = parallel_steer(p, 0.3);
  const Twist twist(0.2, 0.1, 0.3);
  Eigen::internal::set_is_malloc_allowed(false);
  const JointVector q = inverse_kinematics(p, steer, twist);
  const InverseJacobian Jinv = augmented_inverse_jacobian(p, steer);
  const auto fk = forward_kinematics(Jinv, q);
  const TaskSpaceAnalysis analysis = analyze_task_space(p, steer);
  const JointVector tau =
      joint_torques(*left_pseudo_inverse(Jinv), analysis.inertias.task_space * twist);
  // the internal forces and the fault isolation (core/dynamics/internal_forces,
  // core/estimation/fault_isolation)
  const auto maps = contact_force_maps(p, steer);
  const TensionVector rates_of_members = elongation_rates(*maps, q);
  const JointVector zero_internal = distribute_torques(*maps, Wrench(10, 5, 1), -rates_of_members);
  const ContactForces f = contact_forces(*maps, zero_internal);
  const TensionVector t = truss_tensions(*maps, f);
  const TensionVector t_of_torques = torque_tensions(*maps, zero_internal);
  const double internal = internal_force_norm(*maps, f);
  const auto by_rates = leave_one_out_residuals(Jinv, q);
  const auto by_forces = leave_one_out_internal_forces(*maps, f);
  const auto suspect = suspect_module(IsolationEvidence{*by_rates, 0.0, *by_forces, internal});
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(fk.has_value());
  EXPECT_EQ(tau.size(), 16);
  EXPECT_EQ(t.size(), 13);
  EXPECT_LT((t - t_of_torques).norm(), 1e-6);
  EXPECT_EQ(by_rates->size(), 8);
  EXPECT_FALSE(suspect.has_value());
}

TEST(NoMalloc, TheCheckIsLive) {
  // an allocation while forbidden must trip Eigen's assertion: proves the test above can fail
  EXPECT_DEATH(
      {
        Eigen::internal::set_is_malloc_allowed(false);
        Eigen::MatrixXd m(50, 50);
        m.setZero();
      },
      "heap allocation");
}

}  // namespace
}  // namespace omnicaster
