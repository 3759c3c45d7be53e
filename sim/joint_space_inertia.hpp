// Internal to sim/: a step's joint-space inertia (sim/README.md, Step cost and Motors). Once per
// step, before the solver builds its rows, the mass matrix M (mass_matrix.hpp) is assembled with
// the motors' rotors on its diagonal and factorised; every row's response to a unit impulse
// (contacts and joint rows) is then M̃⁻¹ Jᵀ from that factor instead of one articulated-body
// sweep of Bullet's per row.
//
// The solve uses the tree's shape: the modules hang from the base and share nothing else, so M̃
// is a block arrow, [C B; Bᵀ A] with C the base's 6 × 6, A one small block per module (its strut,
// fork and wheel) and B their couplings to the base. With W_i = B_i A_i⁻¹ and the base's Schur
// complement S = C − Σ W_i B_iᵀ, M̃ x = f is x_base = S⁻¹ (f_base − Σ W_i f_i),
// x_i = A_i⁻¹ f_i − W_iᵀ x_base: a few small fixed-size products, where a dense Cholesky
// substitution walks the whole 18 × 18 triangle twice.
//
// The rotors are an armature, an inertia X = G² J on a joint's own coordinate: M̃ = M + E X Eᵀ
// with E the armature joints' columns. Bullet's btMultiBody has none; a soft row that resisted the
// joint's acceleration would be exact once converged, but the other rows (the wheel's friction
// above all) would see the joint without it and the solver would crawl. So the armature is in the
// mass matrix that every row sees, and in the step's free motion: Bullet's articulated-body pass
// gives u = M⁻¹ h f, the step takes M̃⁻¹ h f = M̃⁻¹ M u.
#pragma once

#include <array>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "sim/mass_matrix.hpp"

namespace omnicaster::sim_detail {

class JointSpaceInertia {
 public:
  // `inertias[k]` [kg m²] on the coordinate of `links[k]` (revolute joints); zeros are left out,
  // and none at all is a body without an armature.
  JointSpaceInertia(btMultiBody* body, const std::vector<int>& links,
                    const std::vector<double>& inertias);

  const btMultiBody* body() const { return body_; }

  // Before the step: the velocities at its start.
  void begin_step();
  // In the solver, before its setup builds any row (the multibody then holds the velocities of
  // the step's free motion, v0 + M⁻¹ h f): M̃ factorised, and those velocities as M̃⁻¹ gives
  // them. Once per step; a later call in the same step does nothing.
  void prepare_step();
  // After the solver's setup: the factor is not used again (a step without begin_step() then
  // has none, and its rows fail loudly instead of using the last step's).
  void end_setup() { prepared_ = false; }
  // A row's response to a unit impulse, M̃⁻¹ Jᵀ, for its Jacobian over the body's 6 + dofs
  // velocities. @pre prepare_step() in this step.
  void response(const btScalar* jacobian, btScalar* out);
  // Room in the solver's data for one more row on the body: the body's slot in its velocity
  // changes (made by the body's first row) and the row's Jacobian and response (`size()` each).
  struct RowStorage {
    int slot;   // m_deltaVelAindex or m_deltaVelBindex
    int index;  // m_jacAindex or m_jacBindex
    btScalar* jacobian;
    btScalar* response;
  };
  RowStorage reserve_row(btMultiBodyJacobianData& data);
  // J M̃⁻¹ Jᵀ (the row's inverse effective mass before CFM) and J v (its velocity now), of a
  // stored row.
  struct RowMobility {
    double mobility;
    double rate;
  };
  RowMobility mobility(const btScalar* jacobian, const btScalar* response) const;
  int size() const { return size_; }

  // The Jacobian of a row pushing the body along `direction` at `point` (world) on `link` (−1:
  // the base): J u is the point's velocity along the direction. @pre prepare_step() in this step.
  void contact_jacobian(int link, const btVector3& point, const btVector3& direction,
                        btScalar* out) const;

  // ½ Σ X q̇² [J], at the body's current rates.
  double kinetic_energy() const;

 private:
  using Velocities = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVelocities, 1>;

  static constexpr int kMaxModuleDofs = 3;  // a strut, a fork and a wheel
  using Block = Eigen::Matrix<double, kMaxModuleDofs, kMaxModuleDofs>;
  using Coupling = Eigen::Matrix<double, 6, kMaxModuleDofs>;
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  using ModuleVector = Eigen::Matrix<double, kMaxModuleDofs, 1>;

  // the modules' dofs: each link's chain down from the base, one block each
  void find_modules();
  // column_ → M̃⁻¹ column_ from the step's factors
  void solve();

  btMultiBody* body_;
  std::vector<int> dofs_;        // the armature joints' dof indices
  std::vector<double> inertia_;  // X, one per dof
  bool pending_ = false;         // prepare_step() not yet called in this step
  bool prepared_ = false;        // the factor is this step's
  int size_ = 0;                 // 6 + dofs: Bullet's generalised vector
  Velocities start_;             // the velocities at the start of the step
  MassMatrix mass_;              // M, without the armature
  MassMatrix with_rotors_;       // M̃
  JointMotions motions_;
  int modules_ = 0;
  std::array<int, kMaxModules> module_first_{};  // index of a module's first dof in u
  std::array<int, kMaxModules> module_size_{};
  std::array<int, kMaxModules> module_root_{};  // the link it hangs from the base by
  // the step's factors: A_i⁻¹, B_i and W_i (unused rows and columns zero), S⁻¹
  std::array<Block, kMaxModules> block_inverse_{};
  std::array<Coupling, kMaxModules> coupling_{};
  std::array<Coupling, kMaxModules> weighted_{};
  Matrix6 schur_inverse_ = Matrix6::Zero();
  // scratch
  Velocities column_, free_motion_;
  std::array<double, kMaxVelocities> correction_{};
};

}  // namespace omnicaster::sim_detail
