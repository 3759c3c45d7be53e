#include "core/control/servo_feedforward.hpp"

#include <algorithm>

#include "core/base/check.hpp"
#include "core/control/controllers.hpp"
#include "core/control/joint_servo.hpp"
#include "core/dynamics/motors.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/model/module_geometry.hpp"

namespace omnicaster {

JointVector joint_accelerations(const RobotParams& params, const ModuleVector& steer,
                                const Twist& twist, const TwistRate& acceleration) {
  expect(steer.size() == params.geometry.count, "one steer angle per module");
  const InverseJacobian inverse = augmented_inverse_jacobian(params, steer);
  const JointVector rates = inverse * twist;
  JointVector out = inverse * acceleration;
  for (int i = 0; i < params.geometry.count; ++i) {
    const ModuleGeometry g = module_geometry(params, i);
    const double drive = rates[drive_index(i)], turn = rates[steer_index(i)];
    out[drive_index(i)] += g.caster_offset / g.wheel_radius * (twist[2] + turn) * turn;
    out[steer_index(i)] -= g.wheel_radius / g.caster_offset * drive * turn;
  }
  return out;
}

JointVector servo_feedforward(const RobotParams& params, const ModuleVector& steer,
                              const ContactForceMaps& maps, const TorqueLawMap& law,
                              const Eigen::Matrix3d& task_space_inertia, const Twist& twist,
                              const TwistRate& acceleration, const ModuleVector& loads,
                              double coefficient) {
  const int joints = 2 * params.geometry.count;
  JointVector out = JointVector::Zero(joints);
  const JointVector rates = inverse_kinematics(params, steer, twist);
  // the base's acceleration, shared by the torque law; the swing; the rolling resistance
  const Wrench force = task_space_inertia * acceleration;
  const JointVector platform = joint_torques_of(maps, law * force);
  const JointVector swing = joint_accelerations(params, steer, twist, TwistRate::Zero());
  const JointVector rolling = rolling_resistance_compensation(params, loads, rates, coefficient);
  const ModuleInertia inertia = resolve_module_inertia(params);
  for (int j = 0; j < joints; ++j) {
    if (joint_motor(params, j) == nullptr) continue;
    const double own = own_joint_inertia(inertia, module_geometry(params, j / 2), j);
    const double torque = platform[j] + own * swing[j] + rolling[j];
    const TorqueBounds bounds = joint_torque_bounds(params, j, rates[j]);
    out[j] = std::clamp(torque, bounds.lower, bounds.upper);
  }
  return out;
}

}  // namespace omnicaster
