// A script's motion as the first releases' reference made it: every twist request ramped at the
// [limits] accelerations alone, with no swing look-ahead and no capacity, integrated on SE(2),
// and given to the run as a trajectory (a reference that is followed as it is, unshaped). For the
// tests of what happens when a base is asked more than it can do (slip, a law's internal force).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/files/demo_script.hpp"
#include "core/math/se2.hpp"
#include "core/planning/command_limits.hpp"

namespace omnicaster::testing {

// `script` with its twist events replaced by that trajectory, sampled every `every` seconds, on
// the robot's [limits] with `overrides` and, as they come, the events' `set`s.
inline DemoScript with_unshaped_trajectory(DemoScript script,
                                           std::vector<std::string> overrides = {},
                                           double every = 0.01) {
  RobotParams params = script_robot(script, overrides);
  const double dt = 1.0 / script.physics_rate;
  const long steps = std::lround(script.duration / dt);
  const long stride = std::max(1L, std::lround(every / dt));
  Twist request = Twist::Zero(), twist = Twist::Zero(), previous = Twist::Zero();
  Pose2 pose = Pose2::Zero();
  std::size_t next = 0;
  script.trajectory.push_back({0.0, pose, Twist::Zero(), TwistRate::Zero()});
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    while (next < script.events.size() && script.events[next].t <= t + 0.5 * dt) {
      const ScriptEvent& e = script.events[next++];
      if (e.twist) request = *e.twist;
      if (!e.set.empty()) {
        overrides.insert(overrides.end(), e.set.begin(), e.set.end());
        params = script_robot(script, overrides);
      }
    }
    previous = twist;
    twist = limit_acceleration(params.limits, twist, request, dt);
    pose = integrate_twist(pose, twist, dt);
    if ((k + 1) % stride == 0) {
      script.trajectory.push_back(
          {static_cast<double>(k + 1) * dt, pose, twist, TwistRate((twist - previous) / dt)});
    }
  }
  std::erase_if(script.events, [](const ScriptEvent& e) { return e.twist.has_value(); });
  return script;
}

}  // namespace omnicaster::testing
