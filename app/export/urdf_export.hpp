// The robot as URDF (README.md, Export): the Bullet vehicle's bodies and joints, for ROS.
#pragma once

#include <string>

#include "core/model/robot_params.hpp"

namespace omnicaster {

// The whole URDF document, a header comment saying what it holds and what it leaves out.
std::string urdf_text(const RobotParams& params);

}  // namespace omnicaster
