#include "core/dynamics/wheel_loads.hpp"

#include <Eigen/Dense>

#include "core/base/check.hpp"
#include "core/dynamics/mass_distribution.hpp"
#include "core/kinematics/module_kinematics.hpp"

namespace omnicaster {

namespace {

// What the loads at any acceleration share at one set of steer angles: the mass distribution, the
// rows [1, x_Ci, y_Ci] (the plane of spring compressions over the wheel centres) and the
// factorisation of rowsᵀ rows.
struct LoadStatics {
  MassDistribution mass;
  Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxModules, 3> rows;
  Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix3d> normal;
};

LoadStatics load_statics(const RobotParams& params, const ModuleVector& steer) {
  const int n = params.geometry.count;
  expect(steer.size() == n, "one steer angle per module");
  LoadStatics s{mass_distribution(params, steer), {}, {}};
  s.rows.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d c = contact_point(module_geometry(params, i), steer[i]);
    s.rows.row(i) << 1.0, c.x(), c.y();
  }
  s.normal.compute(s.rows.transpose() * s.rows);
  return s;
}

ModuleVector loads_at(const LoadStatics& s, const Eigen::Vector2d& acceleration,
                      const Eigen::Vector3d& gravity) {
  const MassDistribution& m = s.mass;
  const Eigen::Vector3d& G = m.center_of_mass;
  // d'Alembert: the ground carries the weight under the effective gravity g − a
  const Eigen::Vector3d g_eff = gravity - Eigen::Vector3d(acceleration.x(), acceleration.y(), 0.0);
  const double g_normal = -g_eff.z();
  // Σ N_i = m g_n, Σ N_i x_Ci = m (x_G g_n + z_G g_eff,x), Σ N_i y_Ci = m (y_G g_n + z_G g_eff,y)
  const Eigen::Vector3d balance =
      m.total_mass * Eigen::Vector3d(g_normal, G.x() * g_normal + G.z() * g_eff.x(),
                                     G.y() * g_normal + G.z() * g_eff.y());
  // N_i = m_u g_n + k q_i with q = rows θ: solve (rowsᵀ rows) kθ = balance − rowsᵀ m_u g_n
  const ModuleVector unsprung = ModuleVector::Constant(s.rows.rows(), m.unsprung_mass * g_normal);
  const Eigen::Vector3d spring_plane = s.normal.solve(balance - s.rows.transpose() * unsprung);
  return unsprung + s.rows * spring_plane;
}

}  // namespace

ModuleVector wheel_loads(const RobotParams& params, const ModuleVector& steer,
                         const Eigen::Vector2d& acceleration, const Eigen::Vector3d& gravity) {
  return loads_at(load_statics(params, steer), acceleration, gravity);
}

WheelLoadModel wheel_load_model(const RobotParams& params, const ModuleVector& steer,
                                const Eigen::Vector3d& gravity) {
  const LoadStatics s = load_statics(params, steer);
  WheelLoadModel out;
  out.base = loads_at(s, Eigen::Vector2d::Zero(), gravity);
  out.per_acceleration.resize(steer.size(), 2);
  out.per_acceleration.col(0) = loads_at(s, Eigen::Vector2d(1.0, 0.0), gravity) - out.base;
  out.per_acceleration.col(1) = loads_at(s, Eigen::Vector2d(0.0, 1.0), gravity) - out.base;
  return out;
}

}  // namespace omnicaster
