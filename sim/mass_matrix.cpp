#include "sim/mass_matrix.hpp"

#include "sim/eigen_from_bullet.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace omnicaster::sim_detail {

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& c) {
  Eigen::Matrix3d m;
  m << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
  return m;
}

// A body's spatial inertia about the point p0, world axes, in its compact form: for the motion
// (ω, v of the point at p0) its momentum is m v − h × ω and its angular momentum about p0 is
// J ω + h × v, with h = m c the first moment (c its centre of mass relative to p0) and J its
// rotational inertia about p0, I + m (|c|² 1 − c cᵀ).
struct SpatialInertia {
  double mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();

  SpatialInertia& operator+=(const SpatialInertia& o) {
    mass += o.mass;
    moment += o.moment;
    rotational += o.rotational;
    return *this;
  }
  // the force (torque about p0, force) that the motion s = (ω, v) needs per unit rate
  Vector6 operator*(const Vector6& s) const {
    const Eigen::Vector3d w = s.head<3>(), v = s.tail<3>();
    Vector6 f;
    f << rotational * w + moment.cross(v), mass * v - moment.cross(w);
    return f;
  }
};

SpatialInertia spatial_inertia(double mass, const Eigen::Matrix3d& axes,
                               const Eigen::Vector3d& principal, const Eigen::Vector3d& c) {
  SpatialInertia s;
  s.mass = mass;
  s.moment = mass * c;
  s.rotational = axes * principal.asDiagonal() * axes.transpose();
  s.rotational += mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  return s;
}

}  // namespace

void mass_matrix(const btMultiBody& body, MassMatrix& m, JointMotions& motions) {
  const int links = body.getNumLinks();
  if (body.isBaseStaticOrKinematic() || links > kMaxLinks) {
    throw std::invalid_argument("mass_matrix: a moving base and at most " +
                                std::to_string(kMaxLinks) + " links, got " + std::to_string(links));
  }
  const int n = 6 + body.getNumDofs();
  m.setZero(n, n);

  // each body's spatial inertia about the base's centre p0, and each joint's motion for a unit
  // rate, (ω, v of the point at p0), from the poses of the links' centres of mass
  std::array<SpatialInertia, kMaxLinks + 1> composite;  // of each body and, below, all it carries
  std::array<Vector6, kMaxLinks>& motion = motions.motion;
  const btTransform base = body.getBaseWorldTransform();
  const Eigen::Vector3d p0 = eigen(base.getOrigin());
  motions.base_centre = p0;
  composite[0] = spatial_inertia(body.getBaseMass(), eigen(base.getBasis()),
                                 eigen(body.getBaseInertia()), Eigen::Vector3d::Zero());
  for (int k = 0; k < links; ++k) {
    const btMultibodyLink& link = body.getLink(k);
    if (link.m_dofCount > 1) {
      throw std::invalid_argument("mass_matrix: link " + std::to_string(k) + " has " +
                                  std::to_string(link.m_dofCount) + " degrees of freedom");
    }
    const btTransform& pose = link.m_cachedWorldTransform;
    const Eigen::Matrix3d axes = eigen(pose.getBasis());
    const Eigen::Vector3d c = eigen(pose.getOrigin()) - p0;
    composite[static_cast<std::size_t>(k + 1)] =
        spatial_inertia(body.getLinkMass(k), axes, eigen(body.getLinkInertia(k)), c);
    motion[static_cast<std::size_t>(k)].setZero();
    if (link.m_dofCount == 1) {
      // Bullet's joint axis: angular (top) and the linear velocity of the link's centre (bottom),
      // in the link's axes; the point at p0 moves with v + ω × (p0 − c)
      const Eigen::Vector3d w = axes * eigen(link.m_axes[0].m_topVec);
      const Eigen::Vector3d v = axes * eigen(link.m_axes[0].m_bottomVec) - w.cross(c);
      motion[static_cast<std::size_t>(k)] << w, v;
    }
  }
  // the composite inertias, leaves first (a parent's index is below its children's)
  for (int k = links - 1; k >= 0; --k) {
    composite[static_cast<std::size_t>(body.getParent(k) + 1)] +=
        composite[static_cast<std::size_t>(k + 1)];
  }
  const SpatialInertia& all = composite[0];
  m.topLeftCorner<3, 3>() = all.rotational;
  m.block<3, 3>(0, 3) = cross_matrix(all.moment);
  m.block<3, 3>(3, 0) = -cross_matrix(all.moment);
  m.block<3, 3>(3, 3) = all.mass * Eigen::Matrix3d::Identity();
  // a joint's column: the force F = I_c S its unit acceleration needs from the subtree it moves,
  // read by the base and by every joint between it and the base
  for (int k = 0; k < links; ++k) {
    if (body.getLink(k).m_dofCount != 1) continue;
    const int i = 6 + body.getLink(k).m_dofOffset;
    const Vector6 force =
        composite[static_cast<std::size_t>(k + 1)] * motion[static_cast<std::size_t>(k)];
    m(i, i) = motion[static_cast<std::size_t>(k)].dot(force);
    m.block<6, 1>(0, i) = force;
    m.block<1, 6>(i, 0) = force.transpose();
    for (int a = body.getParent(k); a >= 0; a = body.getParent(a)) {
      if (body.getLink(a).m_dofCount != 1) continue;
      const int j = 6 + body.getLink(a).m_dofOffset;
      m(i, j) = m(j, i) = motion[static_cast<std::size_t>(a)].dot(force);
    }
  }
}

}  // namespace omnicaster::sim_detail
