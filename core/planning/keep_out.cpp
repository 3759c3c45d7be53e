#include "core/planning/keep_out.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

#include "core/model/module_geometry.hpp"

namespace omnicaster {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double segment_segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  if (segments_cross(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

// The signed distance from p to a convex counter-clockwise polygon (negative inside).
double point_polygon_distance(const Polygon& polygon, const Eigen::Vector2d& p) {
  double inside = -std::numeric_limits<double>::infinity(),
         outside = std::numeric_limits<double>::infinity();
  bool is_inside = true;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& a = polygon[k];
    const Eigen::Vector2d& b = polygon[(k + 1) % polygon.size()];
    const Eigen::Vector2d edge = b - a;
    const double side = cross(edge, p - a) / edge.norm();  // > 0: on the inner side
    if (side < 0.0) is_inside = false;
    inside = std::max(inside, -side);
    outside = std::min(outside, point_segment_distance(p, a, b));
  }
  return is_inside ? inside : outside;
}

// The largest separation of two convex polygons along their edges' normals (> 0: apart).
double separation(const Polygon& p, const Polygon& q) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Polygon* edges : {&p, &q}) {
    const Polygon& other = edges == &p ? q : p;
    for (std::size_t k = 0; k < edges->size(); ++k) {
      const Eigen::Vector2d a = (*edges)[k], b = (*edges)[(k + 1) % edges->size()];
      const Eigen::Vector2d normal = Eigen::Vector2d(b.y() - a.y(), a.x() - b.x()).normalized();
      double least = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& v : other) least = std::min(least, normal.dot(v - a));
      best = std::max(best, least);
    }
  }
  return best;
}

}  // namespace

Polygon convex_hull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  Polygon hull(2 * points.size());
  std::size_t k = 0;
  for (const Eigen::Vector2d& p : points) {  // lower
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

bool is_convex(const Polygon& polygon) {
  if (polygon.size() < 3) return false;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& a = polygon[k];
    const Eigen::Vector2d& b = polygon[(k + 1) % polygon.size()];
    const Eigen::Vector2d& c = polygon[(k + 2) % polygon.size()];
    if (!(cross(b - a, c - b) > 0.0)) return false;
  }
  // one turn, not several: the turning angles sum to 2π
  double turning = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d e1 = polygon[(k + 1) % polygon.size()] - polygon[k];
    const Eigen::Vector2d e2 =
        polygon[(k + 2) % polygon.size()] - polygon[(k + 1) % polygon.size()];
    turning += std::atan2(cross(e1, e2), e1.dot(e2));
  }
  return std::abs(turning - 2.0 * std::numbers::pi) < 1e-6;
}

Polygon footprint_polygon(const RobotParams& params) {
  if (!params.footprint.empty()) return params.footprint;
  std::vector<Eigen::Vector2d> points;
  constexpr int kSides = 16;
  for (int i = 0; i < params.geometry.count; ++i) {
    const ModuleGeometry g = module_geometry(params, i);
    // a 16-gon circumscribed about the swept disc grown by the margin
    const double radius =
        (g.caster_offset + g.wheel_radius + kFootprintMargin) / std::cos(std::numbers::pi / kSides);
    for (int k = 0; k < kSides; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / kSides;
      points.push_back(steer_axis(g) + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
  }
  return convex_hull(std::move(points));
}

Polygon placed(const Polygon& polygon, const Pose2& pose) {
  const Eigen::Rotation2Dd rotation(pose[2]);
  Polygon out;
  out.reserve(polygon.size());
  for (const Eigen::Vector2d& v : polygon) out.push_back(pose.head<2>() + rotation * v);
  return out;
}

double circumradius(const Polygon& polygon) {
  double r = 0.0;
  for (const Eigen::Vector2d& v : polygon) r = std::max(r, v.norm());
  return r;
}

double clearance(const Polygon& convex, const KeepOut& obstacle) {
  if (obstacle.polygon.empty())
    return point_polygon_distance(convex, obstacle.centre) - obstacle.radius;
  const double apart = separation(convex, obstacle.polygon);
  if (apart < 0.0) return apart;
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < convex.size(); ++i) {
    for (std::size_t j = 0; j < obstacle.polygon.size(); ++j) {
      gap = std::min(gap, segment_segment_distance(
                              convex[i], convex[(i + 1) % convex.size()], obstacle.polygon[j],
                              obstacle.polygon[(j + 1) % obstacle.polygon.size()]));
    }
  }
  return gap;
}

double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const KeepOut& obstacle) {
  if (obstacle.polygon.empty()) {
    return std::max(0.0, point_segment_distance(obstacle.centre, a, b) - obstacle.radius);
  }
  if (point_polygon_distance(obstacle.polygon, a) <= 0.0) return 0.0;
  double gap = std::numeric_limits<double>::infinity();
  const Polygon& p = obstacle.polygon;
  for (std::size_t j = 0; j < p.size(); ++j) {
    gap = std::min(gap, segment_segment_distance(a, b, p[j], p[(j + 1) % p.size()]));
  }
  return gap;
}

}  // namespace omnicaster
