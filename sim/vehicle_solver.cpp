#include "sim/vehicle_solver.hpp"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <algorithm>
#include <stdexcept>

namespace omnicaster::sim_detail {

btScalar VehicleSolver::solveGroupCacheFriendlySetup(
    btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds, int numManifolds,
    btTypedConstraint** constraints, int numConstraints, const btContactSolverInfo& info,
    btIDebugDraw* debugDrawer) {
  // the friction each contact point carried in the last step, before Bullet's setup replaces its
  // directions (a new point has none)
  last_.clear();
  for (int m = 0; m < numManifolds; ++m) {
    for (int c = 0; c < manifolds[m]->getNumContacts(); ++c) {
      const btManifoldPoint& p = manifolds[m]->getContactPoint(c);
      last_.push_back({&p, p.m_appliedImpulseLateral1 * p.m_lateralFrictionDir1 +
                               p.m_appliedImpulseLateral2 * p.m_lateralFrictionDir2});
    }
  }
  // the mass matrix for every row's response, and the free motion as the rotors' armature makes
  // it, before any row reads the velocities
  if (inertia_ == nullptr) throw std::logic_error("VehicleSolver: no joint-space inertia set");
  inertia_->prepare_step();
  const btScalar result = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
  inertia_->end_setup();  // its factor serves this setup's rows alone
  statistics_.steps += 1;
  statistics_.joint_rows += m_multiBodyNonContactConstraints.size();
  statistics_.normal_rows += m_multiBodyNormalContactConstraints.size();
  statistics_.friction_rows += m_multiBodyFrictionContactConstraints.size();
  if (!(info.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING)) return result;

  // each friction row starts at the last impulse along its new direction, inside its cone
  for (int k = 0; k < m_multiBodyFrictionContactConstraints.size(); ++k) {
    btMultiBodySolverConstraint& row = m_multiBodyFrictionContactConstraints[k];
    const auto* point = static_cast<const btManifoldPoint*>(row.m_originalContactPoint);
    const auto last = std::find_if(last_.begin(), last_.end(),
                                   [&](const LastFriction& f) { return f.point == point; });
    if (last == last_.end()) continue;
    const double normal = m_multiBodyNormalContactConstraints[row.m_frictionIndex].m_appliedImpulse;
    const double bound = row.m_friction * normal;
    const double impulse =
        std::clamp(info.m_articulatedWarmstartingFactor *
                       static_cast<double>(last->impulse.dot(row.m_contactNormal1)),
                   -bound, bound);
    if (impulse == 0) continue;
    row.m_appliedImpulse = impulse;
    // as Bullet applies a normal contact's warm start: to each multibody and to the solver's copy
    if (row.m_multiBodyA) {
      btScalar* unit = &m_data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex];
      row.m_multiBodyA->applyDeltaVeeMultiDof2(unit, impulse);
      applyDeltaVee(unit, impulse, row.m_deltaVelAindex, row.m_multiBodyA->getNumDofs() + 6);
    }
    if (row.m_multiBodyB) {
      btScalar* unit = &m_data.m_deltaVelocitiesUnitImpulse[row.m_jacBindex];
      row.m_multiBodyB->applyDeltaVeeMultiDof2(unit, impulse);
      applyDeltaVee(unit, impulse, row.m_deltaVelBindex, row.m_multiBodyB->getNumDofs() + 6);
    }
  }
  return result;
}

btScalar VehicleSolver::solveSingleIteration(int iteration, btCollisionObject** bodies,
                                             int numBodies, btPersistentManifold** manifolds,
                                             int numManifolds, btTypedConstraint** constraints,
                                             int numConstraints, const btContactSolverInfo& info,
                                             btIDebugDraw* debugDrawer) {
  statistics_.iterations += 1;
  return btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, numBodies, manifolds,
                                                           numManifolds, constraints,
                                                           numConstraints, info, debugDrawer);
}

}  // namespace omnicaster::sim_detail
