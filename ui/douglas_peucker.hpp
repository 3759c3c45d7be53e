// Douglas–Peucker simplification of a polyline: which points to keep so that every dropped point
// lies within `tolerance` of the segment between the kept points around it (the ends always kept).
// A straight or flat stretch becomes one segment: on llvmpipe a line costs about a microsecond per
// triangle, so the plots' time series and the floor's trails are drawn simplified.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace omnicaster {

// `xy(point)` gives a point's coordinates as a std::pair<double, double>. Returns one flag per
// point (1: kept).
template <typename Point, typename XY>
std::vector<char> douglas_peucker(std::span<const Point> points, double tolerance, XY xy) {
  const std::size_t n = points.size();
  std::vector<char> keep(n, 1);
  if (n < 3) return keep;
  std::fill(keep.begin() + 1, keep.end() - 1, 0);
  // keep the point farthest from the chord of each span while it is farther than the tolerance
  // (a stack of spans instead of recursion)
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, n - 1}};
  while (!spans.empty()) {
    const auto [first, last] = spans.back();
    spans.pop_back();
    const auto [ax, ay] = xy(points[first]);
    const auto [bx, by] = xy(points[last]);
    const double cx = bx - ax, cy = by - ay;
    const double chord2 = cx * cx + cy * cy;
    double farthest = -1.0;
    std::size_t at = first;
    for (std::size_t k = first + 1; k < last; ++k) {
      const auto [px, py] = xy(points[k]);
      const double dx = px - ax, dy = py - ay;
      // the distance to the chord as a segment, so a path that doubles back on itself keeps its
      // turning point
      const double u = chord2 > 0 ? std::clamp((dx * cx + dy * cy) / chord2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(dx - u * cx, dy - u * cy);
      if (d > farthest) farthest = d, at = k;
    }
    if (farthest > tolerance) {
      keep[at] = 1;
      if (at - first > 1) spans.emplace_back(first, at);
      if (last - at > 1) spans.emplace_back(at, last);
    }
  }
  return keep;
}

}  // namespace omnicaster
