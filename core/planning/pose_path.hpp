// A path through poses (core/README.md, Routes): x(s) = (x, y, θ) in the world frame, a natural
// cubic spline per component through the knots, C² along the whole path, with s the cumulative
// chord length in the metric ds² = dx² + dy² + (L dθ)² (L a length of the base, so that a turn on
// the spot has a length too). The headings are unwrapped along the knots, each turn the shorter
// way. At a knot's ends the spline is natural (x″ = 0): a path of two knots is a straight line.
#pragma once

#include <vector>

#include "core/base/types.hpp"
#include "core/planning/path_constraints.hpp"

namespace omnicaster {

class PosePath {
 public:
  // @pre two knots or more, no two consecutive ones equal; length_scale > 0.
  PosePath(const std::vector<Pose2>& knots, double length_scale);

  double length() const { return knot_s_.back(); }
  // the knots' parameters s_k (0 … length())
  const std::vector<double>& knot_parameters() const { return knot_s_; }
  // x(s) and its first two derivatives in s, world frame; s clamped to [0, length()].
  Pose2 pose(double s) const;
  Eigen::Vector3d first(double s) const;
  Eigen::Vector3d second(double s) const;

  // The point at s with the body-frame quantities the timing needs (steer left empty).
  PathPoint point(double s) const;

 private:
  struct Cubic {
    Eigen::Vector3d c0, c1, c2, c3;  // in (s − s_k)
  };
  int piece(double s) const;
  std::vector<double> knot_s_;
  std::vector<Cubic> pieces_;
};

}  // namespace omnicaster
