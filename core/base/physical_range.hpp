// A quantity's physical range: what a real base, floor or run can have, generously. Every number a
// user gives is checked against one where it is read, so that nothing beyond it can overflow the
// mathematics into inf or NaN downstream (app/cli/README.md, Physical ranges).
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <string_view>

namespace omnicaster {

struct PhysicalRange {
  double min = 0.0;
  double max = 0.0;
  std::string_view unit;   // "m", "kg m²", "" for a pure number
  bool above_min = false;  // (min, max]: the minimum itself excluded (an efficiency above 0)

  bool contains(double v) const {
    return std::isfinite(v) && (above_min ? v > min : v >= min) && v <= max;
  }

  // "0.01 to 10 m", "(0, 1]" (0 itself excluded), "±180°".
  std::string text() const {
    std::ostringstream os;
    if (above_min) {
      os << "(" << min << ", " << max << "]";
    } else if (min == -max) {
      os << "±" << max;
    } else {
      os << min << " to " << max;
    }
    if (!unit.empty()) os << (unit == "°" ? "" : " ") << unit;
    return os.str();
  }
};

// "" when `v` is within `range`, else "must be within <range> (a physical range), got <v>".
inline std::string range_problem(double v, const PhysicalRange& range) {
  if (range.contains(v)) return {};
  std::ostringstream os;
  os << "must be within " << range.text() << " (a physical range), got " << v;
  return os.str();
}

}  // namespace omnicaster
