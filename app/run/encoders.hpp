// What the controller and the odometry read of the joints (README.md, Robot files, [sensors]):
// the steer angles and the joint rates through the encoders, and a steer fault's offset.
#pragma once

#include <optional>

#include "app/files/demo_script.hpp"
#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"
#include "sim/vehicle.hpp"

namespace omnicaster {

struct JointReading {
  ModuleVector steer;  // φ_i as read [rad]
  JointVector rates;   // (ρ̇_1, φ̇_1, …) as read [rad/s]
  // (ρ_1, φ_1, …) as the encoders count them, the plant's steer zero errors in, before the
  // robot file's correction and any fault [rad]: what a calibration reads
  JointVector angles;
};

// Ideal encoders (0 counts) pass the physics' angles and rates through. With counts per
// revolution, each angle is rounded to a count and each rate is the change of the count over the
// step, as a real encoder read at the control rate gives them (the first read, with nothing to
// difference, gives the physics' rates). A steer encoder zeroed off by the plant's
// steer_offset_i counts φ_i + steer_offset_i; the controller takes the robot file's
// steer_offset_i off what it reads (the two cancel when the file describes the plant).
class Encoders {
 public:
  // `sensors` and `plant` of the base as built, `model` the robot the controller believes.
  Encoders(const Sensors& sensors, const Geometry& plant, const Geometry& model);

  JointReading read(const VehicleState& state, const std::optional<SteerFault>& fault, double dt);

 private:
  Sensors sensors_;
  ModuleVector zero_error_;  // the plant's steer encoder zero errors [rad]
  ModuleVector correction_;  // what the controller takes off [rad]
  JointVector last_angles_;  // the counted angles of the last read (drive, steer per module)
  bool primed_ = false;
};

}  // namespace omnicaster
