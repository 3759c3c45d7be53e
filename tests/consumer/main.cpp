// A consumer of the installed libraries: the paper's kinematics from omnicaster::core checked
// by its identity J_LPI · J_aug⁻¹ = I, and the Bullet vehicle of omnicaster::sim driven straight
// ahead for a second, which must move it forward. Exit 0 when both hold.
#include <cmath>
#include <cstdio>

#include "core/kinematics/platform_kinematics.hpp"
#include "core/model/robot_params.hpp"
#include "sim/vehicle.hpp"

int main() {
  using namespace omnicaster;
  RobotParams params;  // the defaults: four modules, h = 0.325 m, r = 0.05 m, b = 0.02 m
  params.geometry.beta = polar_symmetric_angles(params.geometry.count, 0.0);
  const ModuleVector steer = parallel_steer(params, 0.0);
  const InverseJacobian inverse = augmented_inverse_jacobian(params, steer);
  const auto forward = left_pseudo_inverse(inverse);
  if (!forward) return 1;
  const double identity_error = (*forward * inverse - Eigen::Matrix3d::Identity()).norm();

  Vehicle vehicle(params, World{}, Pose2::Zero(), 1e-3);
  const Twist ahead(0.2, 0.0, 0.0);
  for (int k = 0; k < 1000; ++k) {
    // resolved-rate control at the measured steer angles (the casters turn into line)
    vehicle.command_joint_rates(inverse_kinematics(params, vehicle.state().steer, ahead));
    vehicle.step();
  }
  const double x = vehicle.state().pose.x();
  std::printf("J_LPI J^-1 - I: %.3g; driven 1 s at 0.2 m/s: x = %.4f m\n", identity_error, x);
  return identity_error < 1e-12 && std::abs(x - 0.2) < 0.03 ? 0 : 1;
}
