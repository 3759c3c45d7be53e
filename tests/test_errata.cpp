// The paper's errata (README.md, The paper's errata), each demonstrated numerically: the printed
// form next to the corrected one. Printed equations are typed here from the paper, in its own
// angles β_p = π − β and φ_p = π − φ where that is what makes them right.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "core/analyses/sweeps.hpp"
#include "core/dynamics/module_dynamics.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::deg;
using testing::kPi;
using testing::paper_robot;

constexpr double h = 0.325, r = 0.05, b = 0.02;

Eigen::Matrix3d rot_z(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
Eigen::Matrix2d rot2(double a) {
  return Eigen::Rotation2Dd(a).toRotationMatrix();
}

// standard DH: T = Rz(θ) Tz(d) Tx(a) Rx(α)
Eigen::Isometry3d dh(double alpha, double a, double theta, double d) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(a, 0, d));
  t.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return t;
}

// Eq 1: end-effector position from the wheel contact frame O
Eigen::Vector2d eq1(double sigma, double rho, double phi) {
  return {r * rho * std::cos(sigma) + h * std::cos(sigma + phi),
          r * rho * std::sin(sigma) + h * std::sin(sigma + phi)};
}

TEST(Errata, E1_Table1DoesNotReproduceEq1) {
  const double sigma = 0.4, rho = 2.0, phi = 0.9;
  auto chain = [&](double a3) {
    const Eigen::Isometry3d t =
        dh(-kPi / 2, 0, sigma, 0) * dh(kPi / 2, 0, 0, r * rho) * dh(0, a3, phi, 0);
    return Eigen::Vector2d(t.translation().head<2>());
  };
  // as printed (a3 = 0): no h term, so it is not Eq 1
  EXPECT_GT((chain(0) - eq1(sigma, rho, phi)).norm(), 0.1);
  // with a3 = h the h term appears, but the prismatic axis still points 90° off Eq 1's
  const Eigen::Vector2d along_eq1(std::cos(sigma), std::sin(sigma));
  EXPECT_TRUE((chain(h) - eq1(sigma, rho, phi))
                  .isApprox(r * rho * (rot2(kPi / 2) * along_eq1 - along_eq1), 1e-12));
}

// Eq 2 with rρ → b (the paper's differentiation rule), frame O
Eigen::Matrix3d eq2(double sigma, double phi) {
  Eigen::Matrix3d J;
  J << -h * std::sin(sigma + phi) - b * std::sin(sigma), r * std::cos(sigma),
      -h * std::sin(sigma + phi), h * std::cos(sigma + phi) + b * std::cos(sigma),
      r * std::sin(sigma), h * std::cos(sigma + phi), 1, 0, 1;
  return J;
}

Eigen::Matrix3d eq5_printed(double phi) {
  Eigen::Matrix3d J;
  J << -b * std::sin(phi), r * std::cos(phi), 0,    //
      b * std::cos(phi) + h, r * std::sin(phi), h,  //
      1, 0, 1;
  return J;
}

TEST(Errata, E2_Eq5IsNotTheRotationOfEq2) {
  const double sigma = 0.3, phi = 0.8;
  const Eigen::Matrix3d rotated = rot_z(sigma + phi).transpose() * eq2(sigma, phi);  // Eq 4
  const Eigen::Matrix3d printed = eq5_printed(phi);
  const Eigen::Matrix3d diff = rotated - printed;
  // exactly the two sin φ entries differ, by a sign
  EXPECT_NEAR(rotated(0, 0), -printed(0, 0), 1e-12);
  EXPECT_NEAR(rotated(1, 1), -printed(1, 1), 1e-12);
  EXPECT_GT(std::abs(diff(0, 0)), 1e-3);
  EXPECT_GT(std::abs(diff(1, 1)), 1e-3);
  Eigen::Matrix3d rest = diff;
  rest(0, 0) = rest(1, 1) = 0;
  EXPECT_LT(rest.norm(), 1e-12);
}

// Eq 7 and Eq 8 as printed, in the paper's angles
Eigen::Matrix3d eq7_printed(double beta_p, double phi_p) {
  const double s = std::sin(beta_p + phi_p), c = std::cos(beta_p + phi_p);
  Eigen::Matrix3d J;
  J << h * std::sin(beta_p) + b * s, r * c, h * std::sin(beta_p),  //
      h * std::cos(beta_p) + b * c, -r * s, h * std::cos(beta_p),  //
      1, 0, 1;
  return J;
}

Eigen::Matrix3d eq8_printed(double beta_p, double phi_p) {
  const double s = std::sin(beta_p + phi_p), c = std::cos(beta_p + phi_p);
  Eigen::Matrix3d J;
  J << r * s, r * c, -r * h * std::cos(phi_p),  //
      b * c, -b * s, b * h * std::sin(phi_p),   //
      -r * s, -r * c, r * (b + h * std::cos(phi_p));
  return J / (r * b);
}

ModuleGeometry geometry(double beta) {
  return {beta, h, r, b};
}

TEST(Errata, E3_Eq7IsTheCorrectJacobianWithBetaMeasuredClockwiseFromMinusX) {
  const double beta = 0.7, phi = -1.1;
  // not R(β) · Eq 5
  EXPECT_GT((rot_z(beta) * eq5_printed(phi) - eq7_printed(beta, phi)).norm(), 1e-2);
  // but with β_p = π − β, φ_p = π − φ (so φ̇_p = −φ̇) it is exactly our J
  const Eigen::Matrix3d flip_steer = Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_TRUE(eq7_printed(kPi - beta, kPi - phi)
                  .isApprox(module_jacobian(geometry(beta), phi) * flip_steer, 1e-12));
}

TEST(Errata, E4_Eq8IsTheInverseOfPrintedEq7) {
  const double beta_p = 2.2, phi_p = 0.4;
  EXPECT_TRUE((eq8_printed(beta_p, phi_p) * eq7_printed(beta_p, phi_p)).isIdentity(1e-12));
  // and so inherits E3: rows (σ̇, ρ̇, φ̇_p) in the paper's angles
  const double beta = kPi - beta_p, phi = kPi - phi_p;
  const Eigen::Matrix3d flip_steer = Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_TRUE(eq8_printed(beta_p, phi_p)
                  .isApprox(flip_steer * module_inverse_jacobian(geometry(beta), phi), 1e-12));
}

TEST(Errata, E5_Eq9KeepsSigmaAndRhoNotRhoAndPhi) {
  const double beta = 0.7, phi = -1.1;
  const Eigen::Matrix<double, 2, 3> eq9 =
      eq8_printed(kPi - beta, kPi - phi).topRows<2>();  // "remove the last row"
  const Twist twist(0.3, -0.2, 0.5);
  const ModuleRates q = module_rates(geometry(beta), phi, twist);
  const Eigen::Vector2d printed = eq9 * twist;
  // what Eq 9 really returns is (σ̇, ρ̇) ...
  EXPECT_NEAR(printed[0], q.twist_rate, 1e-12);
  EXPECT_NEAR(printed[1], q.drive_rate, 1e-12);
  // ... not the (ρ̇, φ̇) that Eq 10 says; the σ-free inverse is rows 2–3
  EXPECT_GT(std::abs(printed[0] - q.drive_rate), 1e-2);
  EXPECT_TRUE(reduced_inverse_jacobian(geometry(beta), phi)
                  .isApprox(module_inverse_jacobian(geometry(beta), phi).bottomRows<2>()));
}

TEST(Errata, E6_MixedRowOrderGivesWrongTwistWhileIdentityStillHolds) {
  const RobotParams p = paper_robot();
  const ModuleVector steer = parallel_steer(p, 0.3) + ModuleVector::Constant(4, 0.2);
  const Twist twist(0.4, 0.1, -0.3);
  // blocks built as Eq 10 (ρ̇, φ̇), but the measured rates stacked as Eq 11/14 (φ̇, ρ̇)
  const InverseJacobian literal = augmented_inverse_jacobian(p, steer);
  const JointVector rates = literal * twist;
  JointVector eq14_order(rates.size());
  for (int i = 0; i < 4; ++i) {
    eq14_order[2 * i] = rates[steer_index(i)];
    eq14_order[2 * i + 1] = rates[drive_index(i)];
  }
  const ForwardJacobian lpi = *left_pseudo_inverse(literal);
  EXPECT_TRUE((lpi * literal).isIdentity(1e-12));  // the identity cannot see the mix-up
  EXPECT_GT((lpi * eq14_order - twist).norm(), 0.1);
  EXPECT_TRUE((lpi * rates).isApprox(twist, 1e-12));  // consistent order: right twist
}

TEST(Errata, E7_OneModuleDoesNotDetermineTheTwist) {
  const Eigen::Matrix<double, 2, 3> one = reduced_inverse_jacobian(geometry(0.7), 0.2);
  const Eigen::FullPivLU<Eigen::Matrix<double, 2, 3>> lu(one);
  EXPECT_EQ(lu.rank(), 2);
  const Eigen::Vector3d null = lu.kernel().col(0);
  const Twist a(0.3, 0.1, 0.2);
  EXPECT_TRUE((one * a).isApprox(one * (a + 0.5 * null), 1e-12));  // two twists, same rates
}

TEST(Errata, E8_LeftPseudoInverseNeedsRankThreeNotJustRbNonzero) {
  RobotParams p = paper_robot(4);
  p.geometry.caster_offset = p.geometry.base_radius;  // r b ≠ 0 ...
  const ModuleVector inward = ModuleVector::Zero(4);  // ... but all contact points at the centre
  EXPECT_GT(p.geometry.wheel_radius * p.geometry.caster_offset, 0.0);
  EXPECT_FALSE(left_pseudo_inverse(augmented_inverse_jacobian(p, inward)).has_value());
}

TEST(Errata, E9_Eq17NeedsTheJacobianNotItsInverse) {
  const RobotParams p = paper_robot();
  const ModuleGeometry g = module_geometry(p, 0);
  const ModuleInertia m = resolve_module_inertia(p);
  const double phi = 0.6;
  const Eigen::Matrix3d A = joint_space_inertia(g, m, phi);
  const Eigen::Matrix3d Jinv = module_inverse_jacobian(g, phi);
  const Twist twist(0.3, -0.2, 0.4);
  const Eigen::Vector3d q = Jinv * twist;
  const double energy = 0.5 * q.dot(A * q);
  const Eigen::Matrix3d as_printed = (Jinv * A.inverse() * Jinv.transpose()).inverse();  // "Eq 8"
  const Eigen::Matrix3d with_J = module_task_space_inertia(g, m, phi);
  EXPECT_NEAR(0.5 * twist.dot(with_J * twist), energy, 1e-9 * energy);
  EXPECT_GT(std::abs(0.5 * twist.dot(as_printed * twist) - energy), 0.1 * energy);
}

TEST(Errata, E10_Eq19SummedIsNotTheRigidPlatformInertia) {
  const RobotParams p = paper_robot();
  const ModuleVector steer = parallel_steer(p, deg(20)) + ModuleVector::LinSpaced(4, 0.0, 1.5);
  const PlatformInertias in = platform_inertias(p, steer);
  const Eigen::Vector2d v(0.3, 0.4);
  // the energy of a yaw-held translation is ½ vᵀ Λ_locked v ...
  const double locked = 0.5 * v.dot(in.trans_locked * v);
  EXPECT_NEAR(kinetic_energy(in.task_space, Twist(v[0], v[1], 0)), locked, 1e-12 * locked);
  // ... with yaw free the platform picks the yaw rate of least energy: ½ vᵀ Λ_free v
  const double w_best = -in.task_space.row(2).head<2>().dot(v) / in.task_space(2, 2);
  const double free = kinetic_energy(in.task_space, Twist(v[0], v[1], w_best));
  EXPECT_NEAR(0.5 * v.dot(in.trans_free * v), free, 1e-12 * free);
  // Eq 19 summed gives each module its own yaw: neither of them
  const double paper = 0.5 * v.dot(in.trans_paper * v);
  EXPECT_GT(std::abs(paper - locked), 1e-3 * locked);
  EXPECT_GT(std::abs(paper - free), 1e-3 * free);
  EXPECT_LT(paper, free);  // less constrained, less energy
}

TEST(Errata, E11_TheChainNeedsWheelSpinInertia) {
  RobotParams with_spin = paper_robot();
  RobotParams chain_only = paper_robot();
  chain_only.mass.wheel_spin_inertia = 0.0;  // the paper's chain: σ, rρ, φ with point masses
  const ModuleVector steer = parallel_steer(with_spin, 0.0);  // all wheels along x
  const double along_x_with = platform_inertias(with_spin, steer).trans_locked(0, 0);
  const double along_x_without = platform_inertias(chain_only, steer).trans_locked(0, 0);
  const double spin = resolve_module_inertia(with_spin).wheel_spin_inertia;
  const double r2 = std::pow(with_spin.geometry.wheel_radius, 2);
  EXPECT_NEAR(along_x_with - along_x_without, 4 * spin / r2, 1e-9);  // a rolling disc: m1/2 each
}

TEST(Errata, E12_Fig6VariableIsTheCommonHeading) {
  for (int n = 3; n <= 5; ++n) {
    const RobotParams p = with_module_count(paper_robot(), n);
    double lo = 1e9, hi = 0, lo_psi = 1e9, hi_psi = 0;
    for (int k = 0; k < 360; ++k) {
      // every module at the same φ: the layout stays polar symmetric, the plot a perfect circle
      const double same_phi =
          analyze_task_space(p, ModuleVector::Constant(n, deg(k))).inertia_paper.condition;
      lo = std::min(lo, same_phi), hi = std::max(hi, same_phi);
      const double common = parallel_condition_numbers(p, deg(k)).inertia_paper;
      lo_psi = std::min(lo_psi, common), hi_psi = std::max(hi_psi, common);
    }
    EXPECT_NEAR(lo, 1.0, 1e-9) << n;
    EXPECT_NEAR(hi, 1.0, 1e-9) << n;
    EXPECT_GT(lo_psi, 1.0 + 1e-5) << n;  // the paper's Fig 6 is not a unit circle
    if (n == 4) {
      EXPECT_GT(hi_psi - lo_psi, 1e-4);
    }
  }
}

}  // namespace
}  // namespace omnicaster
