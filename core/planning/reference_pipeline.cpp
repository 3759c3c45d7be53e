#include "core/planning/reference_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "core/analyses/capacity.hpp"
#include "core/analyses/law_capacity.hpp"
#include "core/base/check.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/math/se2.hpp"
#include "core/planning/caster_swing.hpp"
#include "core/planning/command_limits.hpp"

namespace omnicaster {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// halvings of the step when a swing ahead refuses it: the step is found to 1/64 of itself
constexpr int kSwingBisections = 6;

// The capacity at this state: what the torque law can give (core/analyses/law_capacity), or the
// achievable set itself for the operational-space grip-balanced law, which saturates to it.
struct StateCapacity {
  const ContactForceMaps* maps;  // at the angles as read (outlives this)
  TorqueLawMap law;
  CapacityLimits limits;
  Eigen::Matrix3d task_space_inertia;
  std::optional<CapacityProblem> achievable;

  // along the unit direction: the largest acceleration
  double extent(const TwistRate& direction) const {
    if (achievable) return acceleration_extent(*achievable, ForceSet::achievable, direction);
    return torque_law_acceleration_extent(*maps, law, limits, task_space_inertia, direction).extent;
  }
  // and what bounds it there: a wheel's grip, or a joint's torque
  ReferenceLimit binding(const TwistRate& direction) const {
    if (achievable) {
      const double actuators = acceleration_extent(*achievable, ForceSet::actuators, direction);
      return extent(direction) < actuators * (1.0 - 1e-6) ? ReferenceLimit::grip
                                                          : ReferenceLimit::torque;
    }
    const LawExtent e =
        torque_law_acceleration_extent(*maps, law, limits, task_space_inertia, direction);
    return e.grip_binds ? ReferenceLimit::grip : ReferenceLimit::torque;
  }
};

std::optional<StateCapacity> state_capacity(const RobotParams& params, ControllerMode mode,
                                            const BaseReading& reading,
                                            const ContactForceMaps& maps) {
  StateCapacity c;
  c.maps = &maps;
  const auto law = torque_law_map(params, reading.steer, maps, reading.grip);
  if (!law) return std::nullopt;
  c.law = *law;
  c.limits = capacity_limits_at(params, reading.joint_speeds, reading.grip);
  c.task_space_inertia = reading.task_space_inertia != nullptr
                             ? *reading.task_space_inertia
                             : task_space_inertia(params, reading.steer);
  if (mode == ControllerMode::operational_space &&
      params.controller.torque_distribution == TorqueDistribution::grip_balanced) {
    c.achievable = capacity_problem(params, reading.steer, c.limits);
    if (!c.achievable) return std::nullopt;
  }
  return c;
}

// The twist the request asks for, in {B} of the reference pose.
Twist desired_twist(const RobotParams& params, const Reference& reference,
                    const MotionRequest& request) {
  if (request.kind == MotionRequest::Kind::waypoint) {
    return params.controller.pose_gain * pose_error_in_base(reference.pose, request.waypoint);
  }
  return request.world_frame ? world_to_base(request.twist, reference.pose[2]) : request.twist;
}

// How fast a twist's speed along itself may fall [1/s]: the acceleration limits, and the capacity
// along braking where it is known (`braking_extent`, along the unit braking direction).
double braking_rate(const Limits& limits, const Twist& twist, double braking_extent) {
  double rate = kInfinity;
  const double linear = twist.head<2>().norm();
  if (linear > 0.0) rate = std::min(rate, limits.linear_acceleration / linear);
  if (twist[2] != 0.0) rate = std::min(rate, limits.angular_acceleration / std::abs(twist[2]));
  const double norm = twist.norm();
  if (norm > 0.0) rate = std::min(rate, braking_extent / norm);
  return rate;
}

}  // namespace

ReferenceLimit advance_reference(const RobotParams& params, ControllerMode mode,
                                 const BaseReading& reading, const MotionRequest& request,
                                 double dt, ReferenceState& state) {
  expect(dt > 0.0, "dt must be positive");
  const int n = params.geometry.count;
  expect(reading.steer.size() == n, "one steer angle per module");
  const bool with_capacity = reading.grip.size() == n;
  expect(!with_capacity || reading.joint_speeds.size() == 2 * n, "the joint speeds as read");
  const Limits& l = params.limits;
  const Reference previous = state.reference;
  ReferenceLimit limit = ReferenceLimit::none;
  // the capacity at this state, with the maps at the angles as read
  std::optional<ContactForceMaps> own_maps;
  const ContactForceMaps* maps = reading.maps;
  if (with_capacity && maps == nullptr) {
    own_maps = contact_force_maps(params, reading.steer);
    if (own_maps) maps = &*own_maps;
  }
  const std::optional<StateCapacity> capacity = with_capacity && maps != nullptr
                                                    ? state_capacity(params, mode, reading, *maps)
                                                    : std::nullopt;

  // braking along the present reference: how fast the capacity lets it slow
  double capacity_braking = kInfinity;
  if (capacity && previous.twist.norm() > 0.0) {
    capacity_braking = kReferenceCapacityShare * capacity->extent(-previous.twist.normalized());
  }
  // 2, 4: a twist the casters can swing for, braking along itself at the planned share
  const auto swing_limit = [&](const Twist& twist) {
    if (twist.isZero(0.0)) return kInfinity;
    const SwingLimits swing{kSwingRateShare * l.steer_rate,
                            kSwingBrakingShare * braking_rate(l, twist, capacity_braking),
                            kSwingUnstableMargin};
    return swing_speed_limit(params, reading.steer, twist, swing, 1.0);
  };

  // 1. the request within the speeds
  Twist desired = desired_twist(params, previous, request);
  if (!desired.allFinite()) desired = Twist::Zero();
  const SaturatedTwist speed = saturate_speed(params, desired);
  if (speed.scale < 1.0) limit = ReferenceLimit::speed;
  Twist target = speed.twist;
  // 2. slowed for the swing ahead of it
  if (const double swing = swing_limit(target); swing < 1.0) {
    target *= swing;
    limit = ReferenceLimit::steer_rate;
  }

  // 3. a step toward it within the acceleration limits and the capacity
  const Twist ramped = limit_acceleration(l, previous.twist, target, dt);
  if (ramped != target) limit = ReferenceLimit::acceleration;
  const Twist delta = ramped - previous.twist;
  double scale = 1.0;
  if (capacity && delta.norm() > 0.0) {
    const TwistRate direction = delta.normalized();
    const double allowed =
        kReferenceCapacityShare * capacity->extent(direction) * dt / delta.norm();
    if (allowed < scale) {
      scale = allowed;
      limit = capacity->binding(direction);
    }
  }
  Twist next = previous.twist + scale * delta;

  // 4. kept only if the base can still brake along it for every swing ahead; else the largest
  // fraction of it, from braking along the present reference at the full limits, that can
  if (swing_limit(next) < 1.0) {
    const double rate = braking_rate(l, previous.twist, capacity_braking);
    const Twist braking = previous.twist * std::max(0.0, 1.0 - rate * dt);
    double low = 0.0, high = 1.0;
    for (int k = 0; k < kSwingBisections; ++k) {
      const double mid = 0.5 * (low + high);
      (swing_limit(braking + mid * (next - braking)) >= 1.0 ? low : high) = mid;
    }
    next = braking + low * (next - braking);
    limit = ReferenceLimit::steer_rate;
  }

  state.reference.twist = next;
  state.reference.acceleration = (next - previous.twist) / dt;
  state.reference.pose = integrate_twist(previous.pose, next, dt);
  return limit;
}

}  // namespace omnicaster
