#include "sim/joint_armature.hpp"

#include <Eigen/Cholesky>

namespace omnicaster::sim_detail {

JointArmature::JointArmature(btMultiBody* body, const std::vector<int>& links,
                             const std::vector<double>& inertias)
    : body_(body) {
  std::vector<double> kept;
  for (std::size_t k = 0; k < links.size(); ++k) {
    if (!(inertias[k] > 0.0)) continue;
    dofs_.push_back(body->getLink(links[k]).m_dofOffset);
    kept.push_back(inertias[k]);
  }
  const auto k = static_cast<Eigen::Index>(kept.size());
  inertia_ = Eigen::Map<const Eigen::VectorXd>(kept.data(), k);
  start_rates_ = Vector::Zero(k);
  selected_ = Vector::Zero(k);
  weights_ = Vector::Zero(k);
  size_ = 6 + body->getNumDofs();
  response_.assign(dofs_.size() * static_cast<std::size_t>(size_), 0.0);
  unit_.assign(static_cast<std::size_t>(size_), 0.0);
  correction_.assign(static_cast<std::size_t>(size_), 0.0);
}

void JointArmature::begin_step() {
  const btScalar* v = body_->getVelocityVector();
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    start_rates_[static_cast<Eigen::Index>(k)] = v[6 + dofs_[k]];
  }
  free_motion_pending_ = !dofs_.empty();
}

void JointArmature::correct_free_motion() {
  if (!free_motion_pending_) return;
  free_motion_pending_ = false;
  const auto k = static_cast<Eigen::Index>(dofs_.size());
  // M⁻¹E from the articulated-body factors of this step's free motion, and S
  Matrix mobility(k, k);  // EᵀM⁻¹E
  for (Eigen::Index a = 0; a < k; ++a) {
    unit_.assign(unit_.size(), 0.0);
    unit_[static_cast<std::size_t>(6 + dofs_[static_cast<std::size_t>(a)])] = 1.0;
    btScalar* column = &response_[static_cast<std::size_t>(a * size_)];
    body_->calcAccelerationDeltasMultiDof(unit_.data(), column, scratch_r_, scratch_v_);
    for (Eigen::Index b = 0; b < k; ++b)
      mobility(b, a) = column[6 + dofs_[static_cast<std::size_t>(b)]];
  }
  mobility.diagonal() += inertia_.cwiseInverse();
  coupling_ = mobility.ldlt().solve(Matrix::Identity(k, k));

  // the free motion changed the rates by u = M⁻¹ h f; with the armature it is
  // (M + E X Eᵀ)⁻¹ h f = u − M⁻¹E S Eᵀu, and Eᵀu is the armature joints' change
  const btScalar* v = body_->getVelocityVector();
  for (Eigen::Index a = 0; a < k; ++a) {
    selected_[a] = v[6 + dofs_[static_cast<std::size_t>(a)]] - start_rates_[a];
  }
  weights_ = coupling_ * selected_;
  correction_.assign(correction_.size(), 0.0);
  subtract_responses(correction_.data());
  body_->applyDeltaVeeMultiDof(correction_.data(), 1.0);
}

void JointArmature::subtract_responses(btScalar* delta) const {
  for (Eigen::Index a = 0; a < weights_.size(); ++a) {
    const btScalar* column = &response_[static_cast<std::size_t>(a * size_)];
    for (int i = 0; i < size_; ++i) delta[i] -= column[i] * weights_[a];
  }
}

void JointArmature::project(btScalar* delta) {
  for (Eigen::Index a = 0; a < selected_.size(); ++a) {
    selected_[a] = delta[6 + dofs_[static_cast<std::size_t>(a)]];
  }
  weights_ = coupling_ * selected_;
  subtract_responses(delta);
}

void JointArmature::correct_rows(btMultiBodyJacobianData& data,
                                 std::initializer_list<btMultiBodyConstraintArray*> rows) {
  if (dofs_.empty() || body_->getCompanionId() < 0) return;
  // every row on this body: its unit response r → r − M⁻¹E S Eᵀ r, its effective mass from the
  // new J r, its right-hand side (a velocity error times that mass) and CFM rescaled
  for (btMultiBodyConstraintArray* array : rows) {
    for (int c = 0; c < array->size(); ++c) {
      btMultiBodySolverConstraint& row = (*array)[c];
      const bool on_a = row.m_multiBodyA == body_;
      const bool on_b = row.m_multiBodyB == body_;
      if (on_a == on_b) continue;  // not ours (or on ours twice: none of this vehicle's rows)
      const int index = on_a ? row.m_jacAindex : row.m_jacBindex;
      btScalar* response = &data.m_deltaVelocitiesUnitImpulse[index];
      const btScalar* jacobian = &data.m_jacobians[index];
      if (!(row.m_jacDiagABInv > 0)) continue;
      const double softness = row.m_cfm / row.m_jacDiagABInv;  // the row's raw CFM
      project(response);
      double effective = softness;
      for (int i = 0; i < size_; ++i) effective += jacobian[i] * response[i];
      if (!(effective > SIMD_EPSILON)) continue;
      const double scale = (1.0 / effective) / row.m_jacDiagABInv;
      row.m_jacDiagABInv = 1.0 / effective;
      row.m_rhs *= scale;
      row.m_rhsPenetration *= scale;
      row.m_cfm = softness * row.m_jacDiagABInv;
    }
  }
  // what the setup's warm start applied through the old responses is linear in them: project
  // its sum the same way, in the solver's copy and in the multibody's
  btScalar* applied = &data.m_deltaVelocities[body_->getCompanionId()];
  for (int i = 0; i < size_; ++i) correction_[static_cast<std::size_t>(i)] = applied[i];
  project(applied);
  for (int i = 0; i < size_; ++i) {
    correction_[static_cast<std::size_t>(i)] =
        applied[i] - correction_[static_cast<std::size_t>(i)];
  }
  body_->applyDeltaVeeMultiDof2(correction_.data(), 1.0);
}

double JointArmature::kinetic_energy() const {
  const btScalar* v = body_->getVelocityVector();
  double energy = 0.0;
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    energy += 0.5 * inertia_[static_cast<Eigen::Index>(k)] * v[6 + dofs_[k]] * v[6 + dofs_[k]];
  }
  return energy;
}

}  // namespace omnicaster::sim_detail
