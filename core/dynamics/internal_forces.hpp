// Contact forces, internal forces and the virtual truss of a powered-caster base (core/README.md,
// Internal forces). With 2N joint torques and a 3-dof wrench, 2N − 3 torque combinations push the
// wheels against each other without moving the base; the truss names them as tensions between the
// contact points, and the zero-internal law leaves them at the tensions asked for.
//
// Maps, all in {B}: the ground's horizontal force on wheel i at C_i is f_i (stacked f, 2N), and
//   τ = Bᵀ f      B = blkdiag(B_i), B_i = [r u_i | b u⊥_i]    (drive torque r u·f, steer b u⊥·f)
//   F = W f       W = [T_C1ᵀ … T_CNᵀ], T_X = [I₂ | J2 X]       (so F = (J_aug⁻¹)ᵀ τ, J_aug⁻¹ =
//   B⁻¹Wᵀ) f_int = E t   E: a pair of opposite forces along C_j − C_i per truss member, W E = 0.
#pragma once

#include <array>
#include <optional>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

inline constexpr int kMaxTrussMembers = 2 * kMaxModules - 3;

// One entry per truss member (tensions [N], elongation rates [m/s]).
using TensionVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxTrussMembers, 1>;
// Stacked horizontal contact forces (f_x1, f_y1, f_x2, ...) in {B} [N]; same size as JointVector.
using ContactForces = JointVector;

// A member between the contact points of two modules; tension > 0 pulls them apart.
struct TrussMember {
  int from;
  int to;
};

// The "fan": the polygon's sides (0,1), (1,2), …, (N−1,0), then the diagonals from module 0,
// (0,2), …, (0,N−2): 2N − 3 members, statically determinate. N = 2 has the one member (0,1).
struct VirtualTruss {
  std::array<TrussMember, kMaxTrussMembers> members{};
  int count = 0;
};
// @pre 2 ≤ n ≤ kMaxModules.
VirtualTruss fan_truss(int n);

struct ContactForceMaps {
  int modules = 0;
  std::array<Eigen::Matrix2d, kMaxModules> B{};  // B_i, per module
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints> W;
  Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxJoints, 3> W_plus;  // Wᵀ(W Wᵀ)⁻¹
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxTrussMembers> E;
  // EᵀE factorised: the read-out Ē = (EᵀE)⁻¹Eᵀ of a set of contact forces, applied as a solve
  Eigen::LDLT<
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTrussMembers, kMaxTrussMembers>>
      E_gram;
  VirtualTruss truss;
};

// The maps at the steer angles `steer`. Empty where forward kinematics is undefined (every
// contact point at one place: rank W < 3) or a triangle of the fan is degenerate (rank E < 2N − 3).
std::optional<ContactForceMaps> contact_force_maps(const RobotParams& params,
                                                   const ModuleVector& steer);

// The torque law τ = Bᵀ(W⁺F + E t_d): the wrench F with exactly the tensions t_d (0: the least
// Σ|f_i|², no internal force). @pre t_d has one entry per member.
JointVector distribute_torques(const ContactForceMaps& maps, const Wrench& force,
                               const TensionVector& tensions);

// The grip-balanced law: the contact forces that make the wrench F with the least
// Σ |f_i|² / c_i, c_i = μ_i N_i the grip of wheel i [N] (its load times the friction where it
// touches): f = D Wᵀ (W D Wᵀ)⁻¹ F with D = diag(c_i), so each wheel carries its share of the push
// in proportion to its grip and, on a translation, every wheel uses the same share of its grip.
// A wheel without grip (in the air) is asked for nothing; weights are floored at 1e-9 of the
// largest so that W D Wᵀ stays invertible. Then, as the zero-internal law, τ = Bᵀ(f + E t_d).
// @pre one grip per module, one tension per member.
ContactForces grip_balanced_forces(const ContactForceMaps& maps, const Wrench& force,
                                   const ModuleVector& grip);
JointVector distribute_torques_by_grip(const ContactForceMaps& maps, const Wrench& force,
                                       const TensionVector& tensions, const ModuleVector& grip);

// The torques that apply contact forces f through massless wheels and forks, τ = Bᵀ f.
JointVector joint_torques_of(const ContactForceMaps& maps, const ContactForces& forces);
// The contact forces a torque vector applies with massless wheels and forks, f = B⁻ᵀτ.
ContactForces contact_forces(const ContactForceMaps& maps, const JointVector& torques);
// The tensions of a set of contact forces, t = Ē f, and of a torque vector, T τ = Ē B⁻ᵀτ.
TensionVector truss_tensions(const ContactForceMaps& maps, const ContactForces& forces);
TensionVector torque_tensions(const ContactForceMaps& maps, const JointVector& torques);
// |f_int| = |f − W⁺W f| [N]: the norm of the self-equilibrated part, whatever truss reads it.
double internal_force_norm(const ContactForceMaps& maps, const ContactForces& forces);

// ε̇ = Eᵀ B q̇ [m/s]: each member's elongation rate between the contact points the wheels' own
// joint rates imply; zero for rates consistent with a rigid twist, so it measures slip or a
// kinematic error.
TensionVector elongation_rates(const ContactForceMaps& maps, const JointVector& joint_rates);

// λ_max(A⁻¹ Bᵀ E Eᵀ B) [1/kg] with A = diag(I_spin + G²J_drive, I_yaw + G²J_steer) per module
// (the rotors included where there are motors): how fast internal-velocity
// damping t_d = −K_E ε̇ acts on slipping wheels. Explicit steps are stable while
// K_E · dt · λ < 2. Empty where the maps are.
std::optional<double> internal_damping_rate(const RobotParams& params, const ModuleVector& steer);

// The largest internal_damping_rate over the steer angles (every wheel turned alike in 5° steps,
// then each wheel alone in turn, to a local maximum), and the bound K_E < 2 / (dt λ) it gives at
// physics step dt [N s/m].
double max_internal_damping_rate(const RobotParams& params);
double internal_damping_bound(const RobotParams& params, double dt);
// The robot's controller.internal_damping against half that bound at physics step dt, as a
// problem for a message ("must be at most … at the <rate> physics rate"); none when it is within.
std::optional<ParamProblem> internal_damping_problem(const RobotParams& params, double dt);

}  // namespace omnicaster
