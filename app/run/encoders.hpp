// What the controller and the odometry read of the joints (README.md, Robot files, [sensors]):
// the steer angles and the joint rates through the encoders, and a steer fault's offset.
#pragma once

#include <optional>

#include "app/files/demo_script.hpp"
#include "core/types.hpp"
#include "sim/vehicle.hpp"

namespace omnicaster {

struct JointReading {
  ModuleVector steer;  // φ_i as read [rad]
  JointVector rates;   // (ρ̇_1, φ̇_1, …) as read [rad/s]
};

// Ideal encoders (0 counts) pass the physics' angles and rates through. With counts per
// revolution, each angle is rounded to a count and each rate is the change of the count over the
// step, as a real encoder read at the control rate gives them (the first read, with nothing to
// difference, gives the physics' rates).
class Encoders {
 public:
  Encoders(const Sensors& sensors, int modules);

  JointReading read(const VehicleState& state, const std::optional<SteerFault>& fault, double dt);

 private:
  Sensors sensors_;
  JointVector last_angles_;  // the counted angles of the last read (drive, steer per module)
  bool primed_ = false;
};

}  // namespace omnicaster
