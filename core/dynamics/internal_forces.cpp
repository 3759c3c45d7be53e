#include "core/dynamics/internal_forces.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/base/check.hpp"
#include "core/base/number_text.hpp"
#include "core/kinematics/module_kinematics.hpp"

namespace omnicaster {

namespace {

using Matrix3N = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints>;
using SquareJoint =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;
using SquareTruss =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTrussMembers, kMaxTrussMembers>;

// a pivot of a Gram matrix below this share of its largest diagonal entry is rank deficiency
constexpr double kRankTolerance = 1e-12;

// true when the LDLT of a Gram matrix has every pivot well away from zero
template <typename Ldlt, typename Gram>
bool full_rank(const Ldlt& ldlt, const Gram& gram) {
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return false;
  const double largest = gram.diagonal().maxCoeff();
  return ldlt.vectorD().minCoeff() > kRankTolerance * largest;
}

}  // namespace

VirtualTruss fan_truss(int n) {
  expect(n >= 2 && n <= kMaxModules, "2 to kMaxModules modules");
  VirtualTruss truss;
  const auto add = [&](int from, int to) { truss.members[truss.count++] = {from, to}; };
  if (n == 2) {
    add(0, 1);
    return truss;
  }
  for (int i = 0; i < n; ++i) add(i, (i + 1) % n);  // the sides
  for (int k = 2; k <= n - 2; ++k) add(0, k);       // the diagonals from module 0
  return truss;
}

std::optional<ContactForceMaps> contact_force_maps(const RobotParams& params,
                                                   const ModuleVector& steer) {
  const int n = params.geometry.count;
  expect(steer.size() == n, "one steer angle per module");
  ContactForceMaps maps;
  maps.modules = n;
  maps.truss = fan_truss(n);
  const int m = maps.truss.count;

  std::array<Eigen::Vector2d, kMaxModules> contact{};
  maps.W.resize(3, 2 * n);
  for (int i = 0; i < n; ++i) {
    const ModuleGeometry g = module_geometry(params, i);
    const double psi = heading(g, steer[i]);
    const Eigen::Vector2d u(std::cos(psi), std::sin(psi)), u_perp(-u.y(), u.x());
    maps.B[static_cast<std::size_t>(i)] << g.wheel_radius * u, g.caster_offset * u_perp;
    const Eigen::Vector2d c = steer_axis(g) - g.caster_offset * u;  // contact_point, u reused
    contact[static_cast<std::size_t>(i)] = c;
    // T_Cᵀ: the force's two components, and its moment about the {B} origin, c × f
    maps.W.block<3, 2>(0, 2 * i) << 1.0, 0.0, 0.0, 1.0, -c.y(), c.x();
  }

  const Eigen::Matrix3d gram = maps.W.lazyProduct(maps.W.transpose());
  const Eigen::LDLT<Eigen::Matrix3d> w_ldlt(gram);
  if (!full_rank(w_ldlt, gram)) return std::nullopt;
  maps.W_plus = w_ldlt.solve(maps.W).transpose();

  maps.E.setZero(2 * n, m);
  for (int k = 0; k < m; ++k) {
    const TrussMember member = maps.truss.members[static_cast<std::size_t>(k)];
    const Eigen::Vector2d along = contact[static_cast<std::size_t>(member.to)] -
                                  contact[static_cast<std::size_t>(member.from)];
    const double length = along.norm();
    if (!(length > 1e-9)) return std::nullopt;  // two contact points at one place
    maps.E.block<2, 1>(2 * member.from, k) = -along / length;
    maps.E.block<2, 1>(2 * member.to, k) = along / length;
  }
  // coefficient-wise products: these are too small for the blocked kernels to pay
  const SquareTruss e_gram = maps.E.transpose().lazyProduct(maps.E);
  maps.E_gram.compute(e_gram);
  if (!full_rank(maps.E_gram, e_gram)) return std::nullopt;
  return maps;
}

JointVector joint_torques_of(const ContactForceMaps& maps, const ContactForces& forces) {
  expect(forces.size() == 2 * maps.modules, "one force pair per module");
  JointVector torques(2 * maps.modules);
  for (int i = 0; i < maps.modules; ++i) {
    torques.segment<2>(2 * i) =
        maps.B[static_cast<std::size_t>(i)].transpose() * forces.segment<2>(2 * i);
  }
  return torques;
}

JointVector distribute_torques(const ContactForceMaps& maps, const Wrench& force,
                               const TensionVector& tensions) {
  expect(tensions.size() == maps.truss.count, "one tension per truss member");
  ContactForces f = maps.W_plus * force;
  f.noalias() += maps.E * tensions;
  return joint_torques_of(maps, f);
}

ContactForces grip_balanced_forces(const ContactForceMaps& maps, const Wrench& force,
                                   const ModuleVector& grip) {
  expect(grip.size() == maps.modules, "one grip per module");
  // D = diag(c_i) on both components of each wheel's force, floored
  const double largest = grip.cwiseAbs().maxCoeff();
  JointVector weight(2 * maps.modules);
  for (int i = 0; i < maps.modules; ++i) {
    const double c2 = std::max(std::abs(grip[i]), 1e-9 * largest);
    weight.segment<2>(2 * i).setConstant(largest > 0.0 ? c2 : 1.0);
  }
  // f = D Wᵀ (W D Wᵀ)⁻¹ F (Lagrange: ∇ of Σ f_i²/c_i is 2 D⁻¹ f = Wᵀ λ)
  const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints> WD =
      maps.W * weight.asDiagonal();
  const Eigen::Matrix3d gram = WD * maps.W.transpose();
  const Eigen::Vector3d multiplier = gram.ldlt().solve(force);
  return WD.transpose() * multiplier;
}

JointVector distribute_torques_by_grip(const ContactForceMaps& maps, const Wrench& force,
                                       const TensionVector& tensions, const ModuleVector& grip) {
  expect(tensions.size() == maps.truss.count, "one tension per truss member");
  ContactForces f = grip_balanced_forces(maps, force, grip);
  f.noalias() += maps.E * tensions;
  return joint_torques_of(maps, f);
}

ContactForces contact_forces(const ContactForceMaps& maps, const JointVector& torques) {
  expect(torques.size() == 2 * maps.modules, "one torque per joint");
  ContactForces f(2 * maps.modules);
  for (int i = 0; i < maps.modules; ++i) {
    // B_iᵀ f_i = τ_i, B_i invertible (det = r b > 0)
    f.segment<2>(2 * i) =
        maps.B[static_cast<std::size_t>(i)].transpose().inverse() * torques.segment<2>(2 * i);
  }
  return f;
}

TensionVector truss_tensions(const ContactForceMaps& maps, const ContactForces& forces) {
  expect(forces.size() == 2 * maps.modules, "one force pair per module");
  return maps.E_gram.solve(maps.E.transpose().lazyProduct(forces));
}

TensionVector torque_tensions(const ContactForceMaps& maps, const JointVector& torques) {
  return truss_tensions(maps, contact_forces(maps, torques));
}

double internal_force_norm(const ContactForceMaps& maps, const ContactForces& forces) {
  expect(forces.size() == 2 * maps.modules, "one force pair per module");
  const Wrench wrench = maps.W * forces;
  const ContactForces internal = forces - maps.W_plus * wrench;
  return internal.norm();
}

TensionVector elongation_rates(const ContactForceMaps& maps, const JointVector& joint_rates) {
  expect(joint_rates.size() == 2 * maps.modules, "one rate per joint");
  ContactForces velocity(2 * maps.modules);  // each contact's velocity by its own wheel: B_i q̇_i
  for (int i = 0; i < maps.modules; ++i) {
    velocity.segment<2>(2 * i) =
        maps.B[static_cast<std::size_t>(i)] * joint_rates.segment<2>(2 * i);
  }
  return maps.E.transpose() * velocity;
}

std::optional<double> internal_damping_rate(const RobotParams& params, const ModuleVector& steer) {
  const std::optional<ContactForceMaps> maps = contact_force_maps(params, steer);
  if (!maps) return std::nullopt;
  const ModuleInertia inertia = resolve_module_inertia(params);
  const int n = maps->modules;
  // A^(−1/2) Bᵀ E, so that the symmetric (A^(−1/2) Bᵀ E)(…)ᵀ has the eigenvalues of A⁻¹BᵀEEᵀB
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxTrussMembers> scaled(
      2 * n, maps->truss.count);
  // a slipping wheel's own inertia, its motors' rotors included
  const Eigen::Vector2d root_inverse(
      1.0 / std::sqrt(inertia.wheel_spin_inertia + inertia.drive_rotor_inertia),
      1.0 / std::sqrt(inertia.wheel_yaw_inertia + inertia.steer_rotor_inertia));
  for (int i = 0; i < n; ++i) {
    scaled.middleRows<2>(2 * i) = root_inverse.asDiagonal() *
                                  maps->B[static_cast<std::size_t>(i)].transpose() *
                                  maps->E.middleRows<2>(2 * i);
  }
  const SquareJoint product = scaled * scaled.transpose();
  // g++ 12 warns that the solver's eigenvector storage "may be used uninitialized" when it is
  // built with a fixed capacity (a false positive inside Eigen)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
  const Eigen::SelfAdjointEigenSolver<SquareJoint> eigen(product, Eigen::EigenvaluesOnly);
  const double largest = eigen.eigenvalues().maxCoeff();
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
  return largest;
}

double max_internal_damping_rate(const RobotParams& params) {
  const int n = params.geometry.count;
  constexpr int kSteps = 72;  // 5°
  const auto angle = [](int step) { return step * 2.0 * std::numbers::pi / kSteps; };
  const auto rate = [&](const ModuleVector& steer) {
    return internal_damping_rate(params, steer).value_or(0.0);
  };
  // the best of every wheel turned alike, then each wheel turned alone in turn until no turn of
  // one wheel raises it (a local maximum on the N-torus of steer angles)
  ModuleVector best = ModuleVector::Zero(n);
  double largest = 0.0;
  for (int step = 0; step < kSteps; ++step) {
    const ModuleVector steer = ModuleVector::Constant(n, angle(step));
    if (const double r = rate(steer); r > largest) largest = r, best = steer;
  }
  for (bool improved = true; improved;) {
    improved = false;
    for (int i = 0; i < n; ++i) {
      ModuleVector steer = best;
      for (int step = 0; step < kSteps; ++step) {
        steer[i] = angle(step);
        if (const double r = rate(steer); r > largest * (1 + 1e-9)) {
          largest = r, best = steer, improved = true;
        }
      }
    }
  }
  return largest;
}

double internal_damping_bound(const RobotParams& params, double dt) {
  expect(dt > 0, "a positive step");
  const double rate = max_internal_damping_rate(params);
  return rate > 0 ? 2.0 / (dt * rate) : std::numeric_limits<double>::infinity();
}

std::optional<ParamProblem> internal_damping_problem(const RobotParams& params, double dt) {
  const double damping = params.controller.internal_damping;
  if (!(damping > 0.0)) return std::nullopt;
  const double limit = 0.5 * internal_damping_bound(params, dt);
  if (damping <= limit) return std::nullopt;
  return ParamProblem{"controller.internal_damping",
                      "must be at most " + number_text(limit) +
                          " N s/m for this robot: half the explicit-step bound 2/(dt λ) at the " +
                          number_text(1.0 / dt) + " Hz physics rate (λ = " +
                          number_text(max_internal_damping_rate(params)) +
                          " 1/kg, core/README.md, Internal forces), got " + number_text(damping)};
}

}  // namespace omnicaster
