#include "core/planning/driven_route.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "core/base/check.hpp"

namespace omnicaster {

namespace {

// The kept poses of poses[first..last] (both kept): split at the pose worst off the chord between
// the kept ones around it, in distance or heading, while any is beyond its tolerance.
void simplify(std::span<const DrivenPose> poses, std::size_t first, std::size_t last,
              const DrivenRouteOptions& o, std::vector<char>& keep) {
  std::vector<std::pair<std::size_t, std::size_t>> spans{{first, last}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    const Eigen::Vector2d pa = poses[a].pose.head<2>(), chord = poses[b].pose.head<2>() - pa;
    const double chord2 = chord.squaredNorm();
    double worst = 1.0;
    std::size_t at = a;
    for (std::size_t k = a + 1; k < b; ++k) {
      const Eigen::Vector2d d = poses[k].pose.head<2>() - pa;
      const double u = chord2 > 0.0 ? std::clamp(d.dot(chord) / chord2, 0.0, 1.0) : 0.0;
      const double off = (d - u * chord).norm() / o.tolerance;
      const double heading = poses[a].pose.z() + u * (poses[b].pose.z() - poses[a].pose.z());
      const double turn = std::abs(poses[k].pose.z() - heading) / o.heading_tolerance;
      if (std::max(off, turn) > worst) worst = std::max(off, turn), at = k;
    }
    if (at == a) continue;
    keep[at] = 1;
    if (at - a > 1) spans.emplace_back(a, at);
    if (b - at > 1) spans.emplace_back(at, b);
  }
}

}  // namespace

std::vector<RouteWaypoint> route_from_drive(std::span<const DrivenPose> poses,
                                            const DrivenRouteOptions& o) {
  expect(poses.size() >= 2, "two driven poses or more");
  expect(o.tolerance > 0.0 && o.heading_tolerance > 0.0, "positive tolerances");
  const std::size_t n = poses.size();
  // headings unwrapped along the drive
  std::vector<DrivenPose> unwrapped(poses.begin(), poses.end());
  for (std::size_t k = 1; k < n; ++k) {
    const double step =
        std::remainder(poses[k].pose.z() - poses[k - 1].pose.z(), 2.0 * std::numbers::pi);
    unwrapped[k].pose.z() = unwrapped[k - 1].pose.z() + step;
  }
  // the stops: the middle of each still stretch of stop_time or more (the ends are stops anyway)
  std::vector<char> keep(n, 0), stop(n, 0);
  keep.front() = keep.back() = stop.front() = stop.back() = 1;
  for (std::size_t k = 0; k < n;) {
    if (!poses[k].still) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end + 1 < n && poses[end + 1].still) ++end;
    if (poses[end].t - poses[k].t >= o.stop_time && k > 0 && end + 1 < n) {
      const std::size_t middle = (k + end) / 2;
      keep[middle] = stop[middle] = 1;
    }
    k = end + 1;
  }
  // between stops, the fewest poses within the tolerances
  for (std::size_t a = 0; a + 1 < n;) {
    std::size_t b = a + 1;
    while (!stop[b]) ++b;
    simplify(unwrapped, a, b, o, keep);
    a = b;
  }
  std::vector<RouteWaypoint> out;
  for (std::size_t k = 0; k < n; ++k) {
    if (!keep[k]) continue;
    RouteWaypoint w;
    w.pose = unwrapped[k].pose;
    w.stop = stop[k] != 0;
    const bool close = !out.empty() &&
                       (w.pose.head<2>() - out.back().pose.head<2>()).norm() < o.min_spacing &&
                       std::abs(w.pose.z() - out.back().pose.z()) < o.heading_tolerance;
    if (!close) {
      out.push_back(w);
    } else if (k + 1 == n && out.size() > 1) {
      out.back() = w;  // the end replaces the waypoint just before it
    } else {
      out.back().stop = out.back().stop || w.stop;
    }
  }
  return out;
}

}  // namespace omnicaster
