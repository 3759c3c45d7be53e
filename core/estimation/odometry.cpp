#include "core/estimation/odometry.hpp"

#include <stdexcept>

#include "core/kinematics/platform_kinematics.hpp"
#include "core/math/se2.hpp"

namespace omnicaster {

OdometryEstimate update_odometry(const RobotParams& params, const OdometryEstimate& previous,
                                 const ModuleVector& measured_steer,
                                 const JointVector& measured_rates, double dt) {
  const auto fk =
      forward_kinematics(augmented_inverse_jacobian(params, measured_steer), measured_rates);
  if (!fk)
    throw std::runtime_error("odometry: forward kinematics undefined (contact points coincide)");
  OdometryEstimate next;
  next.twist = fk->twist;
  next.pose = integrate_twist(previous.pose, fk->twist, dt);
  next.module_residual = fk->module_residual;
  next.residual_norm = fk->residual_norm;
  return next;
}

}  // namespace omnicaster
