// The vehicle solver's contact rows (vehicle_solver.hpp): what Bullet 3.24's multibody solver
// sets up for a contact between a multibody link and a static collider (its convertContacts with
// two friction directions and articulated warm starting), with each row's response to a unit
// impulse from the step's factorised mass matrix instead of one articulated-body sweep. The
// static side moves nothing: Bullet gives it the fixed solver body, with no inverse inertia.
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/vehicle_solver.hpp"

namespace omnicaster::sim_detail {

namespace {

constexpr int kUnsupportedPoint = BT_CONTACT_FLAG_HAS_CONTACT_CFM |
                                  BT_CONTACT_FLAG_HAS_CONTACT_ERP |
                                  BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;

[[noreturn]] void unsupported(const char* what) {
  throw std::logic_error(std::string("VehicleSolver: ") + what);
}

}  // namespace

void VehicleSolver::convertContacts(btPersistentManifold** manifolds, int count,
                                    const btContactSolverInfo& info) {
  // Bullet's other ways of choosing and caching the friction directions are not made here
  if (info.m_solverMode & (SOLVER_ENABLE_FRICTION_DIRECTION_CACHING |
                           SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION)) {
    unsupported("cached or fixed friction directions");
  }
  for (int m = 0; m < count; ++m) convert_manifold(*manifolds[m], info);
  // then the joint rows and their warm start, as Bullet makes them after its contacts
  btMultiBodyConstraintSolver::convertContacts(manifolds, 0, info);
}

void VehicleSolver::convert_manifold(btPersistentManifold& manifold,
                                     const btContactSolverInfo& info) {
  auto* object0 = const_cast<btCollisionObject*>(manifold.getBody0());
  auto* object1 = const_cast<btCollisionObject*>(manifold.getBody1());
  const btMultiBodyLinkCollider* link0 = btMultiBodyLinkCollider::upcast(object0);
  const btMultiBodyLinkCollider* link1 = btMultiBodyLinkCollider::upcast(object1);
  const btMultiBodyLinkCollider* ours = link0 != nullptr ? link0 : link1;
  const btCollisionObject* other = link0 != nullptr ? object1 : object0;
  if ((link0 != nullptr) == (link1 != nullptr) || ours->m_multiBody != inertia_->body() ||
      !other->isStaticObject()) {
    unsupported("a contact that is not the vehicle's on a static collider");
  }
  if (object0->hasAnisotropicFriction() || object1->hasAnisotropicFriction()) {
    unsupported("anisotropic friction");
  }
  const int solver_body0 = link0 != nullptr ? -1 : getOrInitSolverBody(*object0, info.m_timeStep);
  const int solver_body1 = link1 != nullptr ? -1 : getOrInitSolverBody(*object1, info.m_timeStep);
  // a row on the manifold's two bodies, for the point
  const auto start_row = [&](btMultiBodySolverConstraint& row, btManifoldPoint& point) {
    row.m_orgConstraint = nullptr;
    row.m_orgDofIndex = -1;
    row.m_solverBodyIdA = solver_body0;
    row.m_solverBodyIdB = solver_body1;
    row.m_multiBodyA = link0 != nullptr ? link0->m_multiBody : nullptr;
    row.m_linkA = link0 != nullptr ? link0->m_link : -1;
    row.m_multiBodyB = link1 != nullptr ? link1->m_multiBody : nullptr;
    row.m_linkB = link1 != nullptr ? link1->m_link : -1;
    row.m_originalContactPoint = &point;
  };
  for (int j = 0; j < manifold.getNumContacts(); ++j) {
    btManifoldPoint& point = manifold.getContactPoint(j);
    if (!(point.getDistance() <= manifold.getContactProcessingThreshold())) {
      point.m_appliedImpulse = 0;  // apart: no rows, and no warm start next time
      point.m_prevRHS = 0;
      continue;
    }
    if (point.m_combinedRollingFriction > 0 || point.m_combinedSpinningFriction > 0) {
      unsupported("rolling or spinning friction");
    }
    if (point.m_contactPointFlags & kUnsupportedPoint) unsupported("a contact's own CFM or ERP");
    const int normal_index = m_multiBodyNormalContactConstraints.size();
    btMultiBodySolverConstraint& normal =
        m_multiBodyNormalContactConstraints.expandNonInitializing();
    start_row(normal, point);
    setup_contact_row(normal, point.m_normalWorldOnB, point, info, false);
    normal.m_frictionIndex = m_multiBodyFrictionContactConstraints.size();
    // the friction directions, a basis of the contact plane (Bullet's, without caching)
    btPlaneSpace1(point.m_normalWorldOnB, point.m_lateralFrictionDir1, point.m_lateralFrictionDir2);
    point.m_lateralFrictionDir1.normalize();
    point.m_lateralFrictionDir2.normalize();
    const bool two = info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS;
    for (int d = 0; d < (two ? 2 : 1); ++d) {
      btMultiBodySolverConstraint& row =
          m_multiBodyFrictionContactConstraints.expandNonInitializing();
      start_row(row, point);
      row.m_frictionIndex = normal_index;
      setup_contact_row(row, d == 0 ? point.m_lateralFrictionDir1 : point.m_lateralFrictionDir2,
                        point, info, true);
    }
  }
}

void VehicleSolver::setup_contact_row(btMultiBodySolverConstraint& row, const btVector3& direction,
                                      btManifoldPoint& point, const btContactSolverInfo& info,
                                      bool friction) {
  const bool on_a = row.m_multiBodyA != nullptr;
  btMultiBody* body = on_a ? row.m_multiBodyA : row.m_multiBodyB;
  const int link = on_a ? row.m_linkA : row.m_linkB;
  const btVector3& at = on_a ? point.getPositionWorldOnA() : point.getPositionWorldOnB();
  const btSolverBody& fixed = m_tmpSolverBodyPool[on_a ? row.m_solverBodyIdB : row.m_solverBodyIdA];
  const btVector3& fixed_at = on_a ? point.getPositionWorldOnB() : point.getPositionWorldOnA();
  const double dt = info.m_timeStep;
  const double cfm = (friction ? info.m_frictionCFM : info.m_globalCfm) * (1.0 / dt);
  const double erp = friction ? info.m_frictionERP : info.m_erp2;

  // the row's Jacobian (the impulse pushes body A along the direction and body B against it) and
  // its response from the factor
  const JointSpaceInertia::RowStorage stored = inertia_->reserve_row(m_data);
  (on_a ? row.m_deltaVelAindex : row.m_deltaVelBindex) = stored.slot;
  (on_a ? row.m_jacAindex : row.m_jacBindex) = stored.index;
  inertia_->contact_jacobian(link, at, on_a ? direction : -direction, stored.jacobian);
  inertia_->response(stored.jacobian, stored.response);

  // the lever arms, for Bullet's bookkeeping of the two sides; the fixed side moves nothing
  const btVector3 arm =
      at - (link < 0 ? body->getBasePos() : body->getLink(link).m_cachedWorldTransform.getOrigin());
  const btVector3 fixed_arm = fixed_at - fixed.getWorldTransform().getOrigin();
  row.m_contactNormal1 = direction;
  row.m_contactNormal2 = -direction;
  row.m_relpos1CrossNormal = (on_a ? arm : fixed_arm).cross(direction);
  row.m_relpos2CrossNormal = -(on_a ? fixed_arm : arm).cross(direction);
  row.m_angularComponentA.setZero();
  row.m_angularComponentB.setZero();

  // effective mass (with CFM), and the velocity along the row now
  const auto [mobility, rate] = inertia_->mobility(stored.jacobian, stored.response);
  const double denominator = mobility + cfm;
  row.m_jacDiagABInv = denominator > SIMD_EPSILON ? info.m_sor / denominator : 0.0;
  row.m_friction = point.m_combinedFriction;

  // the right-hand side: a normal row closes a gap within the step and removes a penetration at
  // ERP per step; a friction row holds the point (a friction anchor's drift removed at its ERP)
  double distance = 0.0;
  if (!friction) {
    distance = point.getDistance() + info.m_linearSlop;
  } else if (point.m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR) {
    distance = (point.getPositionWorldOnA() - point.getPositionWorldOnB()).dot(direction);
  }
  double restitution = 0.0;
  if (!friction) {
    restitution =
        restitutionCurve(rate, point.m_combinedRestitution, info.m_restitutionVelocityThreshold);
    if (restitution <= 0) restitution = 0.0;
  }
  double positional = 0.0;
  double velocity_error = restitution - rate;
  if (friction || distance <= 0) {
    positional = -distance * erp / dt;
  } else {
    velocity_error -= distance / dt;
  }
  row.m_rhs = positional * row.m_jacDiagABInv + velocity_error * row.m_jacDiagABInv;
  row.m_rhsPenetration = 0;
  row.m_lowerLimit = friction ? -row.m_friction : 0.0;
  row.m_upperLimit = friction ? row.m_friction : 1e10;
  row.m_cfm = cfm * row.m_jacDiagABInv;
  row.m_appliedImpulse = 0;
  row.m_appliedPushImpulse = 0;

  // a normal row starts from its last impulse, scaled by how its right-hand side changed (friction
  // rows are warm started by the vehicle solver, after the setup)
  if (friction || !(info.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING)) return;
  const double last = point.m_prevRHS;
  if (!(std::abs(last) > 1e-5 && last < 2 * row.m_rhs && row.m_rhs < 2 * last)) return;
  row.m_appliedImpulse = std::max(
      0.0, point.m_appliedImpulse / last * row.m_rhs * info.m_articulatedWarmstartingFactor);
  if (row.m_appliedImpulse == 0) return;
  body->applyDeltaVeeMultiDof2(stored.response, row.m_appliedImpulse);
  applyDeltaVee(stored.response, row.m_appliedImpulse, stored.slot, inertia_->size());
}

}  // namespace omnicaster::sim_detail
