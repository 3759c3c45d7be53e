#include "core/math/polytope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "core/base/check.hpp"

namespace omnicaster {

namespace {

// Sutherland–Hodgman: keep the part of the polygon with n · x ≤ h.
std::vector<Eigen::Vector3d> clip(const std::vector<Eigen::Vector3d>& polygon,
                                  const HalfSpace& half, double tolerance) {
  std::vector<Eigen::Vector3d> out;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d& a = polygon[k];
    const Eigen::Vector3d& b = polygon[(k + 1) % n];
    const double da = half.normal.dot(a) - half.offset, db = half.normal.dot(b) - half.offset;
    if (da <= tolerance) out.push_back(a);
    if ((da < -tolerance && db > tolerance) || (da > tolerance && db < -tolerance)) {
      out.push_back(a + (da / (da - db)) * (b - a));
    }
  }
  return out;
}

}  // namespace

std::vector<PolytopeFace> polytope_faces(const std::vector<HalfSpace>& halfspaces) {
  expect(halfspaces.size() <= 512, "at most 512 planes");
  // unit normals: offsets become distances from the origin
  std::vector<HalfSpace> unit;
  double reach = 0.0;
  for (const HalfSpace& h : halfspaces) {
    const double length = h.normal.norm();
    expect(length > 0.0 && std::isfinite(h.offset) && h.offset > 0.0,
           "a half-space with a normal and the origin inside");
    unit.push_back({h.normal / length, h.offset / length});
    reach = std::max(reach, h.offset / length);
  }
  const double tolerance = 1e-12 * reach;
  std::vector<PolytopeFace> faces;
  for (std::size_t k = 0; k < unit.size(); ++k) {
    const HalfSpace& plane = unit[k];
    // a repeat of an earlier plane gives no second face
    bool repeat = false;
    for (std::size_t j = 0; j < k && !repeat; ++j) {
      repeat = (unit[j].normal - plane.normal).norm() < 1e-9 &&
               std::abs(unit[j].offset - plane.offset) < 1e-9 * reach;
    }
    if (repeat) continue;
    // a square on the plane far larger than the polytope, counter-clockwise seen from outside
    Eigen::Vector3d e1 = plane.normal.unitOrthogonal();
    const Eigen::Vector3d e2 = plane.normal.cross(e1);
    const Eigen::Vector3d centre = plane.offset * plane.normal;
    // the polytope is bounded, but its extent is not known: a generous multiple of the farthest
    // plane, grown until no corner of the result lies on the square's edge
    double size = 1e3 * reach;
    std::vector<Eigen::Vector3d> polygon;
    for (int attempt = 0; attempt < 4; ++attempt, size *= 1e3) {
      polygon = {centre + size * (e1 + e2), centre + size * (-e1 + e2), centre + size * (-e1 - e2),
                 centre + size * (e1 - e2)};
      for (std::size_t j = 0; j < unit.size() && !polygon.empty(); ++j) {
        if (j == k) continue;
        polygon = clip(polygon, unit[j], tolerance);
      }
      const bool inside =
          std::all_of(polygon.begin(), polygon.end(), [&](const Eigen::Vector3d& p) {
            return (p - centre).lpNorm<Eigen::Infinity>() < 0.5 * size;
          });
      if (inside) break;
    }
    // drop repeated corners; fewer than three, or no area: an edge or a corner, not a face
    std::vector<Eigen::Vector3d> corners;
    for (const Eigen::Vector3d& p : polygon) {
      if (corners.empty() || (p - corners.back()).norm() > 1e-9 * reach) corners.push_back(p);
    }
    while (corners.size() > 1 && (corners.front() - corners.back()).norm() <= 1e-9 * reach) {
      corners.pop_back();
    }
    if (corners.size() < 3) continue;
    double area = 0.0;
    for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
      area += (corners[i] - corners[0]).cross(corners[i + 1] - corners[0]).dot(plane.normal);
    }
    if (!(area > 1e-12 * reach * reach)) continue;
    faces.push_back({std::move(corners), plane.normal});
  }
  return faces;
}

double inscribed_ellipsoid_scale(const std::vector<HalfSpace>& halfspaces,
                                 const Eigen::Matrix3d& Q) {
  const Eigen::LLT<Eigen::Matrix3d> llt(Q);
  expect(llt.info() == Eigen::Success, "a positive definite shape");
  double c = std::numeric_limits<double>::infinity();
  for (const HalfSpace& h : halfspaces) {
    const double spread = std::sqrt(h.normal.dot(llt.solve(h.normal)));
    if (spread > 0.0) c = std::min(c, h.offset / spread);
  }
  return c;
}

}  // namespace omnicaster
