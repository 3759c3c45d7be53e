#include "core/planning/pose_path.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/check.hpp"
#include "core/math/se2.hpp"

namespace omnicaster {

PosePath::PosePath(const std::vector<Pose2>& knots, double length_scale) {
  expect(knots.size() >= 2 && length_scale > 0.0, "two knots or more and a length scale");
  const std::size_t m = knots.size();
  std::vector<Eigen::Vector3d> y(m);
  y[0] = knots[0];
  for (std::size_t k = 1; k < m; ++k) {
    y[k] = knots[k];
    y[k][2] = y[k - 1][2] + wrap_angle(knots[k][2] - y[k - 1][2]);
  }
  knot_s_.assign(m, 0.0);
  for (std::size_t k = 1; k < m; ++k) {
    const Eigen::Vector3d d = y[k] - y[k - 1];
    const double chord = std::hypot(d[0], d[1], length_scale * d[2]);
    expect(chord > 0.0, "consecutive knots differ");
    knot_s_[k] = knot_s_[k - 1] + chord;
  }
  // natural cubic spline: second derivatives M_k from the tridiagonal system (Thomas algorithm)
  std::vector<Eigen::Vector3d> second(m, Eigen::Vector3d::Zero());
  if (m > 2) {
    std::vector<double> diag(m, 0.0), upper(m, 0.0);
    std::vector<Eigen::Vector3d> rhs(m, Eigen::Vector3d::Zero());
    for (std::size_t k = 1; k + 1 < m; ++k) {
      const double h0 = knot_s_[k] - knot_s_[k - 1], h1 = knot_s_[k + 1] - knot_s_[k];
      const double lower = h0 / 6.0;
      diag[k] = (h0 + h1) / 3.0;
      upper[k] = h1 / 6.0;
      rhs[k] = (y[k + 1] - y[k]) / h1 - (y[k] - y[k - 1]) / h0;
      if (k > 1) {  // eliminate the sub-diagonal
        const double f = lower / diag[k - 1];
        diag[k] -= f * upper[k - 1];
        rhs[k] -= f * rhs[k - 1];
      }
    }
    for (std::size_t k = m - 2; k >= 1; --k) {
      second[k] = (rhs[k] - upper[k] * second[k + 1]) / diag[k];
      if (k == 1) break;
    }
  }
  pieces_.resize(m - 1);
  for (std::size_t k = 0; k + 1 < m; ++k) {
    const double h = knot_s_[k + 1] - knot_s_[k];
    Cubic& c = pieces_[k];
    c.c0 = y[k];
    c.c1 = (y[k + 1] - y[k]) / h - h * (2.0 * second[k] + second[k + 1]) / 6.0;
    c.c2 = second[k] / 2.0;
    c.c3 = (second[k + 1] - second[k]) / (6.0 * h);
  }
}

int PosePath::piece(double s) const {
  const auto it = std::upper_bound(knot_s_.begin() + 1, knot_s_.end() - 1, s);
  return static_cast<int>(it - knot_s_.begin()) - 1;
}

Pose2 PosePath::pose(double s) const {
  s = std::clamp(s, 0.0, length());
  const int k = piece(s);
  const Cubic& c = pieces_[static_cast<std::size_t>(k)];
  const double d = s - knot_s_[static_cast<std::size_t>(k)];
  return c.c0 + d * (c.c1 + d * (c.c2 + d * c.c3));
}

Eigen::Vector3d PosePath::first(double s) const {
  s = std::clamp(s, 0.0, length());
  const int k = piece(s);
  const Cubic& c = pieces_[static_cast<std::size_t>(k)];
  const double d = s - knot_s_[static_cast<std::size_t>(k)];
  return c.c1 + d * (2.0 * c.c2 + 3.0 * d * c.c3);
}

Eigen::Vector3d PosePath::second(double s) const {
  s = std::clamp(s, 0.0, length());
  const int k = piece(s);
  const Cubic& c = pieces_[static_cast<std::size_t>(k)];
  const double d = s - knot_s_[static_cast<std::size_t>(k)];
  return 2.0 * c.c2 + 6.0 * d * c.c3;
}

PathPoint PosePath::point(double s) const {
  PathPoint p;
  p.pose = pose(s);
  const Eigen::Vector3d d1 = first(s), d2 = second(s);
  const double theta = p.pose[2];
  const Eigen::Vector2d along = world_to_base(Twist(d1[0], d1[1], 0.0), theta).head<2>();
  const Eigen::Vector2d bend = world_to_base(Twist(d2[0], d2[1], 0.0), theta).head<2>();
  p.tangent << along, d1[2];
  p.origin_curvature = bend;
  // ν̇ = Rᵀ p̈ − ω S ν: per ṡ², Rᵀ x″ − θ′ S (Rᵀ x′), S (a, b) = (−b, a)
  p.curvature << bend - d1[2] * Eigen::Vector2d(-along[1], along[0]), d2[2];
  return p;
}

}  // namespace omnicaster
