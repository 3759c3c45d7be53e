// A bounded convex polytope in 3D given by half-spaces n · x ≤ h, and its faces as polygons, for
// drawing the capacity sets (core/README.md, Capacity); the largest copy of an ellipsoid inside it.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace omnicaster {

struct HalfSpace {
  Eigen::Vector3d normal;  // outward (need not be unit)
  double offset;           // n · x ≤ offset
};

// One face: the polygon on its half-space's plane, its corners counter-clockwise seen from
// outside, and its unit outward normal.
struct PolytopeFace {
  std::vector<Eigen::Vector3d> corners;
  Eigen::Vector3d normal;
};

// The faces of {x : n_k · x ≤ h_k for every k}, each plane's polygon clipped by all the others
// (a plane that repeats another, or touches the polytope in an edge or a corner only, gives no
// face). @pre the polytope is bounded, with the origin inside it (h_k > 0); at most 512 planes.
std::vector<PolytopeFace> polytope_faces(const std::vector<HalfSpace>& halfspaces);

// The largest c with the ellipsoid {x : xᵀ Q x ≤ c²} inside every half-space: the least over k
// of h_k / √(n_kᵀ Q⁻¹ n_k). @pre Q symmetric positive definite.
double inscribed_ellipsoid_scale(const std::vector<HalfSpace>& halfspaces,
                                 const Eigen::Matrix3d& Q);

}  // namespace omnicaster
