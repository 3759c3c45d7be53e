// Internal to sim/: a step's joint-space inertia (sim/README.md, Step cost and Motors). Once per
// step, before the solver builds its rows, the mass matrix M (mass_matrix.hpp) is factorised;
// every joint row's response to a unit impulse is then M⁻¹ Jᵀ from that factor instead of one
// articulated-body sweep of Bullet's per row.
//
// The motors' rotors are an armature, an inertia X = G² J on a joint's own coordinate. Bullet's
// btMultiBody has none; a soft row that resisted the joint's acceleration would be exact once
// converged, but the other rows (the wheel's friction above all) would see the joint without it
// and the solver would crawl. So the armature goes into the mass matrix that every row sees: with
// E the armature joints' columns,
//   (M + E X Eᵀ)⁻¹ = M⁻¹ − M⁻¹E S EᵀM⁻¹,   S = (X⁻¹ + EᵀM⁻¹E)⁻¹   (Woodbury),
// applied to the step's free motion, to the joint rows' responses and to those of the contact
// rows, which Bullet's setup computes.
#pragma once

#include <initializer_list>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "sim/mass_matrix.hpp"

namespace omnicaster::sim_detail {

class JointSpaceInertia {
 public:
  // `inertias[k]` [kg m²] on the coordinate of `links[k]` (revolute joints); zeros are left out,
  // and none at all is a body without an armature.
  JointSpaceInertia(btMultiBody* body, const std::vector<int>& links,
                    const std::vector<double>& inertias);

  bool has_armature() const { return !dofs_.empty(); }
  const btMultiBody* body() const { return body_; }

  // Before the step: the joints' rates at its start.
  void begin_step();
  // In the solver, before its setup builds any row (the multibody then holds the velocities of
  // the step's free motion, v0 + M⁻¹ h f): M factorised, and those velocities as
  // (M + E X Eᵀ)⁻¹ gives them. Once per step; a later call in the same step does nothing.
  void prepare_step();
  // A row's response to a unit impulse, (M + E X Eᵀ)⁻¹ Jᵀ, for its Jacobian over the body's
  // 6 + dofs velocities. @pre prepare_step() in this step.
  void response(const btScalar* jacobian, btScalar* out);
  // After the setup: every row of this body in `rows` (those whose responses Bullet computed, as
  // M⁻¹ Jᵀ), its response and effective mass with the armature, and what the setup's warm start
  // already applied through those old responses (the `exact` rows' warm start, through responses
  // from response(), is left as it is). Nothing without an armature.
  void correct_rows(btMultiBodyJacobianData& data,
                    std::initializer_list<btMultiBodyConstraintArray*> rows,
                    const btMultiBodyConstraintArray& exact);

  // ½ Σ X q̇² [J], at the body's current rates.
  double kinetic_energy() const;

 private:
  static constexpr int kMaxArmatures = 16;  // every joint of an eight-module base
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxArmatures, 1>;
  using Matrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxArmatures, kMaxArmatures>;
  using Velocities = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVelocities, 1>;

  // column_ → M⁻¹ column_ from the factor, its entries before `first` zero
  void solve(int first);
  // delta → delta − M⁻¹E S Eᵀ delta, for a generalised velocity change (6 + dofs entries)
  void project(btScalar* delta);
  // delta → delta − M⁻¹E weights_
  void subtract_responses(btScalar* delta) const;

  btMultiBody* body_;
  std::vector<int> dofs_;  // the armature joints' dof indices
  Vector inertia_;         // X, one per dof
  Vector start_rates_;     // their rates at the start of the step
  bool pending_ = false;   // prepare_step() not yet called in this step
  bool prepared_ = false;  // the factor is this step's
  int size_ = 0;           // 6 + dofs: Bullet's generalised vector
  MassMatrix mass_;
  Eigen::LLT<MassMatrix> factor_;
  std::vector<btScalar> response_;  // M⁻¹E, column k at k · size_
  Matrix coupling_;                 // S
  // scratch, kept between steps
  Vector selected_, weights_;
  Velocities column_;
  std::vector<btScalar> correction_;
};

}  // namespace omnicaster::sim_detail
