// Internal to sim/: constraint rows on one joint coordinate of the vehicle, the base of its motors
// and its suspension (sim/README.md, Actuation). Bullet's own btMultiBodyJointMotor is a
// constraint between the joint's link and its parent in the same multibody, so every row also
// carries a second, all-zero Jacobian that the solver works through at every iteration; these rows
// have the joint's coordinate alone, which halves their cost, and their responses come from the
// step's factorised mass matrix (joint_space_inertia.hpp) instead of a sweep each.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

#include "sim/joint_space_inertia.hpp"

namespace omnicaster::sim_detail {

class JointConstraint : public btMultiBodyConstraint {
 public:
  // `rows` rows on the coordinate of `link` (a revolute or prismatic joint).
  JointConstraint(btMultiBody* body, int link, int rows);

  // The body's joint-space inertia, which gives every row its response; it outlives this.
  void set_inertia(JointSpaceInertia* inertia) { inertia_ = inertia; }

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
                                       btMultiBodyJacobianData& data);
  // Makes a row soft: q̇' = target − softness · λ (impulse-scaled constraint-force mixing γ).
  static void soften(btMultiBodySolverConstraint& row, double target, double softness);

 private:
  // What Bullet's fillMultiBodyConstraint sets for a row on body A alone, with no position error:
  // the Jacobian and its response stored for the solver, the effective mass, J v, the velocity
  // error times that mass as the right-hand side, no CFM, the impulse's bounds.
  void fill_row(btMultiBodySolverConstraint& c, btMultiBodyJacobianData& data,
                const btScalar* jacobian, double target, double lower, double upper);

  JointSpaceInertia* inertia_ = nullptr;
};

// A velocity motor: q̇ → a target rate, with at most a given impulse per step; rigid (an ideal
// servo) or soft (a servo of finite gain, sim/README.md, Motors).
class JointMotor : public JointConstraint {
 public:
  JointMotor(btMultiBody* body, int link) : JointConstraint(body, link, 1) {}

  // Rigid: q̇ → `rate`, |impulse| ≤ max_impulse per step; 0 switches the row off.
  void set_target(double rate, double max_impulse) {
    target_ = rate;
    softness_ = 0.0;
    lower_ = -max_impulse;
    m_maxAppliedImpulse = max_impulse;
  }
  // Soft: the impulse λ = (rate − q̇') / softness at the step's end rate q̇' (backward Euler of a
  // torque K (rate − q̇) with softness = 1 / (dt K)), within [lower, upper] (lower < upper).
  void set_servo(double rate, double softness, double lower_impulse, double upper_impulse) {
    target_ = rate;
    softness_ = softness;
    lower_ = lower_impulse;
    m_maxAppliedImpulse = upper_impulse;
  }
  bool active() const { return m_maxAppliedImpulse > lower_; }
  // The impulse applied in the last step (0 while off) [N s or N m s].
  double applied_impulse() { return active() ? getAppliedImpulse(0) : 0.0; }

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  double target_ = 0;
  double softness_ = 0;  // γ, impulse-scaled CFM; 0 rigid
  double lower_ = 0;     // the impulse's lower bound; the upper is m_maxAppliedImpulse
};

}  // namespace omnicaster::sim_detail
