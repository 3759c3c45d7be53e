// The places a route keeps out of, and the base's outline (core/README.md, Routes): planar
// geometry in the world frame. An obstacle is a circle or a convex polygon; the base's footprint
// is a convex polygon in {B} (the robot file's [footprint], else the hull of the discs its wheels
// sweep as they steer, plus a margin), placed at a pose.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

using Polygon = std::vector<Eigen::Vector2d>;  // counter-clockwise vertices

struct KeepOut {
  // a circle when `polygon` is empty
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
  Polygon polygon;
};

// The default footprint's margin beyond the wheels' swept discs [m].
inline constexpr double kFootprintMargin = 0.02;

// The robot's footprint in {B}: params.footprint, else the convex hull of every wheel's swept
// disc (radius b_i + r_i about its steer axis, a 16-gon around it) grown by kFootprintMargin.
Polygon footprint_polygon(const RobotParams& params);

// The convex hull of `points`, counter-clockwise, no three vertices on a line (monotone chain).
Polygon convex_hull(std::vector<Eigen::Vector2d> points);
// Whether `polygon` is convex and counter-clockwise with a positive area.
bool is_convex(const Polygon& polygon);
// The polygon in {B} placed at `pose` in the world.
Polygon placed(const Polygon& polygon, const Pose2& pose);
// The largest distance of a vertex from the origin: the radius of the disc about {B} that holds it.
double circumradius(const Polygon& polygon);

// The signed distance between a convex polygon and an obstacle: the gap between them, or, where
// they overlap, minus how far they overlap along the axis that separates them best.
double clearance(const Polygon& convex, const KeepOut& obstacle);
// The distance from the segment a–b to the obstacle (0 where it touches or crosses it).
double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const KeepOut& obstacle);

}  // namespace omnicaster
