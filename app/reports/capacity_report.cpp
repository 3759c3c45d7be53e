#include "app/reports/capacity_report.hpp"

#include <iomanip>
#include <ostream>
#include <sstream>

#include "app/reports/json_output.hpp"
#include "core/base/units.hpp"

namespace omnicaster {

namespace {

nlohmann::json degrees(const std::vector<double>& radians) {
  nlohmann::json out = nlohmann::json::array();
  for (const double r : radians) out.push_back(json_number(rad_to_deg(r)));
  return out;
}

nlohmann::json numbers(const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (const double v : values) out.push_back(json_number(v));
  return out;
}

nlohmann::json isotropic_json(const Isotropic& i) {
  return {{"value", json_number(i.value)}, {"direction_deg", json_number(rad_to_deg(i.direction))}};
}

std::string number(double v) {
  std::ostringstream os;
  os << std::setprecision(4) << v;
  return os.str();
}

}  // namespace

nlohmann::json capacity_json(const CapacityReport& r) {
  using nlohmann::json;
  const auto by_set = [&](const std::array<Extents, 3>& sets, const char* yaw) {
    json out = json::object();
    for (const ForceSet s : {ForceSet::actuators, ForceSet::grip, ForceSet::achievable}) {
      const Extents& e = sets[static_cast<std::size_t>(s)];
      out[std::string(kForceSets.name(s))] = {{"radial", numbers(e.radial)},
                                              {yaw, json_number(e.yaw)}};
    }
    return out;
  };
  const auto isotropic_by_set = [&](const std::array<Isotropic, 3>& sets) {
    json out = json::object();
    for (const ForceSet s : {ForceSet::actuators, ForceSet::grip, ForceSet::achievable}) {
      out[std::string(kForceSets.name(s))] = isotropic_json(sets[static_cast<std::size_t>(s)]);
    }
    return out;
  };
  return {
      {"directions_deg", degrees(r.sets.directions)},
      {"velocity",
       {{"radial", numbers(r.sets.velocity.radial)},
        {"yaw_rate", json_number(r.sets.velocity.yaw)}}},
      {"wrench", by_set(r.sets.wrench, "yaw")},
      {"acceleration", by_set(r.sets.acceleration, "yaw")},
      {"isotropic",
       {{"velocity", isotropic_json(r.velocity)},
        {"wrench", isotropic_by_set(r.wrench)},
        {"acceleration", isotropic_by_set(r.acceleration)}}},
      {"max_slope_deg",
       {{"headings_deg", degrees(r.slope_headings)}, {"slope_deg", degrees(r.slopes)}}},
  };
}

void print_capacity(std::ostream& out, const CapacityReport& r) {
  const std::vector<double>& dirs = r.sets.directions;
  out << "\ncapacity (largest extent along each planar direction, ω, moment or α zero):\n"
      << "  direction°   v [m/s]   F act [N]  F grip [N]   F ach [N]  a act [m/s²]  a grip  a "
         "ach\n";
  for (std::size_t k = 0; k < dirs.size(); k += 3) {
    const auto at = [&](const std::array<Extents, 3>& s, ForceSet set) {
      return s[static_cast<std::size_t>(set)].radial[k];
    };
    out << column(number(rad_to_deg(dirs[k])), 11) << column(number(r.sets.velocity.radial[k]), 10)
        << column(number(at(r.sets.wrench, ForceSet::actuators)), 12)
        << column(number(at(r.sets.wrench, ForceSet::grip)), 12)
        << column(number(at(r.sets.wrench, ForceSet::achievable)), 12)
        << column(number(at(r.sets.acceleration, ForceSet::actuators)), 14)
        << column(number(at(r.sets.acceleration, ForceSet::grip)), 8)
        << column(number(at(r.sets.acceleration, ForceSet::achievable)), 7) << '\n';
  }
  const Isotropic& worst = r.acceleration[static_cast<std::size_t>(ForceSet::achievable)];
  out << "  yaw: " << number(r.sets.velocity.yaw) << " rad/s, "
      << number(r.sets.wrench[static_cast<std::size_t>(ForceSet::achievable)].yaw)
      << " N m achievable, "
      << number(r.sets.acceleration[static_cast<std::size_t>(ForceSet::achievable)].yaw)
      << " rad/s² achievable\n"
      << "  isotropic: " << number(r.velocity.value) << " m/s (at "
      << number(rad_to_deg(r.velocity.direction)) << "°), achievable " << number(worst.value)
      << " m/s² (at " << number(rad_to_deg(worst.direction)) << "°)\n";
  double lo = 90, hi = 0, at_lo = 0;
  for (std::size_t k = 0; k < r.slopes.size(); ++k) {
    const double s = rad_to_deg(r.slopes[k]);
    if (s < lo) lo = s, at_lo = rad_to_deg(r.slope_headings[k]);
    hi = std::max(hi, s);
  }
  if (!r.slopes.empty()) {
    out << "  steepest slope held: " << number(lo) << "° (heading " << number(at_lo) << "°) to "
        << number(hi) << "°\n";
  }
}

}  // namespace omnicaster
