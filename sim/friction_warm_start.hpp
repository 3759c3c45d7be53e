// Internal to sim/: Bullet's multibody solver with the contacts' friction warm started. Bullet
// starts each normal contact at its last impulse but every friction row at zero, so a wheel that
// carries a steady side force (in a turn, under acceleration) has it rebuilt by the iterations of
// every step: on a smooth figure-8 that took 31 iterations a step where a straight run takes 4.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <vector>

namespace omnicaster::sim_detail {

class FrictionWarmStartSolver : public btMultiBodyConstraintSolver {
 public:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies,
                                        btPersistentManifold** manifolds, int numManifolds,
                                        btTypedConstraint** constraints, int numConstraints,
                                        const btContactSolverInfo& info,
                                        btIDebugDraw* debugDrawer) override;

 private:
  struct LastFriction {
    const btManifoldPoint* point;
    btVector3 impulse;  // the friction impulse on body A in the last step, world
  };
  std::vector<LastFriction> last_;  // reused between steps
};

}  // namespace omnicaster::sim_detail
