#include "core/estimation/fault_isolation.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/check.hpp"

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

std::optional<ModuleVector> leave_one_out_internal_forces(const ContactForceMaps& maps,
                                                          const ContactForces& forces) {
  // the same least squares: f against the range of Wᵀ, whose residual is f's internal part
  // (I − W⁺W) f, of all modules but k
  return leave_one_out_residuals(maps.W.transpose(), forces);
}

std::optional<int> suspect_module(const ModuleVector& leave_one_out_rms, double full_rms,
                                  double floor) {
  const int n = static_cast<int>(leave_one_out_rms.size());
  if (n < 3 || !(full_rms > floor) || !leave_one_out_rms.allFinite()) return std::nullopt;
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

namespace {

// How far the suspect stands out: its removal's RMS over the next-lowest (smaller is clearer).
double margin(const ModuleVector& leave_one_out_rms, int suspect) {
  double next = std::numeric_limits<double>::infinity();
  for (int k = 0; k < leave_one_out_rms.size(); ++k) {
    if (k != suspect) next = std::min(next, leave_one_out_rms[k]);
  }
  return leave_one_out_rms[suspect] / next;
}

}  // namespace

std::optional<int> suspect_module(const IsolationEvidence& e) {
  // a drive fault shows in the rates; a steering fault under rate servos in the forces (each
  // joint follows its command); the slip that a fight causes can single out a healthy wheel in
  // one of them for a while, so where the two disagree the clearer one is believed
  const auto by_rates = suspect_module(e.rate_rms, e.rate_full_rms, kRateIsolationFloor);
  const auto by_forces = suspect_module(e.force_rms, e.force_full_rms, kForceIsolationFloor);
  if (!by_rates || !by_forces || by_rates == by_forces) return by_rates ? by_rates : by_forces;
  return margin(e.rate_rms, *by_rates) <= margin(e.force_rms, *by_forces) ? by_rates : by_forces;
}

}  // namespace omnicaster
