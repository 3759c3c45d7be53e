#include "ui/scene/mesh_builder.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace omnicaster {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// any unit vector ⊥ to the unit `axis`
Eigen::Vector3d perpendicular(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d helper =
      std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  return axis.cross(helper).normalized();
}

Eigen::Vector2d left_normal(const Eigen::Vector2d& d) {
  return {-d.y(), d.x()};
}

}  // namespace

// ---- lit solids ----

void LitMesh::push(const Eigen::Vector3d& p, const Eigen::Vector3d& n, palette::Rgb colour) {
  vertices_.push_back(
      {{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
       {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())},
       {colour.r, colour.g, colour.b}});
}

void LitMesh::triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       palette::Rgb colour) {
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  triangle(a, b, c, n, n, n, colour);
}

void LitMesh::triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       const Eigen::Vector3d& na, const Eigen::Vector3d& nb,
                       const Eigen::Vector3d& nc, palette::Rgb colour) {
  // counter-clockwise seen from the side the normals face, so back faces can be culled
  if ((b - a).cross(c - a).dot(na + nb + nc) < 0) {
    push(a, na, colour);
    push(c, nc, colour);
    push(b, nb, colour);
    return;
  }
  push(a, na, colour);
  push(b, nb, colour);
  push(c, nc, colour);
}

void LitMesh::quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   const Eigen::Vector3d& d, palette::Rgb colour) {
  const Eigen::Vector3d n = (c - a).cross(d - b).normalized();
  triangle(a, b, c, n, n, n, colour);
  triangle(a, c, d, n, n, n, colour);
}

void LitMesh::box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes,
                  const Eigen::Vector3d& half_extents, palette::Rgb colour) {
  // each face from its outward normal n and two edges u, v with u × v = n
  const Eigen::Vector3d x = axes.col(0) * half_extents.x();
  const Eigen::Vector3d y = axes.col(1) * half_extents.y();
  const Eigen::Vector3d z = axes.col(2) * half_extents.z();
  const auto face = [&](const Eigen::Vector3d& n, const Eigen::Vector3d& u,
                        const Eigen::Vector3d& v) {
    const Eigen::Vector3d c = centre + n;
    quad(c - u - v, c + u - v, c + u + v, c - u + v, colour);
  };
  face(x, y, z);
  face(-x, z, y);
  face(y, z, x);
  face(-y, x, z);
  face(z, x, y);
  face(-z, y, x);
}

void LitMesh::beam(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                   const Eigen::Vector3d& side, double width_side, double width_other,
                   palette::Rgb colour) {
  const Eigen::Vector3d along = p1 - p0;
  const double length = along.norm();
  if (length < 1e-6) return;
  Eigen::Matrix3d axes;
  axes.col(0) = along / length;
  axes.col(1) = (side - side.dot(axes.col(0)) * axes.col(0)).normalized();
  axes.col(2) = axes.col(0).cross(axes.col(1));
  box(0.5 * (p0 + p1), axes, {0.5 * length, 0.5 * width_side, 0.5 * width_other}, colour);
}

void LitMesh::tube(const Eigen::Vector3d& base, const Eigen::Vector3d& axis, double radius,
                   double length, int segments, bool inward, palette::Rgb colour) {
  const Eigen::Vector3d s = perpendicular(axis);
  const Eigen::Vector3d t = axis.cross(s);
  const Eigen::Vector3d top = axis * length;
  const double sign = inward ? -1.0 : 1.0;
  for (int k = 0; k < segments; ++k) {
    const double a0 = kTwoPi * k / segments;
    const double a1 = kTwoPi * (k + 1) / segments;
    const Eigen::Vector3d n0 = std::cos(a0) * s + std::sin(a0) * t;
    const Eigen::Vector3d n1 = std::cos(a1) * s + std::sin(a1) * t;
    const Eigen::Vector3d b0 = base + radius * n0;
    const Eigen::Vector3d b1 = base + radius * n1;
    triangle(b0, b1, b1 + top, sign * n0, sign * n1, sign * n1, colour);
    triangle(b0, b1 + top, b0 + top, sign * n0, sign * n1, sign * n0, colour);
  }
}

void LitMesh::annulus(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
                      const Eigen::Vector3d& start, double inner, double outer, int segments,
                      palette::Rgb colour) {
  const Eigen::Vector3d s = (start - start.dot(normal) * normal).normalized();
  const Eigen::Vector3d t = normal.cross(s);
  for (int k = 0; k < segments; ++k) {
    const double a0 = kTwoPi * k / segments;
    const double a1 = kTwoPi * (k + 1) / segments;
    const Eigen::Vector3d d0 = std::cos(a0) * s + std::sin(a0) * t;
    const Eigen::Vector3d d1 = std::cos(a1) * s + std::sin(a1) * t;
    if (inner <= 0.0) {
      triangle(centre, centre + outer * d0, centre + outer * d1, normal, normal, normal, colour);
    } else {
      const Eigen::Vector3d i0 = centre + inner * d0, i1 = centre + inner * d1;
      const Eigen::Vector3d o0 = centre + outer * d0, o1 = centre + outer * d1;
      triangle(i0, o0, o1, normal, normal, normal, colour);
      triangle(i0, o1, i1, normal, normal, normal, colour);
    }
  }
}

void LitMesh::cylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& axis, double radius,
                       double length, int segments, palette::Rgb colour) {
  const Eigen::Vector3d s = perpendicular(axis);
  tube(base, axis, radius, length, segments, false, colour);
  annulus(base, -axis, s, 0.0, radius, segments, colour);
  annulus(base + axis * length, axis, s, 0.0, radius, segments, colour);
}

void LitMesh::arrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double shaft_radius,
                    double head_radius, double head_length, int segments, palette::Rgb colour) {
  const Eigen::Vector3d along = to - from;
  const double length = along.norm();
  if (length < 1e-3) return;
  const Eigen::Vector3d axis = along / length;
  const double head = std::min(head_length, 0.5 * length);
  cylinder(from, axis, shaft_radius, length - head, segments, colour);
  // the head: a cone with smooth normals and a base disc
  const Eigen::Vector3d s = perpendicular(axis);
  const Eigen::Vector3d t = axis.cross(s);
  const Eigen::Vector3d head_base = to - head * axis;
  const double slope = head_radius / head;  // normal = (radial + slope·axis) normalised
  for (int k = 0; k < segments; ++k) {
    const double a0 = kTwoPi * k / segments;
    const double a1 = kTwoPi * (k + 1) / segments;
    const Eigen::Vector3d d0 = std::cos(a0) * s + std::sin(a0) * t;
    const Eigen::Vector3d d1 = std::cos(a1) * s + std::sin(a1) * t;
    const Eigen::Vector3d n0 = (d0 + slope * axis).normalized();
    const Eigen::Vector3d n1 = (d1 + slope * axis).normalized();
    const Eigen::Vector3d tip_normal = (0.5 * (d0 + d1) + slope * axis).normalized();
    triangle(head_base + head_radius * d0, head_base + head_radius * d1, to, n0, n1, tip_normal,
             colour);
  }
  annulus(head_base, -axis, s, 0.0, head_radius, segments, colour);
}

// ---- flat shapes ----

void FlatMesh::push(const Eigen::Vector3d& p, palette::Rgb colour, float alpha) {
  vertices_.push_back(
      {{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
       {colour.r, colour.g, colour.b, alpha}});
}

void FlatMesh::triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c, palette::Rgb colour, float alpha_a, float alpha_b,
                        float alpha_c) {
  push(a, colour, alpha_a);
  push(b, colour, alpha_b);
  push(c, colour, alpha_c);
}

void FlatMesh::fan(const Eigen::Vector2d& centre, std::span<const Eigen::Vector2d> rim, double z,
                   palette::Rgb colour, float alpha_centre, float alpha_rim) {
  const Eigen::Vector3d c(centre.x(), centre.y(), z);
  for (std::size_t k = 0; k < rim.size(); ++k) {
    const Eigen::Vector2d& a = rim[k];
    const Eigen::Vector2d& b = rim[(k + 1) % rim.size()];
    triangle(c, {a.x(), a.y(), z}, {b.x(), b.y(), z}, colour, alpha_centre, alpha_rim, alpha_rim);
  }
}

void FlatMesh::floor_arrow(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double z,
                           double width, double head_length, palette::Rgb colour, float alpha) {
  const Eigen::Vector2d along = to - from;
  const double length = along.norm();
  if (length < 1e-3) return;
  const Eigen::Vector2d d = along / length;
  const Eigen::Vector2d n = left_normal(d);
  const double head = std::min(head_length, 0.6 * length);
  const Eigen::Vector2d neck = to - head * d;
  const auto at = [z](const Eigen::Vector2d& q) { return Eigen::Vector3d(q.x(), q.y(), z); };
  const Eigen::Vector2d w = 0.5 * width * n;
  triangle(at(from - w), at(neck - w), at(neck + w), colour, alpha, alpha, alpha);
  triangle(at(from - w), at(neck + w), at(from + w), colour, alpha, alpha, alpha);
  triangle(at(neck - 1.4 * width * n), at(to), at(neck + 1.4 * width * n), colour, alpha, alpha,
           alpha);
}

// ---- lines ----

void LineMesh::segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, float width_px,
                       palette::Rgb colour, float alpha_a, float alpha_b) {
  segment(a, a, b, b, width_px, colour, alpha_a, alpha_b);
}

void LineMesh::segment(const Eigen::Vector3d& before, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, const Eigen::Vector3d& after, float width_px,
                       palette::Rgb colour, float alpha_a, float alpha_b) {
  const auto f = [](const Eigen::Vector3d& p) {
    return std::array<float, 3>{static_cast<float>(p.x()), static_cast<float>(p.y()),
                                static_cast<float>(p.z())};
  };
  const std::array<float, 3> fa = f(a), fb = f(b), fbefore = f(before), fafter = f(after);
  const auto corner = [&](float end, float side, float alpha) {
    return LineVertex{{fa[0], fa[1], fa[2]},
                      {fb[0], fb[1], fb[2]},
                      {fbefore[0], fbefore[1], fbefore[2]},
                      {fafter[0], fafter[1], fafter[2]},
                      end,
                      side,
                      width_px,
                      {colour.r, colour.g, colour.b, alpha}};
  };
  const LineVertex ra = corner(0, -1, alpha_a), la = corner(0, +1, alpha_a);
  const LineVertex rb = corner(1, -1, alpha_b), lb = corner(1, +1, alpha_b);
  vertices_.insert(vertices_.end(), {ra, rb, lb, ra, lb, la});
}

void LineMesh::polyline(std::span<const Eigen::Vector2d> points, double z, float width_px,
                        palette::Rgb colour, float alpha_first, float alpha_last, bool closed) {
  // the points that move, with their alphas
  std::vector<Eigen::Vector3d> p;
  std::vector<float> alpha;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!points[k].allFinite()) continue;
    const Eigen::Vector3d q(points[k].x(), points[k].y(), z);
    if (!p.empty() && (q - p.back()).norm() < 1e-4) continue;
    p.push_back(q);
    const float f = points.size() > 1 ? static_cast<float>(k) / (points.size() - 1) : 1.0f;
    alpha.push_back(alpha_first + (alpha_last - alpha_first) * f);
  }
  if (closed && p.size() > 2 && (p.front() - p.back()).norm() < 1e-4) {
    p.pop_back();
    alpha.pop_back();
  }
  const std::size_t n = p.size();
  if (n < 2) return;
  closed = closed && n > 2;
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t k = 0; k < segments; ++k) {
    const std::size_t j = (k + 1) % n;
    const Eigen::Vector3d& before = closed || k > 0 ? p[(k + n - 1) % n] : p[k];
    const Eigen::Vector3d& after = closed || j + 1 < n ? p[(j + 1) % n] : p[j];
    segment(before, p[k], p[j], after, width_px, colour, alpha[k], alpha[j]);
  }
}

}  // namespace omnicaster
