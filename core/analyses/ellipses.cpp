#include "core/analyses/ellipses.hpp"

#include <cmath>
#include <limits>

#include "core/kinematics/platform_kinematics.hpp"

namespace omnicaster {

namespace {

// Eigen-decomposition of a symmetric 2×2 matrix in closed form, eigenvalues ascending.
struct SymmetricEigen2 {
  Eigen::Vector2d values;
  Eigen::Matrix2d vectors;
};

SymmetricEigen2 symmetric_eigen(const Eigen::Matrix2d& m) {
  const double a = m(0, 0), b = 0.5 * (m(0, 1) + m(1, 0)), d = m(1, 1);
  const double mean = 0.5 * (a + d);
  const double radius = std::hypot(0.5 * (a - d), b);
  // angle of the eigenvector of the larger eigenvalue
  const double angle = 0.5 * std::atan2(2.0 * b, a - d);
  const Eigen::Vector2d major(std::cos(angle), std::sin(angle));
  SymmetricEigen2 out;
  out.values << mean - radius, mean + radius;
  out.vectors.col(0) << -major[1], major[0];
  out.vectors.col(1) = major;
  return out;
}

double ratio(double big, double small) {
  return small > 0.0 ? big / small : std::numeric_limits<double>::infinity();
}

}  // namespace

Ellipse inertia_ellipse(const Eigen::Matrix2d& translational_inertia) {
  const SymmetricEigen2 e = symmetric_eigen(translational_inertia);
  Ellipse out;
  // singular values of Λ_v⁻¹: the smallest inertia gives the largest semi-axis
  out.semi_axes << 1.0 / e.values[0], 1.0 / e.values[1];
  out.directions = e.vectors;
  out.condition = ratio(e.values[1], e.values[0]);
  return out;
}

Ellipse maneuverability_ellipse(const InverseJacobian& inverse_jacobian) {
  const Eigen::Matrix2d gram =
      inverse_jacobian.leftCols<2>().transpose() * inverse_jacobian.leftCols<2>();
  const SymmetricEigen2 e = symmetric_eigen(gram);
  const double s_min = std::sqrt(std::max(e.values[0], 0.0));
  const double s_max = std::sqrt(std::max(e.values[1], 0.0));
  Ellipse out;
  out.semi_axes << 1.0 / s_min, 1.0 / s_max;
  out.directions = e.vectors;
  out.condition = ratio(s_max, s_min);
  return out;
}

const Ellipse& TaskSpaceAnalysis::inertia(InertiaMetric metric) const {
  return select_metric(metric, inertia_paper, inertia_locked, inertia_free);
}

TaskSpaceAnalysis analyze_task_space(const RobotParams& params, const ModuleVector& steer) {
  TaskSpaceAnalysis out;
  out.inertias = platform_inertias(params, steer);
  out.inertia_paper = inertia_ellipse(out.inertias.trans_paper);
  out.inertia_locked = inertia_ellipse(out.inertias.trans_locked);
  out.inertia_free = inertia_ellipse(out.inertias.trans_free);
  out.maneuverability = maneuverability_ellipse(augmented_inverse_jacobian(params, steer));
  return out;
}

}  // namespace omnicaster
