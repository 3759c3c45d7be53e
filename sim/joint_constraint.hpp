// Internal to sim/: constraint rows on one joint coordinate of the vehicle, the base of its motors
// and its suspension (sim/README.md, Actuation). Bullet's own btMultiBodyJointMotor is a
// constraint between the joint's link and its parent in the same multibody, so every row also
// carries a second, all-zero Jacobian that the solver works through at every iteration; these rows
// have the joint's coordinate alone, which halves their cost.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace omnicaster::sim_detail {

class JointConstraint : public btMultiBodyConstraint {
 public:
  // `rows` rows on the coordinate of `link` (a revolute or prismatic joint).
  JointConstraint(btMultiBody* body, int link, int rows);

  void finalizeMultiDof() override;
  // A row is solved only in the island of a collider: the multibody's first one (the chassis's).
  int getIslandIdA() const override;
  int getIslandIdB() const override { return getIslandIdA(); }
  void debugDraw(class btIDebugDraw*) override {}

 protected:
  double position() const { return m_bodyA->getJointPos(m_linkA); }
  double velocity() const { return m_bodyA->getJointVel(m_linkA); }
  // Fills row `row` for the solver: q̇ → `target` with an impulse in [lower, upper] along
  // `sign` (+1: the impulse raises q̇, −1: it lowers it).
  btMultiBodySolverConstraint& add_row(int row, double sign, double target, double lower,
                                       double upper, btMultiBodyConstraintArray& rows,
                                       btMultiBodyJacobianData& data,
                                       const btContactSolverInfo& info);
};

// A velocity motor: q̇ → a target rate, with at most a given impulse per step.
class JointMotor : public JointConstraint {
 public:
  JointMotor(btMultiBody* body, int link) : JointConstraint(body, link, 1) {}

  // q̇ → `rate`, |impulse| ≤ max_impulse per step; 0 switches the row off.
  void set_target(double rate, double max_impulse) {
    target_ = rate;
    m_maxAppliedImpulse = max_impulse;
  }
  // The impulse applied in the last step (0 while off) [N s or N m s].
  double applied_impulse() { return m_maxAppliedImpulse > 0 ? getAppliedImpulse(0) : 0.0; }

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  double target_ = 0;
};

}  // namespace omnicaster::sim_detail
