// Internal to sim/: the suspension of one module as constraint rows on its prismatic joint
// (sim/README.md, Suspension). A spring and damper solved implicitly, as a soft constraint row,
// so that it is stable at every physics rate however stiff it is and however light the unsprung
// part; and hard stops at the ends of its travel.
#pragma once

#include "sim/joint_constraint.hpp"

namespace omnicaster::sim_detail {

// The joint's position q is the spring's compression [m] (0 at its free length); the spring and
// damper push the strut with F = −k q − c q̇, taken at the end of the step (backward Euler): the
// row asks for q̇ = v* − γ λ with v* = −k q / (c + h k) and γ = 1 / (h (c + h k)), λ the impulse
// over the step h. A one-sided second row, added only when this step could reach a stop, keeps q
// in [lower, upper].
class SuspensionConstraint : public JointConstraint {
 public:
  SuspensionConstraint(btMultiBody* body, int strut_link, double stiffness, double damping,
                       double lower, double upper);

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

  // The force the spring and damper applied in the last step, pushing the chassis up [N].
  double spring_force(double dt);
  // The force the stops applied in the last step, pushing the chassis up [N].
  double stop_force(double dt);

 private:
  double stiffness_;
  double damping_;
  double lower_;
  double upper_;
  bool stop_active_ = false;
  double stop_sign_ = 0;  // +1 the lower stop pushes q up, −1 the upper pushes it down
};

}  // namespace omnicaster::sim_detail
