#include "app/files/polygon_value.hpp"

#include <algorithm>

#include "core/model/motion_ranges.hpp"

namespace omnicaster {

Polygon convex_polygon_of(const toml::node& node, const std::string& key,
                          const PhysicalRange& range, const toml_helpers::Locator& at) {
  const toml::array* corners = node.as_array();
  if (corners == nullptr || corners->size() < 3)
    at.fail(&node, key + ": expected 3 or more [x, y] corners");
  Polygon out;
  for (std::size_t k = 0; k < corners->size(); ++k) {
    const std::vector<double> xy = toml_helpers::numbers_of(
        *corners->get(k), key + "[" + std::to_string(k) + "]", 2, "x, y", range, at);
    out.emplace_back(xy[0], xy[1]);
  }
  if (!is_convex(out)) std::reverse(out.begin(), out.end());
  if (!is_convex(out)) {
    at.fail(&node, key +
                       ": not a convex polygon (its corners in order around it; a concave "
                       "shape as several convex ones)");
  }
  return out;
}

KeepOut keep_out_of(const toml::table& table, const std::string& name,
                    const toml_helpers::Locator& at) {
  constexpr PhysicalRange kRadiusRange{0.0, 1e4, "m", true};
  const toml::node* circle = table.get("circle");
  const toml::node* polygon = table.get("polygon");
  if ((circle == nullptr) == (polygon == nullptr))
    at.fail(&table, name + ": give one of circle = [x, y, radius] or polygon = [[x, y], ...]");
  KeepOut o;
  if (polygon != nullptr) {
    o.polygon = convex_polygon_of(*polygon, name + ".polygon", kPositionRange, at);
    return o;
  }
  const toml::array* c = circle->as_array();
  if (c == nullptr || c->size() != 3)
    at.fail(circle, name + ".circle: expected 3 numbers (x, y, radius)");
  o.centre = {toml_helpers::number_in(*c->get(0), name + ".circle[0]", kPositionRange, at),
              toml_helpers::number_in(*c->get(1), name + ".circle[1]", kPositionRange, at)};
  o.radius = toml_helpers::number_in(*c->get(2), name + ".circle[2]", kRadiusRange, at);
  return o;
}

}  // namespace omnicaster
