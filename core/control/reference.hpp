// What the controllers track (core/README.md, Controllers and odometry): a pose, its twist and
// their rate of change, from the reference pipeline (core/planning/reference_pipeline) or a
// trajectory (core/planning/trajectory).
#pragma once

#include "core/base/types.hpp"

namespace omnicaster {

struct Reference {
  Pose2 pose = Pose2::Zero();                  // x_d, world frame
  Twist twist = Twist::Zero();                 // ẋ_d in {B}
  TwistRate acceleration = TwistRate::Zero();  // ẍ_d in {B}: d/dt of the twist's components
};

}  // namespace omnicaster
