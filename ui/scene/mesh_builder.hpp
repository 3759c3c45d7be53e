// CPU-side triangle soups for the 3D view (no GL): lit solids (position, normal, colour), flat
// translucent shapes (position, colour with alpha), and lines of a fixed pixel width that the
// vertex shader widens on screen and the fragment shader anti-aliases. World coordinates, metres.
// Every shape is a function of its arguments only, so the same snapshot gives the same vertices.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "ui/scene/palette.hpp"

namespace omnicaster {

// one vertex of a lit triangle; tightly packed floats, the layout the GL buffers use
struct LitVertex {
  float position[3];
  float normal[3];
  float colour[3];
};

// one vertex of a flat (unlit, blended) triangle
struct FlatVertex {
  float position[3];
  float colour[4];
};

// one corner of a line segment's quad: the vertex shader clips the segment a–b at the near plane,
// puts the corner at its `end` and offsets it sideways on screen by `side` × (width_px / 2 + 1 px
// of feather), mitred with the neighbouring segments so a polyline has no gaps or overlaps
struct LineVertex {
  float a[3];  // the segment's ends, world
  float b[3];
  float before[3];  // the polyline's point before a (a itself at an open end)
  float after[3];   // the point after b (b itself at an open end)
  float end;        // 0: at a, 1: at b
  float side;       // +1 left of a → b on screen, −1 right
  float width_px;
  float colour[4];
};

// Lit solids with outward normals: closed shapes are drawn without face culling.
class LitMesh {
 public:
  void clear() { vertices_.clear(); }
  const std::vector<LitVertex>& vertices() const { return vertices_; }
  std::size_t triangle_count() const { return vertices_.size() / 3; }

  // one flat-shaded triangle (normal from the winding: counter-clockwise seen from outside)
  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                palette::Rgb colour);
  // a triangle with per-vertex normals
  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                const Eigen::Vector3d& na, const Eigen::Vector3d& nb, const Eigen::Vector3d& nc,
                palette::Rgb colour);
  // a planar quad a-b-c-d, counter-clockwise seen from outside
  void quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
            const Eigen::Vector3d& d, palette::Rgb colour);

  // a box centred at `centre` with unit axes (columns of `axes`, right-handed) and half extents
  void box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes,
           const Eigen::Vector3d& half_extents, palette::Rgb colour);
  // a box from p0 to p1 (its long axis), `side` (⊥ to it) fixing the roll; widths along side
  // and along the third axis
  void beam(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& side,
            double width_side, double width_other, palette::Rgb colour);
  // a capped cylinder from `base` along the unit `axis` for `length`, smooth sides
  void cylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& axis, double radius,
                double length, int segments, palette::Rgb colour);
  // an arrow from `from` to `to`: a cylinder shaft and a cone head of length
  // min(head_length, 0.5 |to − from|); nothing if the arrow is shorter than 1 mm
  void arrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double shaft_radius,
             double head_radius, double head_length, int segments, palette::Rgb colour);
  // a flat annulus (or disc for inner = 0) in the plane through `centre` with unit `normal`
  // facing the viewer; `start` ⊥ normal is the angle-0 direction; normal up-facing geometry
  void annulus(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
               const Eigen::Vector3d& start, double inner, double outer, int segments,
               palette::Rgb colour);
  // a tube (open cylinder) about `axis`, normals outward (or inward for `inward`)
  void tube(const Eigen::Vector3d& base, const Eigen::Vector3d& axis, double radius, double length,
            int segments, bool inward, palette::Rgb colour);

 private:
  void push(const Eigen::Vector3d& p, const Eigen::Vector3d& n, palette::Rgb colour);
  std::vector<LitVertex> vertices_;
};

// Flat translucent shapes (alpha-blended, no lighting).
class FlatMesh {
 public:
  void clear() { vertices_.clear(); }
  const std::vector<FlatVertex>& vertices() const { return vertices_; }
  std::size_t triangle_count() const { return vertices_.size() / 3; }

  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                palette::Rgb colour, float alpha_a, float alpha_b, float alpha_c);
  // a fan from `centre` (alpha_centre) to the closed loop `rim` (alpha_rim), at height z
  void fan(const Eigen::Vector2d& centre, std::span<const Eigen::Vector2d> rim, double z,
           palette::Rgb colour, float alpha_centre, float alpha_rim);
  // a flat arrow on the floor from `from` to `to`: shaft `width`, head twice as wide
  void floor_arrow(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double z, double width,
                   double head_length, palette::Rgb colour, float alpha);

 private:
  void push(const Eigen::Vector3d& p, palette::Rgb colour, float alpha);
  std::vector<FlatVertex> vertices_;
};

// Lines `width_px` wide on screen at any distance, anti-aliased in the fragment shader.
class LineMesh {
 public:
  void clear() { vertices_.clear(); }
  const std::vector<LineVertex>& vertices() const { return vertices_; }
  std::size_t triangle_count() const { return vertices_.size() / 3; }

  // a lone segment a–b
  void segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, float width_px,
               palette::Rgb colour, float alpha_a, float alpha_b);
  // the polyline `points` at height z; alpha goes linearly from alpha_first to alpha_last along
  // the points; `closed` joins the last point to the first. Non-finite points are skipped, and
  // points closer than 0.1 mm to the previous one.
  void polyline(std::span<const Eigen::Vector2d> points, double z, float width_px,
                palette::Rgb colour, float alpha_first, float alpha_last, bool closed);

 private:
  void segment(const Eigen::Vector3d& before, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
               const Eigen::Vector3d& after, float width_px, palette::Rgb colour, float alpha_a,
               float alpha_b);
  std::vector<LineVertex> vertices_;
};

}  // namespace omnicaster
