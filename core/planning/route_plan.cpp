#include "core/planning/route_plan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/base/check.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/math/golden_section.hpp"
#include "core/math/se2.hpp"
#include "core/planning/route_energy.hpp"
#include "core/planning/steer_along_path.hpp"

namespace omnicaster {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kRingSides = 16;       // an obstacle's grown outline in the visibility graph
constexpr double kCheckStep = 0.01;  // the footprint checked every this along a path [m]

double min_clearance_at(const Polygon& footprint, const Pose2& pose,
                        const std::vector<KeepOut>& obstacles, int* nearest = nullptr) {
  double least = kInfinity;
  const Polygon at = placed(footprint, pose);
  for (std::size_t j = 0; j < obstacles.size(); ++j) {
    const double c = clearance(at, obstacles[j]);
    if (c < least) {
      least = c;
      if (nearest) *nearest = static_cast<int>(j);
    }
  }
  return least;
}

double point_distance(const Eigen::Vector2d& p, const std::vector<KeepOut>& obstacles) {
  double least = kInfinity;
  for (const KeepOut& o : obstacles) least = std::min(least, segment_distance(p, p, o));
  return least;
}

// The corners of each obstacle grown by `grow`: a circumscribed 16-gon about a circle, and about
// each vertex of a polygon the arc between its edges' normals in steps of at most 22.5°.
std::vector<Eigen::Vector2d> ring_nodes(const std::vector<KeepOut>& obstacles, double grow) {
  std::vector<Eigen::Vector2d> nodes;
  const double step = 2.0 * std::numbers::pi / kRingSides;
  const double out = 1.0 / std::cos(step / 2.0);
  for (const KeepOut& o : obstacles) {
    if (o.polygon.empty()) {
      for (int k = 0; k < kRingSides; ++k) {
        const double a = step * k;
        nodes.push_back(o.centre +
                        (o.radius + grow) * out * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
      continue;
    }
    const Polygon& p = o.polygon;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Eigen::Vector2d prev = p[(k + p.size() - 1) % p.size()], v = p[k],
                            next = p[(k + 1) % p.size()];
      const double a0 = std::atan2(-(v - prev).x(), (v - prev).y());  // outward normals (ccw)
      double a1 = std::atan2(-(next - v).x(), (next - v).y());
      while (a1 < a0) a1 += 2.0 * std::numbers::pi;
      const int pieces = std::max(1, static_cast<int>(std::ceil((a1 - a0) / step)));
      const double r = grow / std::cos((a1 - a0) / pieces / 2.0);
      for (int j = 0; j <= pieces; ++j) {
        const double a = a0 + (a1 - a0) * j / pieces;
        nodes.push_back(v + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
    }
  }
  return nodes;
}

// The shortest way from a to b whose segments keep `needed` from every obstacle (less near a and
// b themselves, where the waypoint's own room is what there is): the corners between, or none.
std::optional<std::vector<Eigen::Vector2d>> detour(const Eigen::Vector2d& a,
                                                   const Eigen::Vector2d& b,
                                                   const std::vector<KeepOut>& obstacles,
                                                   double needed) {
  std::vector<Eigen::Vector2d> nodes{a, b};
  for (const Eigen::Vector2d& n : ring_nodes(obstacles, needed * 1.02)) {
    if (point_distance(n, obstacles) >= needed) nodes.push_back(n);
  }
  const double room_a = std::min(needed, point_distance(a, obstacles) * 0.999);
  const double room_b = std::min(needed, point_distance(b, obstacles) * 0.999);
  const std::size_t count = nodes.size();
  const auto clear = [&](std::size_t i, std::size_t j) {
    const double need = (i == 0 || j == 0) ? room_a : ((i == 1 || j == 1) ? room_b : needed);
    for (const KeepOut& o : obstacles) {
      if (segment_distance(nodes[i], nodes[j], o) < need) return false;
    }
    return true;
  };
  // Dijkstra over the complete graph of clear segments
  std::vector<double> distance(count, kInfinity);
  std::vector<std::size_t> previous(count, count);
  std::vector<bool> done(count, false);
  distance[0] = 0.0;
  for (;;) {
    std::size_t u = count;
    for (std::size_t i = 0; i < count; ++i) {
      if (!done[i] && distance[i] < kInfinity && (u == count || distance[i] < distance[u])) u = i;
    }
    if (u == count || u == 1) break;
    done[u] = true;
    for (std::size_t v = 0; v < count; ++v) {
      if (done[v] || v == u) continue;
      const double d = distance[u] + (nodes[v] - nodes[u]).norm();
      if (d < distance[v] && clear(u, v)) {
        distance[v] = d;
        previous[v] = u;
      }
    }
  }
  if (!std::isfinite(distance[1])) return std::nullopt;
  std::vector<Eigen::Vector2d> corners;
  for (std::size_t v = previous[1]; v != 0; v = previous[v]) corners.push_back(nodes[v]);
  std::reverse(corners.begin(), corners.end());
  return corners;
}

// Whether the straight move from one pose to the next (heading turning evenly) keeps `needed`.
bool straight_is_clear(const Polygon& footprint, const Pose2& from, const Pose2& to,
                       const std::vector<KeepOut>& obstacles, double needed) {
  const double length = (to.head<2>() - from.head<2>()).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / kCheckStep)));
  const double turn = wrap_angle(to[2] - from[2]);
  for (int k = 0; k <= steps; ++k) {
    const double f = static_cast<double>(k) / steps;
    const Pose2 pose(from[0] + f * (to[0] - from[0]), from[1] + f * (to[1] - from[1]),
                     from[2] + f * turn);
    if (min_clearance_at(footprint, pose, obstacles) < needed) return false;
  }
  return true;
}

// Headings for the knots: the fixed ones kept, the others interpolated along the chords between
// their fixed neighbours (unwrapped, each turn the shorter way); before the first fixed one and
// after the last, theirs.
void fill_headings(std::vector<Pose2>& knots, const std::vector<bool>& fixed) {
  std::vector<double> along(knots.size(), 0.0);
  for (std::size_t k = 1; k < knots.size(); ++k) {
    along[k] = along[k - 1] + (knots[k].head<2>() - knots[k - 1].head<2>()).norm();
  }
  std::vector<std::size_t> anchors;
  for (std::size_t k = 0; k < knots.size(); ++k) {
    if (fixed[k]) anchors.push_back(k);
  }
  if (anchors.empty()) return;
  for (std::size_t k = 0; k < knots.size(); ++k) {
    if (fixed[k]) continue;
    const auto next = std::upper_bound(anchors.begin(), anchors.end(), k);
    if (next == anchors.begin()) {
      knots[k][2] = knots[anchors.front()][2];
    } else if (next == anchors.end()) {
      knots[k][2] = knots[anchors.back()][2];
    } else {
      const std::size_t a = *(next - 1), b = *next;
      const double span = along[b] - along[a];
      const double f = span > 0.0 ? (along[k] - along[a]) / span : 0.5;
      knots[k][2] = knots[a][2] + f * wrap_angle(knots[b][2] - knots[a][2]);
    }
  }
}

// Drop a knot that repeats its predecessor's pose (a corner that is the waypoint itself).
void drop_repeats(std::vector<Pose2>& knots, std::vector<int>& waypoint_of) {
  for (std::size_t k = 1; k < knots.size();) {
    if ((knots[k] - knots[k - 1]).norm() < 1e-9) {
      if (waypoint_of[k] >= 0) waypoint_of[k - 1] = waypoint_of[k];
      knots.erase(knots.begin() + static_cast<std::ptrdiff_t>(k));
      waypoint_of.erase(waypoint_of.begin() + static_cast<std::ptrdiff_t>(k));
    } else {
      ++k;
    }
  }
}

std::string pose_text(const Pose2& p) {
  std::ostringstream s;
  s.precision(3);
  s << "(" << p[0] << ", " << p[1] << ")";
  return s.str();
}

}  // namespace

// The time-optimal plan.
static RoutePlanning fastest_plan(const RobotParams& params, const World& world, const Route& route,
                                  const PlanOptions& options) {
  const std::vector<RouteWaypoint>& wps = route.waypoints;
  expect(wps.size() >= 2, "a route of two waypoints or more");
  const int n = params.geometry.count;
  expect(route.start_steer.size() == 0 || route.start_steer.size() == n, "one angle per module");
  RoutePlan plan;
  plan.footprint = footprint_polygon(params);
  const double radius = circumradius(plan.footprint);
  const std::vector<KeepOut>& obstacles = route.obstacles;
  for (std::size_t k = 0; k < wps.size(); ++k) {
    int nearest = -1;
    if (min_clearance_at(plan.footprint, wps[k].pose, obstacles, &nearest) < 0.0) {
      return {std::nullopt,
              RouteProblem{static_cast<int>(k),
                           "the footprint there overlaps obstacle " + std::to_string(nearest)}};
    }
  }
  // the pieces, from stop to stop
  std::vector<std::size_t> stops{0};
  for (std::size_t k = 1; k + 1 < wps.size(); ++k) {
    if (wps[k].stop) stops.push_back(k);
  }
  stops.push_back(wps.size() - 1);
  ModuleVector steer = route.start_steer;
  double clock = 0.0;
  for (std::size_t piece = 0; piece + 1 < stops.size(); ++piece) {
    const std::size_t first = stops[piece], last = stops[piece + 1];
    // the knots: the waypoints and the corners around the obstacles between them
    std::vector<Pose2> knots;
    std::vector<int> waypoint_of;  // the waypoint each knot is, −1 for a corner
    std::vector<bool> fixed;
    for (std::size_t k = first; k <= last; ++k) {
      if (k > first) {
        const Pose2 &from = wps[k - 1].pose, &to = wps[k].pose;
        if (!obstacles.empty() &&
            !straight_is_clear(plan.footprint, from, to, obstacles, options.clearance)) {
          const auto corners =
              detour(from.head<2>(), to.head<2>(), obstacles, radius + options.clearance);
          if (!corners) {
            std::ostringstream why;
            why << "no way from waypoint " << k - 1 << " to waypoint " << k
                << " keeps the footprint clear of the obstacles (the gaps are narrower than the "
                   "disc that holds it, "
                << 2.0 * radius << " m across)";
            return {std::nullopt, RouteProblem{static_cast<int>(k), why.str()}};
          }
          for (const Eigen::Vector2d& c : *corners) {
            knots.emplace_back(c.x(), c.y(), 0.0);
            waypoint_of.push_back(-1);
            fixed.push_back(false);
          }
        }
      }
      knots.push_back(wps[k].pose);
      waypoint_of.push_back(static_cast<int>(k));
      fixed.push_back(!wps[k].free_heading || k == 0);
    }
    fill_headings(knots, fixed);
    drop_repeats(knots, waypoint_of);
    if (knots.size() < 2) {
      return {std::nullopt,
              RouteProblem{static_cast<int>(last), "the same pose as the waypoint before it"}};
    }
    // the spline, pulled back to its chords where its footprint comes too close
    std::optional<PosePath> path;
    double least = kInfinity;
    for (int round = 0; round <= 6; ++round) {
      path.emplace(knots, params.geometry.base_radius);
      least = kInfinity;
      std::vector<bool> close(knots.size(), false);
      if (!obstacles.empty()) {
        const std::vector<double>& ks = path->knot_parameters();
        const int steps = std::max(2, static_cast<int>(std::ceil(path->length() / kCheckStep)));
        for (int j = 0; j <= steps; ++j) {
          const double s = path->length() * j / steps;
          const double c = min_clearance_at(plan.footprint, path->pose(s), obstacles);
          least = std::min(least, c);
          if (c < options.clearance) {
            const auto it = std::upper_bound(ks.begin(), ks.end() - 1, s);
            close[static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - ks.begin() - 1))] =
                true;
          }
        }
      }
      if (least >= options.clearance || round == 6) break;
      std::vector<Pose2> finer;
      std::vector<int> finer_of;
      for (std::size_t k = 0; k < knots.size(); ++k) {
        finer.push_back(knots[k]);
        finer_of.push_back(waypoint_of[k]);
        if (k + 1 < knots.size() && close[k]) {
          Pose2 mid = 0.5 * (knots[k] + knots[k + 1]);
          mid[2] = knots[k][2] + 0.5 * wrap_angle(knots[k + 1][2] - knots[k][2]);
          finer.push_back(mid);
          finer_of.push_back(-1);
        }
      }
      knots = std::move(finer);
      waypoint_of = std::move(finer_of);
    }
    if (least < 0.0) {
      return {std::nullopt, RouteProblem{static_cast<int>(last),
                                         "the path from waypoint " + std::to_string(first) +
                                             " cannot keep its footprint clear of the "
                                             "obstacles (a turn too tight near them)"}};
    }
    plan.min_clearance = std::min(plan.min_clearance, least);
    // the casters: given, trailing the first motion, or as the last piece left them
    if (steer.size() == 0) {
      const Twist start = path->point(0.0).tangent;
      const double heading = std::atan2(start[1], start[0]);
      steer = trailing_steer(params, start, parallel_steer(params, heading));
    }
    // the waypoints' speed limits where they are on the path
    std::vector<double> limit_s, limit;
    for (std::size_t k = 0; k < knots.size(); ++k) {
      const int w = waypoint_of[k];
      if (w >= 0 && std::isfinite(wps[static_cast<std::size_t>(w)].max_speed)) {
        limit_s.push_back(path->knot_parameters()[k]);
        limit.push_back(wps[static_cast<std::size_t>(w)].max_speed);
      }
    }
    RouteTiming timed = time_path(params, world, *path, steer, limit_s, limit, options.timing);
    if (!timed.path) {
      return {std::nullopt,
              RouteProblem{static_cast<int>(first),
                           "at " + pose_text(timed.problem->pose) + ": " + timed.problem->why}};
    }
    steer = timed.path->points.back().point.steer;
    PlannedPiece p{std::move(*path), std::move(*timed.path), clock, static_cast<int>(first),
                   static_cast<int>(last)};
    clock += p.timed.time + 1e-3;
    plan.pieces.push_back(std::move(p));
  }
  plan.time = plan.pieces.back().start_time + plan.pieces.back().timed.time;
  return {std::move(plan), std::nullopt};
}

RoutePlanning plan_route(const RobotParams& params, const World& world, const Route& route,
                         const PlanOptions& options) {
  expect(options.weight >= 0.0, "a weight ≥ 0");
  // the fastest plan under the [limits] speeds scaled by k, its energy by the real motors
  const auto at_scale = [&](double k) {
    RobotParams scaled = params;
    scaled.limits.linear_speed *= k;
    scaled.limits.angular_speed *= k;
    RoutePlanning r = fastest_plan(scaled, world, route, options);
    if (r.plan) {
      r.plan->speed_scale = k;
      for (const PlannedPiece& piece : r.plan->pieces)
        r.plan->energy += path_energy(params, piece.timed);
    }
    return r;
  };
  RoutePlanning fastest = at_scale(1.0);
  if (options.objective == PlanObjective::time || !fastest.plan) return fastest;
  const auto cost = [&](const RoutePlanning& r) {
    return r.plan ? r.plan->energy + options.weight * r.plan->time : kInfinity;
  };
  const double k =
      golden_section([&](double k) { return cost(at_scale(k)); }, kMinSpeedScale, 1.0, 16);
  RoutePlanning best = at_scale(k);
  return cost(best) < cost(fastest) ? std::move(best) : std::move(fastest);
}

std::vector<TrajectorySample> plan_trajectory(const RoutePlan& plan, double step) {
  std::vector<TrajectorySample> out;
  const auto sample = [](double t, const PathPoint& p, double u, double w) {
    TrajectorySample s;
    s.t = t;
    s.pose = p.pose;
    s.twist = p.tangent * std::sqrt(std::max(w, 0.0));
    s.acceleration = p.tangent * u + p.curvature * w;
    return s;
  };
  double turns = 0.0;  // whole turns added to a piece's headings: continuous across stops
  for (std::size_t k = 0; k < plan.pieces.size(); ++k) {
    const PlannedPiece& piece = plan.pieces[k];
    const std::vector<TimedPoint>& points = piece.timed.points;
    const double start = k == 0 ? 0.0 : out.back().t + step;
    if (k > 0) {
      const double jump = out.back().pose[2] - (points.front().point.pose[2] + turns);
      turns += 2.0 * std::numbers::pi * std::round(jump / (2.0 * std::numbers::pi));
    }
    const std::size_t first = out.size();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const TimedPoint& p = points[i];
      // where s̈ changes, the interval before ends with its own acceleration, and the next one
      // begins a tenth of a control step later with its own: each piece of the interpolant then
      // has the accelerations of its interval, as the plan does, not a blend that overshoots
      if (i > 0 && i + 1 < points.size()) {
        const double before = points[i - 1].u;
        out.push_back(sample(start + p.t, p.point, before, p.w));
        if (std::abs(before - p.u) > 1e-9 * (std::abs(before) + std::abs(p.u))) {
          const double epsilon = 0.1 * step;
          const double ds = std::sqrt(std::max(p.w, 0.0)) * epsilon + 0.5 * p.u * epsilon * epsilon;
          PathPoint next = piece.path.point(p.s + ds);
          out.push_back(sample(start + p.t + epsilon, next, p.u, p.w + 2.0 * p.u * ds));
        }
        continue;
      }
      out.push_back(sample(start + p.t, p.point, p.u, p.w));
    }
    for (std::size_t i = first; i < out.size(); ++i) out[i].pose[2] += turns;
  }
  return out;
}

}  // namespace omnicaster
