#include "sim/joint_constraint.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <stdexcept>

namespace omnicaster::sim_detail {

JointConstraint::JointConstraint(btMultiBody* body, int link, int rows)
    // no second body: the rows act on body A's joint coordinate alone
    : btMultiBodyConstraint(body, nullptr, link, -1, rows, false,
                            MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {
  m_maxAppliedImpulse = 0;
}

void JointConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  const int offset = 6 + m_bodyA->getLink(m_linkA).m_dofOffset;
  for (int row = 0; row < getNumRows(); ++row) jacobianA(row)[offset] = 1;
  m_numDofsFinalized = m_jacSizeBoth;
}

int JointConstraint::getIslandIdA() const {
  if (const btMultiBodyLinkCollider* c = m_bodyA->getBaseCollider()) return c->getIslandTag();
  for (int k = 0; k < m_bodyA->getNumLinks(); ++k) {
    if (const btMultiBodyLinkCollider* c = m_bodyA->getLink(k).m_collider) return c->getIslandTag();
  }
  return -1;
}

void JointConstraint::soften(btMultiBodySolverConstraint& row, double target, double softness) {
  const double rel_vel = target - row.m_rhs / row.m_jacDiagABInv;  // J v before the solve
  row.m_jacDiagABInv = 1.0 / (1.0 / row.m_jacDiagABInv + softness);
  row.m_rhs = (target - rel_vel) * row.m_jacDiagABInv;
  row.m_cfm = softness * row.m_jacDiagABInv;
}

void JointConstraint::fill_row(btMultiBodySolverConstraint& c, btMultiBodyJacobianData& data,
                               const btScalar* jacobian, double target, double lower,
                               double upper) {
  if (inertia_ == nullptr || inertia_->body() != m_bodyA) {
    throw std::logic_error("JointConstraint: a row before its body's inertia was set");
  }
  c.m_multiBodyA = m_bodyA;
  c.m_multiBodyB = nullptr;
  c.m_linkA = m_linkA;
  c.m_linkB = -1;
  const JointSpaceInertia::RowStorage stored = inertia_->reserve_row(data);
  c.m_deltaVelAindex = stored.slot;
  c.m_jacAindex = stored.index;
  for (int i = 0; i < inertia_->size(); ++i) stored.jacobian[i] = jacobian[i];
  inertia_->response(stored.jacobian, stored.response);
  const auto [mobility, rate] = inertia_->mobility(stored.jacobian, stored.response);
  c.m_jacDiagABInv = mobility > SIMD_EPSILON ? 1.0 / mobility : 0.0;
  c.m_angularComponentA.setZero();
  c.m_angularComponentB.setZero();  // the fixed body's side moves nothing
  c.m_friction = 0;
  c.m_appliedImpulse = 0;
  c.m_appliedPushImpulse = 0;
  c.m_rhs = (target - rate) * c.m_jacDiagABInv;
  c.m_rhsPenetration = 0;
  c.m_cfm = 0;
  c.m_lowerLimit = lower;
  c.m_upperLimit = upper;
}

btMultiBodySolverConstraint& JointConstraint::add_row(int row, double sign, double target,
                                                      double lower, double upper,
                                                      btMultiBodyConstraintArray& rows,
                                                      btMultiBodyJacobianData& data) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const int offset = 6 + m_bodyA->getLink(m_linkA).m_dofOffset;
  jacobianA(row)[offset] = sign;
  btMultiBodySolverConstraint& c = rows.expandNonInitializing();
  // no second body: the solver takes the fixed body's place (as Bullet's own one-body rows do)
  c.m_solverBodyIdA = data.m_fixedBodyId;
  c.m_solverBodyIdB = data.m_fixedBodyId;
  fill_row(c, data, jacobianA(row), target, lower, upper);
  c.m_orgConstraint = this;
  c.m_orgDofIndex = row;
  // the joint's axis in the world, for Bullet's bookkeeping of constraint forces
  const btMultibodyLink& link = m_bodyA->getLink(m_linkA);
  const btQuaternion rotation = link.m_cachedWorldTransform.getRotation();
  c.m_contactNormal1.setZero();
  c.m_relpos1CrossNormal.setZero();
  if (link.m_jointType == btMultibodyLink::ePrismatic) {
    c.m_contactNormal1 = sign * quatRotate(rotation, link.m_axes[0].m_bottomVec);
  } else {
    c.m_relpos1CrossNormal = sign * quatRotate(rotation, link.m_axes[0].m_topVec);
  }
  c.m_contactNormal2 = -c.m_contactNormal1;
  c.m_relpos2CrossNormal = -c.m_relpos1CrossNormal;
  return c;
}

void JointMotor::createConstraintRows(btMultiBodyConstraintArray& rows,
                                      btMultiBodyJacobianData& data, const btContactSolverInfo&) {
  if (!active()) return;
  btMultiBodySolverConstraint& row =
      add_row(0, 1.0, target_, lower_, m_maxAppliedImpulse, rows, data);
  if (softness_ > 0 && row.m_jacDiagABInv > 0) soften(row, target_, softness_);
}

}  // namespace omnicaster::sim_detail
