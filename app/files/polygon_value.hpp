// A convex polygon given in a TOML file as `[[x, y], …]` (a robot's [footprint], a route's
// obstacle): three or more corners, each within a physical range, in order around it either way
// (kept counter-clockwise, as core/planning/keep_out.hpp takes it); and a keep-out area, one
// circle or one such polygon (a route's [[obstacle]], a world's keep_out obstacle).
#pragma once

#include <string>

#include <toml++/toml.h>

#include "app/files/toml_helpers.hpp"
#include "core/base/physical_range.hpp"
#include "core/planning/keep_out.hpp"

namespace omnicaster {

// The polygon at `node`, the value of `key` ("footprint.polygon"); a corner's errors name
// key[k], a coordinate's key[k][i].
// @throws InputError at the line of what is wrong: not an array of 3 or more corners, a corner
//   not two numbers within `range`, corners that do not make a convex polygon.
Polygon convex_polygon_of(const toml::node& node, const std::string& key,
                          const PhysicalRange& range, const toml_helpers::Locator& at);

// The keep-out area of `table` (`name` is "obstacle[2]" in errors): `circle = [x, y, radius]` or
// `polygon = [[x, y], …]`, in the world [m]. The caller checks the table's other keys.
// @throws InputError at the line: neither or both shapes, a wrong size, a number out of range.
KeepOut keep_out_of(const toml::table& table, const std::string& name,
                    const toml_helpers::Locator& at);

}  // namespace omnicaster
