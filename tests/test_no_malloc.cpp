// The hot paths run without heap allocation: fixed-capacity Eigen types for N ≤ 8.
// core is compiled with EIGEN_RUNTIME_NO_MALLOC, so Eigen asserts on any allocation here.
#include <gtest/gtest.h>

#include "core/controllers.hpp"
#include "core/ellipses.hpp"
#include "core/platform_kinematics.hpp"
#include "core/sweeps.hpp"
#include "robots_for_tests.hpp"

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
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(fk.has_value());
  EXPECT_EQ(tau.size(), 16);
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
