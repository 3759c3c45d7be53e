#include "core/model/robot_ranges.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace omnicaster {

namespace {

// Generous bounds: from a toy on a desk to a loaded factory cart, and nothing a double cannot
// square, invert or multiply by another without overflow.
constexpr std::array kRanges = {
    KeyRange{"geometry.radius", {0.01, 10.0, "m"}},
    KeyRange{"geometry.angles_deg", {-360.0, 360.0, "°"}},
    KeyRange{"geometry.wheel_radius", {0.005, 2.0, "m"}},
    KeyRange{"geometry.caster_offset", {0.0005, 2.0, "m"}},
    KeyRange{"module.angle_deg", {-360.0, 360.0, "°"}},
    KeyRange{"module.radius", {0.01, 10.0, "m"}},
    KeyRange{"module.wheel_radius", {0.005, 2.0, "m"}},
    KeyRange{"module.caster_offset", {0.0005, 2.0, "m"}},
    KeyRange{"module.steer_offset_deg", {-180.0, 180.0, "°"}},
    KeyRange{"mass.wheel", {0.0, 1000.0, "kg"}},
    KeyRange{"mass.module", {0.0, 1000.0, "kg"}},
    KeyRange{"mass.wheel_spin_inertia", {0.0, 100.0, "kg m²"}},
    KeyRange{"mass.wheel_yaw_inertia", {0.0, 100.0, "kg m²"}},
    KeyRange{"mass.module_radius", {0.0, 10.0, "m"}},
    KeyRange{"mass.module_yaw_inertia", {0.0, 1000.0, "kg m²"}},
    KeyRange{"mass.chassis", {0.0, 1e5, "kg"}},
    KeyRange{"mass.chassis_yaw_inertia", {0.0, 1e6, "kg m²"}},
    KeyRange{"mass.chassis_offset", {-10.0, 10.0, "m"}},
    KeyRange{"mass.com_height", {0.001, 10.0, "m"}},
    KeyRange{"footprint.polygon", {-100.0, 100.0, "m"}},
    KeyRange{"limits.steer_rate", {0.001, 1000.0, "rad/s"}},
    KeyRange{"limits.drive_rate", {0.001, 1e4, "rad/s"}},
    KeyRange{"limits.steer_torque", {0.001, 1e5, "N m"}},
    KeyRange{"limits.drive_torque", {0.001, 1e5, "N m"}},
    KeyRange{"limits.linear_speed", {0.001, 100.0, "m/s"}},
    KeyRange{"limits.angular_speed", {0.001, 100.0, "rad/s"}},
    KeyRange{"limits.linear_acceleration", {0.001, 1000.0, "m/s²"}},
    KeyRange{"limits.angular_acceleration", {0.001, 1000.0, "rad/s²"}},
    KeyRange{"limits.command_timeout", {0.001, 3600.0, "s"}},
    KeyRange{"controller.kp", {0.0, 1e6, "1/s²"}},
    KeyRange{"controller.kv", {0.0, 1e4, "1/s"}},
    KeyRange{"controller.pose_gain", {0.0, 1000.0, "1/s"}},
    KeyRange{"controller.rolling_resistance", {0.0, 1.0, ""}},
    KeyRange{"controller.internal_damping", {0.0, 1e6, "N s/m"}},
    KeyRange{"controller.truss_tensions", {-1e6, 1e6, "N"}},
    KeyRange{"suspension.stiffness", {1.0, 1e9, "N/m"}},
    KeyRange{"suspension.damping", {0.0, 1e7, "N s/m"}},
    KeyRange{"suspension.travel", {1e-4, 1.0, "m"}},
    KeyRange{"sensors.steer_counts", {0.0, 1e9, "counts/turn"}},
    KeyRange{"sensors.drive_counts", {0.0, 1e9, "counts/turn"}},
    KeyRange{"motors.gear_ratio", {0.01, 1e4, ""}},
    KeyRange{"motors.stall_torque", {1e-6, 1e4, "N m"}},
    KeyRange{"motors.peak_torque", {1e-6, 1e4, "N m"}},
    KeyRange{"motors.continuous_torque", {1e-6, 1e4, "N m"}},
    KeyRange{"motors.no_load_speed", {1.0, 1e6, "rpm"}},
    KeyRange{"motors.rotor_inertia", {0.0, 1.0, "kg m²"}},
    KeyRange{"motors.efficiency", {0.0, 1.0, "", true}},
    KeyRange{"motors.torque_constant", {1e-6, 100.0, "N m/A"}},
    KeyRange{"motors.velocity_bandwidth", {0.01, 1000.0, "Hz"}},
};

}  // namespace

std::span<const KeyRange> robot_key_ranges() {
  return kRanges;
}

const PhysicalRange& robot_key_range(std::string_view key) {
  const auto it = std::ranges::find(kRanges, key, &KeyRange::key);
  if (it == kRanges.end()) {
    throw std::invalid_argument("robot_key_range: no range for '" + std::string(key) + "'");
  }
  return it->range;
}

}  // namespace omnicaster
