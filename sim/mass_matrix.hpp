// Internal to sim/: the joint-space mass matrix of a btMultiBody by the composite-rigid-body
// method (sim/README.md, Step cost). M(q) gives the kinetic energy ½ uᵀ M u of Bullet's
// generalised velocity u = (base ω, base v at its centre of mass, both in world axes, then each
// joint's rate): the vector every solver row's Jacobian acts on, so M⁻¹ Jᵀ is a row's response to
// a unit impulse, what Bullet computes with one articulated-body sweep per row. Bullet 3.24 has
// no composite-rigid-body pass for a btMultiBody.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Core>
#include <array>

#include "core/base/types.hpp"

namespace omnicaster::sim_detail {

inline constexpr int kMaxLinks = 3 * kMaxModules;     // a strut, a fork and a wheel per module
inline constexpr int kMaxVelocities = 6 + kMaxLinks;  // one degree of freedom per link at most
using MassMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxVelocities, kMaxVelocities>;

// What a unit rate of each joint does, from the same pass: the spatial velocity (ω, v of the point
// at the base's centre of mass), world axes; zero for a link without a degree of freedom.
struct JointMotions {
  Eigen::Vector3d base_centre = Eigen::Vector3d::Zero();
  std::array<Eigen::Matrix<double, 6, 1>, kMaxLinks> motion{};
};

// M at the links' poses of the body's last forwardKinematics (which Bullet's multibody world runs
// at the start of every step's free motion, from the joint positions its articulated-body pass
// then uses), and the joints' motions there.
// @throws std::invalid_argument for a static or kinematic base, more than kMaxLinks links, or a
//   link of more than one degree of freedom.
void mass_matrix(const btMultiBody& body, MassMatrix& m, JointMotions& motions);

}  // namespace omnicaster::sim_detail
