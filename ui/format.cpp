#include "ui/format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace omnicaster {

std::string format_value(const char* format, double value) {
  if (!std::isfinite(value)) return std::isnan(value) ? "NaN" : value > 0 ? "∞" : "−∞";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  const std::string s = buffer;
  if (s.empty() || s[0] != '-') return s;
  // -0.000 prints as 0.000
  if (s.find_first_not_of("-0.") == std::string::npos) return s.substr(1);
  return "−" + s.substr(1);
}

std::string format_number(double value, int decimals) {
  const std::string format = "%." + std::to_string(std::clamp(decimals, 0, 12)) + "f";
  return format_value(format.c_str(), value);
}

}  // namespace omnicaster
