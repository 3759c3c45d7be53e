#include "sim/joint_space_inertia.hpp"

#include "sim/eigen_from_bullet.hpp"

#include <stdexcept>

#include <Eigen/Geometry>

namespace omnicaster::sim_detail {

JointSpaceInertia::JointSpaceInertia(btMultiBody* body, const std::vector<int>& links,
                                     const std::vector<double>& inertias)
    : body_(body) {
  for (std::size_t k = 0; k < links.size(); ++k) {
    if (!(inertias[k] > 0.0)) continue;
    dofs_.push_back(body->getLink(links[k]).m_dofOffset);
    inertia_.push_back(inertias[k]);
  }
  size_ = 6 + body->getNumDofs();
  if (size_ > kMaxVelocities || body->getNumLinks() > kMaxLinks) {
    throw std::invalid_argument("JointSpaceInertia: too many joints");
  }
  start_ = Velocities::Zero(size_);
  free_motion_ = Velocities::Zero(size_);
  column_ = Velocities::Zero(size_);
  find_modules();
}

void JointSpaceInertia::find_modules() {
  // a link's module: the child of the base it hangs from; its dofs must be contiguous
  std::array<int, kMaxLinks> root{};
  int last_root = -1;  // the last module's
  for (int k = 0; k < body_->getNumLinks(); ++k) {
    const int parent = body_->getParent(k);
    root[static_cast<std::size_t>(k)] = parent < 0 ? k : root[static_cast<std::size_t>(parent)];
    if (body_->getLink(k).m_dofCount == 0) continue;
    const int dof = 6 + body_->getLink(k).m_dofOffset;
    const bool same = root[static_cast<std::size_t>(k)] == last_root;
    if (!same) {
      for (int m = 0; m < modules_; ++m) {
        if (module_root_[static_cast<std::size_t>(m)] == root[static_cast<std::size_t>(k)]) {
          throw std::invalid_argument("JointSpaceInertia: a module's links must follow each other");
        }
      }
      if (modules_ == kMaxModules)
        throw std::invalid_argument("JointSpaceInertia: too many modules");
      module_first_[static_cast<std::size_t>(modules_)] = dof;
      module_size_[static_cast<std::size_t>(modules_)] = 0;
      last_root = root[static_cast<std::size_t>(k)];
      module_root_[static_cast<std::size_t>(modules_)] = last_root;
      ++modules_;
    }
    const auto m = static_cast<std::size_t>(modules_ - 1);
    if (dof != module_first_[m] + module_size_[m] || module_size_[m] == kMaxModuleDofs) {
      throw std::invalid_argument("JointSpaceInertia: a module's joints must follow each other");
    }
    ++module_size_[m];
  }
}

void JointSpaceInertia::solve() {
  // x_base = S⁻¹ (f_base − Σ W_i f_i), then x_i = A_i⁻¹ f_i − W_iᵀ x_base
  double* x = column_.data();
  Vector6 base = Eigen::Map<const Vector6>(x);
  std::array<ModuleVector, kMaxModules> force;
  for (int m = 0; m < modules_; ++m) {
    const auto i = static_cast<std::size_t>(m);
    force[i].setZero();
    for (int d = 0; d < module_size_[i]; ++d) force[i][d] = x[module_first_[i] + d];
    if ((force[i].array() != 0.0).any()) base.noalias() -= weighted_[i] * force[i];
  }
  const Vector6 base_rate = schur_inverse_ * base;
  Eigen::Map<Vector6>{x} = base_rate;
  for (int m = 0; m < modules_; ++m) {
    const auto i = static_cast<std::size_t>(m);
    const ModuleVector rate = block_inverse_[i] * force[i] - weighted_[i].transpose() * base_rate;
    for (int d = 0; d < module_size_[i]; ++d) x[module_first_[i] + d] = rate[d];
  }
}

void JointSpaceInertia::begin_step() {
  const btScalar* v = body_->getVelocityVector();
  for (int i = 0; i < size_; ++i) start_[i] = v[i];
  pending_ = true;
  prepared_ = false;
}

void JointSpaceInertia::prepare_step() {
  if (!pending_) return;
  pending_ = false;
  mass_matrix(*body_, mass_, motions_);
  // M̃ = M + E X Eᵀ
  with_rotors_ = mass_;
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    with_rotors_(6 + dofs_[k], 6 + dofs_[k]) += inertia_[k];
  }
  // the block arrow's factors (each module's block a 3 × 3, padded with the identity)
  Matrix6 schur = with_rotors_.topLeftCorner<6, 6>();
  for (int m = 0; m < modules_; ++m) {
    const auto i = static_cast<std::size_t>(m);
    const int first = module_first_[i], size = module_size_[i];
    Block block = Block::Identity();
    block.topLeftCorner(size, size) = with_rotors_.block(first, first, size, size);
    block_inverse_[i] = block.inverse();
    coupling_[i].setZero();
    coupling_[i].leftCols(size) = with_rotors_.block(0, first, 6, size);
    weighted_[i].noalias() = coupling_[i] * block_inverse_[i];
    schur.noalias() -= weighted_[i] * coupling_[i].transpose();
  }
  bool finite = true;
  for (int m = 0; m < modules_; ++m)
    finite = finite && block_inverse_[static_cast<std::size_t>(m)].allFinite();
  const Eigen::LLT<Matrix6> factor(schur);
  if (factor.info() != Eigen::Success || !finite) {
    throw std::runtime_error("the vehicle's mass matrix is not positive definite");
  }
  schur_inverse_ = factor.solve(Matrix6::Identity());
  prepared_ = true;
  if (dofs_.empty()) return;

  // the free motion changed the velocities by u = M⁻¹ h f; with the rotors it is M̃⁻¹ M u
  const btScalar* v = body_->getVelocityVector();
  for (int i = 0; i < size_; ++i) free_motion_[i] = v[i] - start_[i];
  column_.noalias() = mass_ * free_motion_;
  solve();
  for (int i = 0; i < size_; ++i) {
    correction_[static_cast<std::size_t>(i)] = column_[i] - free_motion_[i];
  }
  body_->applyDeltaVeeMultiDof(correction_.data(), 1.0);
}

void JointSpaceInertia::response(const btScalar* jacobian, btScalar* out) {
  if (!prepared_) throw std::logic_error("JointSpaceInertia::response before prepare_step");
  for (int i = 0; i < size_; ++i) column_[i] = jacobian[i];
  solve();
  for (int i = 0; i < size_; ++i) out[i] = column_[i];
}

JointSpaceInertia::RowStorage JointSpaceInertia::reserve_row(btMultiBodyJacobianData& data) {
  RowStorage r{};
  r.slot = body_->getCompanionId();
  if (r.slot < 0) {
    r.slot = data.m_deltaVelocities.size();
    body_->setCompanionId(r.slot);
    data.m_deltaVelocities.resize(data.m_deltaVelocities.size() + size_);
  }
  r.index = data.m_jacobians.size();
  data.m_jacobians.resize(data.m_jacobians.size() + size_);
  data.m_deltaVelocitiesUnitImpulse.resize(data.m_deltaVelocitiesUnitImpulse.size() + size_);
  r.jacobian = &data.m_jacobians[r.index];
  r.response = &data.m_deltaVelocitiesUnitImpulse[r.index];
  return r;
}

JointSpaceInertia::RowMobility JointSpaceInertia::mobility(const btScalar* jacobian,
                                                           const btScalar* response) const {
  RowMobility m{0.0, 0.0};
  const btScalar* v = body_->getVelocityVector();
  for (int i = 0; i < size_; ++i) {
    m.mobility += jacobian[i] * response[i];
    m.rate += jacobian[i] * v[i];
  }
  return m;
}

void JointSpaceInertia::contact_jacobian(int link, const btVector3& point,
                                         const btVector3& direction, btScalar* out) const {
  if (!prepared_) throw std::logic_error("JointSpaceInertia::contact_jacobian before prepare_step");
  const Eigen::Vector3d n = eigen(direction);
  const Eigen::Vector3d arm = (eigen(point) - motions_.base_centre).cross(n);
  // the base's (ω, v) and each joint's motion (ω, v at the base's centre) seen at the point:
  // n · (v + ω × r) = ω · (r × n) + v · n
  for (int i = 0; i < size_; ++i) out[i] = 0.0;
  for (int i = 0; i < 3; ++i) {
    out[i] = arm[i];
    out[3 + i] = n[i];
  }
  for (int k = link; k >= 0; k = body_->getParent(k)) {
    if (body_->getLink(k).m_dofCount != 1) continue;
    const auto& motion = motions_.motion[static_cast<std::size_t>(k)];
    out[6 + body_->getLink(k).m_dofOffset] = motion.head<3>().dot(arm) + motion.tail<3>().dot(n);
  }
}

double JointSpaceInertia::kinetic_energy() const {
  const btScalar* v = body_->getVelocityVector();
  double energy = 0.0;
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    energy += 0.5 * inertia_[k] * v[6 + dofs_[k]] * v[6 + dofs_[k]];
  }
  return energy;
}

}  // namespace omnicaster::sim_detail
