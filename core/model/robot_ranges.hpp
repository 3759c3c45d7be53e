// The physical range of every number a robot file holds (app/cli/README.md, Physical ranges),
// keyed as the file writes it ("geometry.radius", "motors.drive.gear_ratio"; a [[module]] table's
// keys as "module.radius"). validate() checks each against its range.
#pragma once

#include <span>
#include <string_view>

#include "core/base/physical_range.hpp"

namespace omnicaster {

struct KeyRange {
  std::string_view key;
  PhysicalRange range;
};

// Every key's range, in the robot file's order.
std::span<const KeyRange> robot_key_ranges();

// The range of `key` (one of robot_key_ranges()). @throws std::invalid_argument for another key.
const PhysicalRange& robot_key_range(std::string_view key);

}  // namespace omnicaster
