#include "core/analyses/ellipsoids.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "core/base/check.hpp"

namespace omnicaster {

namespace {

Eigen::Matrix3d scale_out_length(const Eigen::Matrix3d& m, double length) {
  expect(length > 0.0 && std::isfinite(length), "characteristic length must be positive");
  const Eigen::DiagonalMatrix<double, 3> s_inv(1.0, 1.0, 1.0 / length);
  return s_inv * m * s_inv;
}

// the planar ellipse {x : xᵀ P x = 1} of a symmetric positive definite 2×2 P
Ellipse quadric_ellipse(const Eigen::Matrix2d& p) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(p);
  expect(eig.info() == Eigen::Success && eig.eigenvalues()[0] > 0.0,
         "section matrix must be positive definite");
  Ellipse out;
  // ascending eigenvalues: the smallest gives the largest semi-axis
  out.semi_axes << 1.0 / std::sqrt(eig.eigenvalues()[0]), 1.0 / std::sqrt(eig.eigenvalues()[1]);
  out.directions = eig.eigenvectors();
  out.condition = out.semi_axes[0] / out.semi_axes[1];
  return out;
}

}  // namespace

Ellipsoid quadric_ellipsoid(const Eigen::Matrix3d& shape) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (shape + shape.transpose()));
  expect(eig.info() == Eigen::Success, "ellipsoid: eigen-decomposition failed");
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  expect(lambda[0] > 0.0, "ellipsoid: shape must be positive definite");
  Ellipsoid out;
  out.shape = shape;
  out.semi_axes = lambda.cwiseSqrt().cwiseInverse();  // largest first
  out.directions = eig.eigenvectors();
  out.condition = out.semi_axes[0] / out.semi_axes[2];
  return out;
}

Ellipsoid inertia_ellipsoid(const Eigen::Matrix3d& task_space_inertia, double length) {
  Ellipsoid out = quadric_ellipsoid(scale_out_length(task_space_inertia, length));
  out.condition *= out.condition;  // λmax/λmin of Λ̃ itself
  return out;
}

Ellipsoid maneuverability_ellipsoid(const InverseJacobian& inverse_jacobian, double length) {
  return quadric_ellipsoid(
      scale_out_length(inverse_jacobian.transpose() * inverse_jacobian, length));
}

Ellipse section_at_zero_rate(const Ellipsoid& e) {
  return quadric_ellipse(e.shape.topLeftCorner<2, 2>());
}

Ellipse shadow_on_plane(const Ellipsoid& e) {
  return quadric_ellipse(e.shape.inverse().topLeftCorner<2, 2>().inverse());
}

}  // namespace omnicaster
