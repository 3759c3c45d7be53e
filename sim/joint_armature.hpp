// Internal to sim/: the motors' rotors as an armature, an inertia X = G² J on a joint's own
// coordinate (sim/README.md, Motors). Bullet's btMultiBody has no armature; a soft constraint row
// that resisted the joint's acceleration would be exact once converged, but the other rows (the
// wheel's friction above all) would see the joint without it and the solver would crawl. So the
// armature goes into the mass matrix that every row sees: with E the armature joints' columns,
//   (M + E X Eᵀ)⁻¹ = M⁻¹ − M⁻¹E S EᵀM⁻¹,   S = (X⁻¹ + EᵀM⁻¹E)⁻¹   (Woodbury),
// applied to the step's free motion and to every row's response to its unit impulse.
#pragma once

#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <Eigen/Core>

namespace omnicaster::sim_detail {

class JointArmature {
 public:
  // `inertias[k]` [kg m²] on the coordinate of `links[k]` (revolute joints); zeros are left out.
  JointArmature(btMultiBody* body, const std::vector<int>& links,
                const std::vector<double>& inertias);

  bool empty() const { return dofs_.empty(); }
  const btMultiBody* body() const { return body_; }

  // Before the step: the joints' rates at its start.
  void begin_step();
  // In the solver, before its setup builds any row (the multibody then holds the velocities of
  // the step's free motion, v0 + M⁻¹ h f): those velocities as (M + E X Eᵀ)⁻¹ gives them. Once
  // per step; a later call in the same step does nothing.
  void correct_free_motion();
  // After the setup: every row of this body, its response to a unit impulse and its effective
  // mass, and what the setup's warm start already applied through the old responses.
  void correct_rows(btMultiBodyJacobianData& data,
                    std::initializer_list<btMultiBodyConstraintArray*> rows);

  // ½ Σ X q̇² [J], at the body's current rates.
  double kinetic_energy() const;

 private:
  static constexpr int kMaxArmatures = 16;  // every joint of an eight-module base
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxArmatures, 1>;
  using Matrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxArmatures, kMaxArmatures>;

  // delta → delta − M⁻¹E S Eᵀ delta, for a generalised velocity change (6 + dofs entries)
  void project(btScalar* delta);
  // delta → delta − M⁻¹E weights_
  void subtract_responses(btScalar* delta) const;

  btMultiBody* body_;
  std::vector<int> dofs_;  // the armature joints' dof indices
  Vector inertia_;         // X, one per dof
  Vector start_rates_;     // their rates at the start of the step
  bool free_motion_pending_ = false;
  int size_ = 0;                    // 6 + dofs: Bullet's generalised vector
  std::vector<btScalar> response_;  // M⁻¹E, column k at k · size_
  Matrix coupling_;                 // S
  // scratch, kept between steps
  Vector selected_, weights_;
  std::vector<btScalar> unit_, correction_;
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
};

}  // namespace omnicaster::sim_detail
