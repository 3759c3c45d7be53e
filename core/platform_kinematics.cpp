#include "core/platform_kinematics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "core/check.hpp"
#include "core/module_kinematics.hpp"
#include "core/se2.hpp"

namespace omnicaster {

InverseJacobian augmented_inverse_jacobian(const RobotParams& params, const ModuleVector& steer) {
  const int n = params.geometry.count;
  expect(steer.size() == n, "one steer angle per module");
  InverseJacobian Jinv(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    Jinv.middleRows<2>(2 * i) = reduced_inverse_jacobian(module_geometry(params, i), steer[i]);
  }
  return Jinv;
}

JointVector inverse_kinematics(const RobotParams& params, const ModuleVector& steer,
                               const Twist& twist) {
  return augmented_inverse_jacobian(params, steer) * twist;
}

std::optional<ForwardJacobian> left_pseudo_inverse(const InverseJacobian& inverse_jacobian) {
  const Eigen::Matrix3d gram = inverse_jacobian.transpose() * inverse_jacobian;
  // rank test on the Gram matrix: its eigenvalues are the squared singular values of J_aug⁻¹
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(gram, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  if (!(lambda[0] > 1e-12 * lambda[2])) return std::nullopt;
  const Eigen::LLT<Eigen::Matrix3d> llt(gram);
  return ForwardJacobian(llt.solve(inverse_jacobian.transpose()));
}

std::optional<ForwardKinematics> forward_kinematics(const InverseJacobian& inverse_jacobian,
                                                    const JointVector& joint_rates) {
  expect(joint_rates.size() == inverse_jacobian.rows(), "one rate per joint");
  const std::optional<ForwardJacobian> lpi = left_pseudo_inverse(inverse_jacobian);
  if (!lpi) return std::nullopt;
  ForwardKinematics fk;
  fk.twist = *lpi * joint_rates;
  fk.residual = joint_rates - inverse_jacobian * fk.twist;
  const int n = static_cast<int>(joint_rates.size()) / 2;
  fk.module_residual.resize(n);
  for (int i = 0; i < n; ++i) fk.module_residual[i] = fk.residual.segment<2>(2 * i).norm();
  fk.residual_norm = fk.residual.norm();
  return fk;
}

double contact_point_spread(const RobotParams& params, const ModuleVector& steer) {
  double spread = 0.0;
  for (int i = 0; i < params.geometry.count; ++i) {
    const Eigen::Vector2d ci = contact_point(module_geometry(params, i), steer[i]);
    for (int j = i + 1; j < params.geometry.count; ++j) {
      spread = std::max(spread, (ci - contact_point(module_geometry(params, j), steer[j])).norm());
    }
  }
  return spread;
}

ModuleVector parallel_steer(const RobotParams& params, double common_heading) {
  ModuleVector steer(params.geometry.count);
  for (int i = 0; i < params.geometry.count; ++i) {
    steer[i] = wrap_angle(common_heading - params.geometry.beta[static_cast<std::size_t>(i)]);
  }
  return steer;
}

}  // namespace omnicaster
