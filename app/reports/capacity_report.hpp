// The capacity report of `analyze --capacity` (README.md, Capacity): core's sets as JSON and as a
// table.
#pragma once

#include <iosfwd>

#include <nlohmann/json.hpp>

#include "core/analyses/capacity.hpp"

namespace omnicaster {

// The `capacity` object of `analyze --json`: directions and headings in degrees, extents in SI.
nlohmann::json capacity_json(const CapacityReport& report);
// The same as a table, every 30° of the 36 directions.
void print_capacity(std::ostream& out, const CapacityReport& report);

}  // namespace omnicaster
