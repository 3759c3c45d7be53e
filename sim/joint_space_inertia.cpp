#include "sim/joint_space_inertia.hpp"

#include <stdexcept>

namespace omnicaster::sim_detail {

JointSpaceInertia::JointSpaceInertia(btMultiBody* body, const std::vector<int>& links,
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
  if (size_ > kMaxVelocities) throw std::invalid_argument("JointSpaceInertia: too many joints");
  response_.assign(dofs_.size() * static_cast<std::size_t>(size_), 0.0);
  correction_.assign(static_cast<std::size_t>(size_), 0.0);
  column_ = Velocities::Zero(size_);
}

void JointSpaceInertia::solve(int first) {
  // L y = x (x zero before `first`), then Lᵀ z = y; L's columns are contiguous
  const MassMatrix& l = factor_.matrixLLT();
  for (int i = first; i < size_; ++i) {
    double sum = column_[i];
    for (int j = first; j < i; ++j) sum -= l(i, j) * column_[j];
    column_[i] = sum / l(i, i);
  }
  for (int i = size_ - 1; i >= 0; --i) {
    double sum = column_[i];
    for (int j = i + 1; j < size_; ++j) sum -= l(j, i) * column_[j];
    column_[i] = sum / l(i, i);
  }
}

void JointSpaceInertia::begin_step() {
  const btScalar* v = body_->getVelocityVector();
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    start_rates_[static_cast<Eigen::Index>(k)] = v[6 + dofs_[k]];
  }
  pending_ = true;
  prepared_ = false;
}

void JointSpaceInertia::prepare_step() {
  if (!pending_) return;
  pending_ = false;
  mass_matrix(*body_, mass_);
  factor_.compute(mass_);
  if (factor_.info() != Eigen::Success) {
    throw std::runtime_error("the vehicle's mass matrix is not positive definite");
  }
  prepared_ = true;
  if (dofs_.empty()) return;

  // M⁻¹E from the factor, and S
  const auto k = static_cast<Eigen::Index>(dofs_.size());
  Matrix mobility(k, k);  // EᵀM⁻¹E
  for (Eigen::Index a = 0; a < k; ++a) {
    column_.setZero();
    column_[6 + dofs_[static_cast<std::size_t>(a)]] = 1.0;
    solve(6 + dofs_[static_cast<std::size_t>(a)]);
    btScalar* response = &response_[static_cast<std::size_t>(a * size_)];
    for (int i = 0; i < size_; ++i) response[i] = column_[i];
    for (Eigen::Index b = 0; b < k; ++b)
      mobility(b, a) = column_[6 + dofs_[static_cast<std::size_t>(b)]];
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

void JointSpaceInertia::response(const btScalar* jacobian, btScalar* out) {
  if (!prepared_) throw std::logic_error("JointSpaceInertia::response before prepare_step");
  int first = 0;  // the Jacobian's first non-zero
  while (first < size_ && jacobian[first] == 0) ++first;
  for (int i = 0; i < size_; ++i) column_[i] = jacobian[i];
  solve(first);
  for (int i = 0; i < size_; ++i) out[i] = column_[i];
  if (!dofs_.empty()) project(out);
}

void JointSpaceInertia::subtract_responses(btScalar* delta) const {
  for (Eigen::Index a = 0; a < weights_.size(); ++a) {
    const btScalar* column = &response_[static_cast<std::size_t>(a * size_)];
    for (int i = 0; i < size_; ++i) delta[i] -= column[i] * weights_[a];
  }
}

void JointSpaceInertia::project(btScalar* delta) {
  for (Eigen::Index a = 0; a < selected_.size(); ++a) {
    selected_[a] = delta[6 + dofs_[static_cast<std::size_t>(a)]];
  }
  weights_ = coupling_ * selected_;
  subtract_responses(delta);
}
void JointSpaceInertia::correct_rows(btMultiBodyJacobianData& data,
                                     std::initializer_list<btMultiBodyConstraintArray*> rows,
                                     const btMultiBodyConstraintArray& exact) {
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
  // that part of its sum the same way, in the solver's copy and in the multibody's; the part
  // applied through the exact rows' responses stays
  btScalar* applied = &data.m_deltaVelocities[body_->getCompanionId()];
  column_.setZero();  // the exact rows' part
  for (int c = 0; c < exact.size(); ++c) {
    const btMultiBodySolverConstraint& row = exact[c];
    if (row.m_multiBodyA != body_ || row.m_appliedImpulse == 0) continue;
    const btScalar* response = &data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex];
    for (int i = 0; i < size_; ++i) column_[i] += row.m_appliedImpulse * response[i];
  }
  for (int i = 0; i < size_; ++i) {
    correction_[static_cast<std::size_t>(i)] = applied[i];
    applied[i] -= column_[i];
  }
  project(applied);
  for (int i = 0; i < size_; ++i) {
    applied[i] += column_[i];
    correction_[static_cast<std::size_t>(i)] =
        applied[i] - correction_[static_cast<std::size_t>(i)];
  }
  body_->applyDeltaVeeMultiDof2(correction_.data(), 1.0);
}

double JointSpaceInertia::kinetic_energy() const {
  const btScalar* v = body_->getVelocityVector();
  double energy = 0.0;
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    energy += 0.5 * inertia_[static_cast<Eigen::Index>(k)] * v[6 + dofs_[k]] * v[6 + dofs_[k]];
  }
  return energy;
}

}  // namespace omnicaster::sim_detail
