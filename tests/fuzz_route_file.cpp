// libFuzzer target for route files (seeded with assets/routes): the input is a route file, read as
// if it sat in assets/routes/ (so `robot = "paper-4-motors"` names a shipped robot), and, when it
// is small (up to 6 waypoints and 6 obstacles), planned. Bad input must end in an InputError; any
// other exception, crash or sanitizer report is a bug, and so is a plan whose time is not a
// positive finite number.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "app/files/route_file.hpp"
#include "app/reports/route_report.hpp"

#ifndef OMNICASTER_ASSET_DIR
#error "OMNICASTER_ASSET_DIR must be defined as a string literal: the source tree's assets/ folder"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace oc = omnicaster;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path routes = std::filesystem::path(OMNICASTER_ASSET_DIR) / "routes";
  try {
    const oc::RouteFile route = oc::parse_route_toml(text, "fuzz.toml", routes);
    if (route.route.waypoints.size() > 6 || route.route.obstacles.size() > 6) return 0;
    const oc::RoutePlanReport report = oc::plan_route_file(route, {});
    if (!(std::isfinite(report.plan.time) && report.plan.time > 0.0)) __builtin_trap();
  } catch (const omnicaster::InputError&) {
    // refused with a message: the expected outcome for bad input
  }
  return 0;
}
