#include "core/kinematics/platform_kinematics.hpp"

#include <Eigen/Cholesky>

#include "core/base/check.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "core/math/se2.hpp"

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
  const int n = params.geometry.count;
  expect(steer.size() == n, "one steer angle per module");
  JointVector rates(2 * n);
  for (int i = 0; i < n; ++i) {
    const ModuleRates q = module_rates(module_geometry(params, i), steer[i], twist);
    rates[drive_index(i)] = q.drive_rate;
    rates[steer_index(i)] = q.steer_rate;
  }
  return rates;
}

namespace {

// Cholesky factor of the Gram matrix J_aug⁻ᵀ J_aug⁻¹ (3×3), empty when J_aug⁻¹ is rank deficient:
// a pivot below 1e-12 of the largest diagonal entry (squared singular values, so ~1e-6 in σ).
std::optional<Eigen::LLT<Eigen::Matrix3d>> gram_factor(const InverseJacobian& inverse_jacobian) {
  const Eigen::Matrix3d gram = inverse_jacobian.transpose().lazyProduct(inverse_jacobian);
  Eigen::LLT<Eigen::Matrix3d> llt(gram);
  const Eigen::Vector3d pivots = llt.matrixLLT().diagonal().cwiseAbs2();
  if (llt.info() != Eigen::Success || !(pivots.minCoeff() > 1e-12 * gram.diagonal().maxCoeff())) {
    return std::nullopt;
  }
  return llt;
}

}  // namespace

std::optional<ForwardJacobian> left_pseudo_inverse(const InverseJacobian& inverse_jacobian) {
  const auto llt = gram_factor(inverse_jacobian);
  if (!llt) return std::nullopt;
  return ForwardJacobian(llt->solve(inverse_jacobian.transpose()));
}

std::optional<ForwardKinematics> forward_kinematics(const InverseJacobian& inverse_jacobian,
                                                    const JointVector& joint_rates) {
  expect(joint_rates.size() == inverse_jacobian.rows(), "one rate per joint");
  const auto llt = gram_factor(inverse_jacobian);
  if (!llt) return std::nullopt;
  ForwardKinematics fk;
  // normal equations: (J_aug⁻ᵀ J_aug⁻¹) ẋ̂ = J_aug⁻ᵀ q̇, i.e. ẋ̂ = J_LPI q̇ without forming J_LPI
  fk.twist = llt->solve(inverse_jacobian.transpose().lazyProduct(joint_rates));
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
