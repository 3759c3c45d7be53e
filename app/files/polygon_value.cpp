#include "app/files/polygon_value.hpp"

#include <algorithm>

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

}  // namespace omnicaster
