// Internal to sim/: Bullet's multibody solver with two additions (sim/README.md, Solver).
// - The step's joint-space inertia (joint_space_inertia.hpp): the mass matrix factorised before
//   any row is built, for the joint rows' responses; the motors' rotors as an armature on their
//   joints, in the free motion and in every row's response, before the iterations.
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

 private:
  struct LastFriction {
    const btManifoldPoint* point;
    btVector3 impulse;  // the friction impulse on body A in the last step, world
  };
  std::vector<LastFriction> last_;  // reused between steps
  JointSpaceInertia* inertia_ = nullptr;
  SolverStatistics statistics_;
};

}  // namespace omnicaster::sim_detail
