#include "core/dynamics/wheel_loads.hpp"

#include <Eigen/Dense>

#include "core/base/check.hpp"
#include "core/dynamics/mass_distribution.hpp"
#include "core/kinematics/module_kinematics.hpp"

namespace omnicaster {

ModuleVector wheel_loads(const RobotParams& params, const ModuleVector& steer,
                         const Eigen::Vector2d& acceleration, const Eigen::Vector3d& gravity) {
  const WheelLoadModel model = wheel_load_model(params, steer, gravity);
  return model.base + model.per_acceleration * acceleration;
}

WheelLoadModel wheel_load_model(const RobotParams& params, const ModuleVector& steer,
                                const Eigen::Vector3d& gravity) {
  const int n = params.geometry.count;
  expect(steer.size() == n, "one steer angle per module");
  const MassDistribution m = mass_distribution(params, steer);
  const Eigen::Vector3d& G = m.center_of_mass;
  // d'Alembert: the ground carries the weight under the effective gravity g − a
  const double g_normal = -gravity.z();

  // rows [1, x_Ci, y_Ci]: the plane of spring compressions over the wheel centres
  Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxModules, 3> rows(n, 3);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d c = contact_point(module_geometry(params, i), steer[i]);
    rows.row(i) << 1.0, c.x(), c.y();
  }
  // Σ N_i = m g_n, Σ N_i x_Ci = m (x_G g_n + z_G g_eff,x), Σ N_i y_Ci = m (y_G g_n + z_G g_eff,y)
  // with g_eff = g − a: the balance at a = 0, and its change per unit a_x, a_y
  Eigen::Matrix3d balance;
  balance.col(0) = m.total_mass * Eigen::Vector3d(g_normal, G.x() * g_normal + G.z() * gravity.x(),
                                                  G.y() * g_normal + G.z() * gravity.y());
  balance.col(1) = m.total_mass * Eigen::Vector3d(0.0, -G.z(), 0.0);
  balance.col(2) = m.total_mass * Eigen::Vector3d(0.0, 0.0, -G.z());
  // N_i = m_u g_n + k q_i with q = rows θ: solve (rowsᵀ rows) kθ = balance − rowsᵀ m_u g_n
  const ModuleVector unsprung = ModuleVector::Constant(n, m.unsprung_mass * g_normal);
  balance.col(0) -= rows.transpose() * unsprung;
  const Eigen::Matrix3d normal = rows.transpose() * rows;
  const Eigen::Matrix3d spring_plane = normal.completeOrthogonalDecomposition().solve(balance);
  WheelLoadModel out;
  out.base = unsprung + rows * spring_plane.col(0);
  out.per_acceleration = rows * spring_plane.rightCols<2>();
  return out;
}

}  // namespace omnicaster
