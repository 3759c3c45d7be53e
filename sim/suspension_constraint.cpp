#include "sim/suspension_constraint.hpp"

#include <cmath>
#include <limits>

namespace omnicaster::sim_detail {

namespace {

constexpr int kSpringRow = 0;
constexpr int kStopRow = 1;
constexpr double kStopCorrection = 0.2;  // of a penetration of a stop, removed per step
constexpr double kUnbounded = std::numeric_limits<double>::infinity();

}  // namespace

SuspensionConstraint::SuspensionConstraint(btMultiBody* body, int strut_link, double stiffness,
                                           double damping, double lower, double upper)
    : JointConstraint(body, strut_link, 2),
      stiffness_(stiffness),
      damping_(damping),
      lower_(lower),
      upper_(upper) {
  m_maxAppliedImpulse = kUnbounded;
}

void SuspensionConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                                btMultiBodyJacobianData& data,
                                                const btContactSolverInfo& info) {
  const double h = info.m_timeStep;
  const double q = position();

  // the spring and damper: a soft row (impulse-scaled CFM γ), backward Euler in q and q̇
  const double softness = 1.0 / (h * (damping_ + h * stiffness_));      // γ
  const double target = -stiffness_ * q / (damping_ + h * stiffness_);  // v*
  btMultiBodySolverConstraint& spring =
      add_row(kSpringRow, 1.0, target, -kUnbounded, kUnbounded, rows, data);
  if (spring.m_jacDiagABInv > 0) soften(spring, target, softness);

  // a stop, when this step could reach it
  const double reach = std::abs(velocity()) * h + 1e-4;
  stop_active_ = q - reach < lower_ || q + reach > upper_;
  if (!stop_active_) {
    internalSetAppliedImpulse(kStopRow, 0.0);
    return;
  }
  stop_sign_ = q - lower_ < upper_ - q ? 1.0 : -1.0;
  const double gap = stop_sign_ > 0 ? q - lower_ : upper_ - q;  // < 0 past the stop
  // approach at most to the stop within this step; a penetration is removed gradually
  const double stop_target = gap >= 0 ? -gap / h : -kStopCorrection * gap / h;
  add_row(kStopRow, stop_sign_, stop_target, 0.0, kUnbounded, rows, data);
}

double SuspensionConstraint::spring_force(double dt) {
  return -getAppliedImpulse(kSpringRow) / dt;
}

double SuspensionConstraint::stop_force(double dt) {
  return stop_active_ ? -stop_sign_ * getAppliedImpulse(kStopRow) / dt : 0.0;
}

}  // namespace omnicaster::sim_detail
