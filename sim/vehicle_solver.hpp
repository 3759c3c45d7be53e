// Internal to sim/: Bullet's multibody solver with three changes (sim/README.md, Solver).
// - The step's joint-space inertia (joint_space_inertia.hpp): the mass matrix factorised before
//   any row is built, and the motors' rotors as an armature on their joints in the free motion.
// - The contact rows set up here (contact_rows.cpp) as Bullet sets them up for a multibody on a
//   static collider, with their responses from that factor instead of one sweep each; the joint
//   rows have theirs from it too (joint_constraint.hpp).
// - The contacts' friction warm started. Bullet starts each normal contact at its last impulse but
//   every friction row at zero, so a wheel that carries a steady side force (in a turn, under
//   acceleration) has it rebuilt by the iterations of every step: on a smooth figure-8 that took
//   31 iterations a step where a straight run takes 4.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <vector>

#include "sim/joint_space_inertia.hpp"
#include "sim/solver_statistics.hpp"

namespace omnicaster::sim_detail {

class VehicleSolver : public btMultiBodyConstraintSolver {
 public:
  // The vehicle's joint-space inertia, prepared in every solve; it outlives the solver's use of it.
  void set_inertia(JointSpaceInertia* inertia) { inertia_ = inertia; }

  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies,
                                        btPersistentManifold** manifolds, int numManifolds,
                                        btTypedConstraint** constraints, int numConstraints,
                                        const btContactSolverInfo& info,
                                        btIDebugDraw* debugDrawer) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                btPersistentManifold** manifolds, int numManifolds,
                                btTypedConstraint** constraints, int numConstraints,
                                const btContactSolverInfo& info,
                                btIDebugDraw* debugDrawer) override;
  const SolverStatistics& statistics() const { return statistics_; }

 protected:
  // Every contact is one of the vehicle's colliders on a static one (the floor, an obstacle):
  // @throws std::logic_error otherwise, or for a contact with rolling or spinning friction, its
  //   own CFM, ERP or stiffness, anisotropic friction, or cached friction directions, which
  //   this setup does not make.
  void convertContacts(btPersistentManifold** manifolds, int count,
                       const btContactSolverInfo& info) override;

 private:
  // The normal row and the two friction rows of each touching point of a manifold.
  void convert_manifold(btPersistentManifold& manifold, const btContactSolverInfo& info);
  // One row along `direction` at the point, its Jacobian and response, effective mass,
  // right-hand side, bounds and (a normal row) warm start; `row` names its bodies already.
  void setup_contact_row(btMultiBodySolverConstraint& row, const btVector3& direction,
                         btManifoldPoint& point, const btContactSolverInfo& info, bool friction);

  struct LastFriction {
    const btManifoldPoint* point;
    btVector3 impulse;  // the friction impulse on body A in the last step, world
  };
  std::vector<LastFriction> last_;  // reused between steps
  JointSpaceInertia* inertia_ = nullptr;
  SolverStatistics statistics_;
};

}  // namespace omnicaster::sim_detail
