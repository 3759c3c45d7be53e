#include "core/fault_isolation.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "core/check.hpp"

namespace omnicaster {

std::optional<ModuleVector> leave_one_out_residuals(const InverseJacobian& inverse_jacobian,
                                                    const JointVector& joint_rates) {
  const int n = static_cast<int>(inverse_jacobian.rows()) / 2;
  expect(joint_rates.size() == inverse_jacobian.rows(), "one rate per joint");
  if (n < 3) return std::nullopt;
  // the normal equations of all modules, then of all but k by taking k's rows out
  const Eigen::Matrix3d gram = inverse_jacobian.transpose() * inverse_jacobian;
  const Eigen::Vector3d moment = inverse_jacobian.transpose() * joint_rates;
  ModuleVector residuals(n);
  for (int k = 0; k < n; ++k) {
    const Eigen::Matrix<double, 2, 3> rows_k = inverse_jacobian.middleRows<2>(2 * k);
    const Eigen::Vector2d rates_k = joint_rates.segment<2>(2 * k);
    const Eigen::Matrix3d gram_k = gram - rows_k.transpose() * rows_k;
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(gram_k);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive() ||
        !(ldlt.vectorD().minCoeff() > 1e-12 * gram_k.diagonal().maxCoeff())) {
      return std::nullopt;
    }
    const Eigen::Vector3d twist = ldlt.solve(moment - rows_k.transpose() * rates_k);
    const JointVector residual = joint_rates - inverse_jacobian * twist;
    residuals[k] =
        std::sqrt(std::max(0.0, residual.squaredNorm() - residual.segment<2>(2 * k).squaredNorm()));
  }
  return residuals;
}

std::optional<int> suspect_module(const ModuleVector& leave_one_out_rms, double full_rms) {
  const int n = static_cast<int>(leave_one_out_rms.size());
  if (n < 3 || !(full_rms > kIsolationFloor) || !leave_one_out_rms.allFinite()) return std::nullopt;
  int best = 0;
  for (int k = 1; k < n; ++k) {
    if (leave_one_out_rms[k] < leave_one_out_rms[best]) best = k;
  }
  for (int k = 0; k < n; ++k) {
    if (k != best && !(leave_one_out_rms[best] < kIsolationRatio * leave_one_out_rms[k])) {
      return std::nullopt;
    }
  }
  return best;
}

}  // namespace omnicaster
