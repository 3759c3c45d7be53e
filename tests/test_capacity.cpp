// The capacity sets (core/analyses/capacity) against an independent solver and against the theory:
// each extent against GLPK's linear programs (the box of joint torques exactly; the friction discs
// as inscribed and circumscribed 256-gons, which bracket it within 7.5e-5), the contact forces that
// reach it inside the limits, random points of the sets never beyond it, the identity J⁻ᵀ Bᵀ f = W
// f, and the unit-limit ellipsoids inside the polytopes as far as the theory says.
#include <glpk.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "core/analyses/capacity.hpp"
#include "core/analyses/capacity_sweeps.hpp"
#include "core/analyses/law_capacity.hpp"
#include "core/control/controllers.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/dynamics/mass_distribution.hpp"
#include "core/dynamics/wheel_loads.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::deg;
using testing::kPi;
using testing::paper_robot;
using testing::RandomRobots;

// ---- the independent solver: GLPK on the same sets, written out from the problem's limits

// max t subject to t·D in the set; the discs as K-gons, inscribed (a lower bound) or
// circumscribed (an upper bound); the actuators' box exactly.
double glpk_extent(const RobotParams& p, const ModuleVector& steer, const CapacityLimits& lim,
                   ForceSet set, const Wrench& D, int sides, bool circumscribed) {
  const int n = p.geometry.count;
  const auto maps = contact_force_maps(p, steer);
  const InverseJacobian jinv = augmented_inverse_jacobian(p, steer);
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  const int cols = 2 * n + 1;  // f (or τ for the actuators), then t
  glp_add_cols(lp, cols);
  for (int c = 1; c < cols; ++c) glp_set_col_bnds(lp, c, GLP_FR, 0, 0);
  glp_set_col_bnds(lp, cols, GLP_LO, 0, 0);
  glp_set_obj_coef(lp, cols, 1.0);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0};
  const auto put = [&](int row, int col, double v) {
    ia.push_back(row), ja.push_back(col), ar.push_back(v);
  };
  glp_add_rows(lp, 3);
  for (int k = 0; k < 3; ++k) {
    glp_set_row_bnds(lp, k + 1, GLP_FX, 0, 0);
    put(k + 1, cols, -D[k]);
  }
  if (set == ForceSet::actuators) {
    // J⁻ᵀ τ = t D with the torques in their box
    for (int j = 0; j < 2 * n; ++j) {
      for (int k = 0; k < 3; ++k) put(k + 1, j + 1, jinv(j, k));
      glp_set_col_bnds(lp, j + 1, GLP_DB, lim.torque_lower[j], lim.torque_upper[j]);
    }
  } else {
    // W f = t D
    for (int j = 0; j < 2 * n; ++j) {
      for (int k = 0; k < 3; ++k) put(k + 1, j + 1, maps->W(k, j));
    }
    for (int i = 0; i < n; ++i) {
      const double c = lim.grip[i] / (circumscribed ? std::cos(kPi / sides) : 1.0);
      for (int s = 0; s < sides; ++s) {
        const int row = glp_add_rows(lp, 1);
        const double a = 2 * kPi * s / sides;
        put(row, 2 * i + 1, std::cos(a));
        put(row, 2 * i + 2, std::sin(a));
        glp_set_row_bnds(lp, row, GLP_UP, 0, c * std::cos(kPi / sides));
      }
      if (set == ForceSet::achievable) {
        // τ_i = B_iᵀ f_i in its box
        const Eigen::Matrix2d& B = maps->B[static_cast<std::size_t>(i)];
        for (int q = 0; q < 2; ++q) {
          const int row = glp_add_rows(lp, 1);
          put(row, 2 * i + 1, B(0, q));
          put(row, 2 * i + 2, B(1, q));
          glp_set_row_bnds(lp, row, GLP_DB, lim.torque_lower[2 * i + q],
                           lim.torque_upper[2 * i + q]);
        }
      }
    }
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  glp_simplex(lp, &parm);
  const double t = glp_get_status(lp) == GLP_OPT ? glp_get_obj_val(lp) : -1.0;
  glp_delete_prob(lp);
  return t;
}

// A random configuration: a random robot (with motors half the time), steering, grip, and a
// twist for asymmetric envelopes half the time.
struct Case {
  RobotParams params;
  ModuleVector steer;
  CapacityLimits limits;
};

Case random_case(RandomRobots& random, int trial) {
  Case c;
  c.params = trial % 2 ? random.with_motors(random.robot()) : random.robot();
  const int n = c.params.geometry.count;
  for (;;) {
    c.steer = random.steer(n);
    if (left_pseudo_inverse(augmented_inverse_jacobian(c.params, c.steer))) break;
  }
  ModuleVector grip(n);
  for (int i = 0; i < n; ++i) grip[i] = random.uniform(0.0, 600.0);
  const Twist twist = trial % 4 >= 2 ? Twist(random.twist() * 0.3) : Twist::Zero();
  c.limits = capacity_limits(c.params, c.steer, twist, grip);
  return c;
}

Wrench random_direction(RandomRobots& random) {
  Wrench d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-0.3, 0.3));
  return d.normalized();
}

// ---- the torque laws' own sets (core/analyses/law_capacity.hpp)

// The law maps are the controller's laws (linear in the wrench); the extent along a direction is
// where the law's forces and torques first meet a limit (bisected here with the controller's own
// law functions); and the set lies inside the achievable one.
TEST(LawCapacity, TheLawsSetIsWhereItsForcesMeetALimitAndLiesInsideTheAchievable) {
  RandomRobots random(71);
  int tested = 0;
  for (int trial = 0; trial < 120; ++trial) {
    Case c = random_case(random, trial);
    const TorqueDistribution law = std::array{TorqueDistribution::zero_internal,
                                              TorqueDistribution::grip_balanced,
                                              TorqueDistribution::min_torque}[trial % 3];
    c.params.controller.torque_distribution = law;
    const auto maps = contact_force_maps(c.params, c.steer);
    const auto problem = capacity_problem(c.params, c.steer, c.limits);
    if (!maps || !problem || c.limits.grip.minCoeff() < 1.0) continue;
    const auto map = torque_law_map(c.params, c.steer, *maps, c.limits.grip);
    ASSERT_TRUE(map);
    const int members = maps->truss.count;
    // the controller's torques for a wrench F, as control_step computes them
    const auto law_torques = [&](const Wrench& f) -> JointVector {
      if (law == TorqueDistribution::zero_internal)
        return distribute_torques(*maps, f, TensionVector::Zero(members));
      if (law == TorqueDistribution::grip_balanced)
        return distribute_torques_by_grip(*maps, f, TensionVector::Zero(members), c.limits.grip);
      return joint_torques(*left_pseudo_inverse(augmented_inverse_jacobian(c.params, c.steer)), f);
    };
    const Wrench wrench = random_direction(random) * 100.0;
    EXPECT_TRUE(joint_torques_of(*maps, *map * wrench).isApprox(law_torques(wrench), 1e-9));
    const Eigen::Matrix3d lambda = task_space_inertia(c.params, c.steer);
    const TwistRate direction = random_direction(random);
    const LawExtent e =
        torque_law_acceleration_extent(*maps, *map, c.limits, lambda, direction);
    ASSERT_TRUE(std::isfinite(e.extent));
    // feasible: every wheel in its disc, every joint in its box
    const auto inside = [&](double t) {
      const JointVector tau = law_torques(t * lambda * direction);
      const ContactForces f = contact_forces(*maps, tau);
      for (int i = 0; i < c.params.geometry.count; ++i) {
        if (f.segment<2>(2 * i).norm() > c.limits.grip[i] * (1 + 1e-12)) return false;
      }
      for (int j = 0; j < tau.size(); ++j) {
        if (tau[j] > c.limits.torque_upper[j] * (1 + 1e-12) + 1e-12 ||
            tau[j] < c.limits.torque_lower[j] * (1 + 1e-12) - 1e-12)
          return false;
      }
      return true;
    };
    double lo = 0.0, hi = 1.0;
    while (inside(hi)) hi *= 2.0;
    for (int k = 0; k < 80; ++k) (inside(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    EXPECT_NEAR(e.extent, lo, 1e-9 * (1 + lo)) << trial;
    // a subset of the achievable set
    EXPECT_LE(e.extent,
              acceleration_extent(*problem, ForceSet::achievable, direction) * (1 + 1e-6))
        << trial;
    ++tested;
  }
  EXPECT_GE(tested, 80);
}

// ---- the identity the sets rest on

TEST(Capacity, JointTorquesAndContactForcesMakeTheSameWrench) {
  RandomRobots random(41);
  for (int trial = 0; trial < 200; ++trial) {
    const RobotParams p = random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const auto maps = contact_force_maps(p, steer);
    if (!maps) continue;
    ContactForces f(2 * p.geometry.count);
    for (int k = 0; k < f.size(); ++k) f[k] = random.uniform(-100, 100);
    // J⁻ᵀ (Bᵀ f) = (B J⁻¹)ᵀ f = W f, since the no-slip constraint is B J⁻¹ = Wᵀ
    const Wrench by_torques =
        augmented_inverse_jacobian(p, steer).transpose() * joint_torques_of(*maps, f);
    EXPECT_TRUE(by_torques.isApprox(maps->W * f, 1e-12)) << trial;
  }
}

// ---- each set's extent against GLPK, and the forces that reach it

TEST(Capacity, ExtentsAgreeWithLinearProgramsAndAreReachedInsideTheLimits) {
  RandomRobots random(42);
  double worst_actuators = 0, worst_disc = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const Case c = random_case(random, trial);
    const auto problem = capacity_problem(c.params, c.steer, c.limits);
    ASSERT_TRUE(problem);
    const auto maps = contact_force_maps(c.params, c.steer);
    for (int k = 0; k < 3; ++k) {
      const Wrench D = random_direction(random);
      // the actuators: the box exactly
      const double act = wrench_extent(*problem, ForceSet::actuators, D);
      const double act_lp =
          glpk_extent(c.params, c.steer, c.limits, ForceSet::actuators, D, 0, false);
      EXPECT_NEAR(act, act_lp, 1e-7 * (1 + act_lp)) << trial;
      worst_actuators = std::max(worst_actuators, std::abs(act - act_lp) / (1 + act_lp));
      for (const ForceSet set : {ForceSet::grip, ForceSet::achievable}) {
        const WrenchExtent e = wrench_extent_with_forces(*problem, set, D);
        const double inner = glpk_extent(c.params, c.steer, c.limits, set, D, 256, false);
        const double outer = glpk_extent(c.params, c.steer, c.limits, set, D, 256, true);
        EXPECT_GE(e.extent, inner - 1e-6 * (1 + inner)) << kForceSets.name(set) << " " << trial;
        EXPECT_LE(e.extent, outer + 1e-6 * (1 + outer)) << kForceSets.name(set) << " " << trial;
        worst_disc = std::max(worst_disc, (outer - inner) / (1 + outer));
        // the forces: inside every disc and the torque box, and making e.extent · D
        const JointVector tau = joint_torques_of(*maps, e.forces);
        for (int i = 0; i < c.params.geometry.count; ++i) {
          EXPECT_LE(e.forces.segment<2>(2 * i).norm(), c.limits.grip[i] * (1 + 1e-9) + 1e-9);
          if (set == ForceSet::achievable) {
            for (const int j : {2 * i, 2 * i + 1}) {
              EXPECT_GE(tau[j], c.limits.torque_lower[j] - 1e-9 * (1 + std::abs(tau[j])));
              EXPECT_LE(tau[j], c.limits.torque_upper[j] + 1e-9 * (1 + std::abs(tau[j])));
            }
          }
        }
        EXPECT_TRUE((maps->W * e.forces).isApprox(e.extent * D, 1e-7) || e.extent < 1e-9)
            << kForceSets.name(set) << " " << trial;
      }
    }
  }
  RecordProperty("worst_actuator_gap_to_glpk", std::to_string(worst_actuators));
  RecordProperty("widest_256gon_bracket", std::to_string(worst_disc));
}

// the achievable set with discs too large to matter is the actuators' zonotope, exactly
TEST(Capacity, HugeDiscsMakeTheAchievableSetTheActuators) {
  RandomRobots random(43);
  for (int trial = 0; trial < 100; ++trial) {
    Case c = random_case(random, trial);
    c.limits.grip.setConstant(1e9);
    const auto problem = capacity_problem(c.params, c.steer, c.limits);
    const Wrench D = random_direction(random);
    const double act = wrench_extent(*problem, ForceSet::actuators, D);
    EXPECT_NEAR(wrench_extent(*problem, ForceSet::achievable, D), act, 1e-9 * (1 + act)) << trial;
  }
}

// random points of the joint box (and of the discs) never lie beyond the extent along their own
// direction
TEST(Capacity, RandomPointsOfTheLimitsNeverGoBeyondTheExtent) {
  RandomRobots random(44);
  std::mt19937 rng(45);
  std::uniform_real_distribution<> unit(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Case c = random_case(random, trial);
    const auto problem = capacity_problem(c.params, c.steer, c.limits);
    const auto maps = contact_force_maps(c.params, c.steer);
    const int n = c.params.geometry.count;
    const InverseJacobian jinv = augmented_inverse_jacobian(c.params, c.steer);
    for (int k = 0; k < 5000; ++k, ++checked) {
      JointVector tau(2 * n);
      for (int j = 0; j < 2 * n; ++j) {
        tau[j] = c.limits.torque_lower[j] +
                 unit(rng) * (c.limits.torque_upper[j] - c.limits.torque_lower[j]);
      }
      const Wrench F = jinv.transpose() * tau;
      if (F.norm() == 0.0) continue;
      // the extent along F is in units of F: F itself is in the set, so it is at least 1
      ASSERT_GE(wrench_extent(*problem, ForceSet::actuators, F), 1.0 - 1e-9);
      // and its acceleration
      const TwistRate a = problem->task_space_inertia.ldlt().solve(F);
      ASSERT_GE(acceleration_extent(*problem, ForceSet::actuators, a), 1.0 - 1e-9);
      if (k % 50 != 0) continue;  // the disc sets are slower: every 50th point
      ContactForces f(2 * n);
      for (int i = 0; i < n; ++i) {
        const double angle = 2 * kPi * unit(rng), radius = c.limits.grip[i] * std::sqrt(unit(rng));
        f.segment<2>(2 * i) = radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      }
      const Wrench G = maps->W * f;
      if (G.norm() > 0.0) {
        ASSERT_GE(wrench_extent(*problem, ForceSet::grip, G), 1.0 - 1e-9);
      }
    }
  }
  EXPECT_GE(checked, 100000);
}

// ---- the ellipsoids of unit limits inside the polytopes of unit limits

TEST(Capacity, UnitEllipsoidsLieInsideTheUnitPolytopesAsTheTheorySays) {
  RandomRobots random(46);
  for (int trial = 0; trial < 50; ++trial) {
    const RobotParams p = random.robot();
    const int n = p.geometry.count;
    const ModuleVector steer = random.steer(n);
    const InverseJacobian jinv = augmented_inverse_jacobian(p, steer);
    if (!left_pseudo_inverse(jinv)) continue;
    CapacityLimits unit{JointVector::Ones(2 * n), -JointVector::Ones(2 * n),
                        JointVector::Ones(2 * n), ModuleVector::Ones(n)};
    const auto problem = capacity_problem(p, steer, unit);
    // the maneuverability ellipsoid ‖J⁻¹ ẋ‖₂ ≤ 1 in the velocity polytope ‖J⁻¹ ẋ‖∞ ≤ 1: along d
    // their extents are 1/‖J⁻¹d‖₂ and 1/‖J⁻¹d‖∞, whose ratio is at most 1
    // the wrench ellipsoid {J⁻ᵀ τ : ‖τ‖₂ ≤ 1} in the zonotope {J⁻ᵀ τ : ‖τ‖∞ ≤ 1}: their support
    // functions along n are ‖J⁻¹n‖₂ and ‖J⁻¹n‖₁
    const Eigen::Matrix3d gram = jinv.transpose() * jinv;
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d d = random_direction(random);
      const JointVector q = jinv * d;
      EXPECT_NEAR(velocity_extent(*problem, d), 1.0 / q.cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_GE(velocity_extent(*problem, d), 1.0 / q.norm() - 1e-12);
      const double ellipsoid = 1.0 / std::sqrt(d.dot(gram.inverse() * d));
      EXPECT_GE(wrench_extent(*problem, ForceSet::actuators, d), ellipsoid * (1 - 1e-12));
    }
    // where they touch: the polytope's facet |q̇_j| = 1 is reached by the ellipsoid exactly when
    // joint j's leverage P_jj = (J⁻¹ (J⁻ᵀJ⁻¹)⁻¹ J⁻ᵀ)_jj is 1; the ellipsoid's furthest |q̇_j| is
    // √P_jj, found here by sampling its surface
    const Eigen::MatrixXd P = jinv * gram.inverse() * jinv.transpose();
    const Eigen::LLT<Eigen::Matrix3d> chol(gram);
    for (int j = 0; j < 2 * n; ++j) {
      double furthest = 0;
      for (int s = 0; s < 4000; ++s) {
        // a point on the ellipsoid ẋᵀ G ẋ = 1: ẋ = L⁻ᵀ w, |w| = 1
        const Eigen::Vector3d w = random_direction(random);
        const Eigen::Vector3d x = chol.matrixU().solve(w);
        furthest = std::max(furthest, std::abs((jinv * x)[j]));
      }
      EXPECT_LE(furthest, std::sqrt(P(j, j)) + 1e-12);
      EXPECT_NEAR(furthest, std::sqrt(P(j, j)), 0.02 * std::sqrt(P(j, j)));
      EXPECT_LE(P(j, j), 1.0 + 1e-12);
    }
  }
  // every wheel parallel: sideways all four steers share the motion alike, so the ellipsoid
  // reaches 1/√4 of the polytope; along the wheels, the four drives
  const RobotParams p = paper_robot();
  ModuleVector parallel(4);
  for (int i = 0; i < 4; ++i) parallel[i] = -p.geometry.beta[static_cast<std::size_t>(i)];
  const CapacityLimits unit{JointVector::Ones(8), -JointVector::Ones(8), JointVector::Ones(8),
                            ModuleVector::Ones(4)};
  const auto problem = capacity_problem(p, parallel, unit);
  const InverseJacobian jinv = augmented_inverse_jacobian(p, parallel);
  for (const Eigen::Vector3d d : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}) {
    EXPECT_NEAR(velocity_extent(*problem, d) * (jinv * d).norm(), 2.0, 1e-12);
  }
}

// ---- the steepest slope

// With torques too large to matter every wheel can push μ N_i uphill, and those pushes, in
// proportion to the loads, have no moment about the centre of mass: the slope is atan μ at every
// heading (while no wheel lifts).
TEST(Capacity, SteepestSlopeWithAmpleTorquesIsTheFrictionAngle) {
  RobotParams p = paper_robot();
  p.limits.drive_torque = p.limits.steer_torque = 1e6;
  for (const double mu : {0.3, 0.9}) {
    for (const double heading : {0.0, deg(30), deg(135), deg(260)}) {
      const ModuleVector steer = parallel_steer(p, heading + 0.4);
      EXPECT_NEAR(max_slope(p, steer, ModuleVector::Constant(4, mu), heading), std::atan(mu), 1e-6)
          << mu << ' ' << heading;
    }
  }
}

// With the paper's 30 N m limits (and with motors) the slope is where GLPK's achievable set, the
// discs inscribed, still holds the weight just below it and, circumscribed, no longer does just
// above it, or where a wheel lifts; a guess from anywhere gives the same answer.
TEST(Capacity, SteepestSlopeIsWhereTheLinearProgramStopsHoldingTheWeight) {
  RandomRobots random(7);
  for (int trial = 0; trial < 8; ++trial) {
    SCOPED_TRACE(trial);
    RobotParams p = paper_robot(3 + trial % 3);
    if (trial % 2) p = random.with_motors(p);
    const int n = p.geometry.count;
    const ModuleVector steer = random.steer(n);
    const double heading = random.uniform(-kPi, kPi), mu = random.uniform(0.3, 1.0);
    const ModuleVector friction = ModuleVector::Constant(n, mu);
    const double alpha = max_slope(p, steer, friction, heading);
    EXPECT_NEAR(max_slope(p, steer, friction, heading, alpha + 0.003), alpha, 1e-6);
    EXPECT_NEAR(max_slope(p, steer, friction, heading, 0.2), alpha, 1e-6);
    if (alpha <= 0.0) continue;
    const MassDistribution mass = mass_distribution(p, steer);
    const Eigen::Vector3d G = mass.center_of_mass;
    const Eigen::Vector2d u(std::cos(heading), std::sin(heading));
    // at α: the loads, and how far along the holding wrench the LP's set reaches beyond the weight
    const auto holds = [&](double a, bool circumscribed) {
      const Eigen::Vector3d gravity =
          -kGravity * Eigen::Vector3d(std::sin(a) * u.x(), std::sin(a) * u.y(), std::cos(a));
      const ModuleVector loads = wheel_loads(p, steer, Eigen::Vector2d::Zero(), gravity);
      if (loads.minCoeff() < 0.0) return -1.0;
      const CapacityLimits lim =
          capacity_limits(p, steer, Twist::Zero(), friction.cwiseProduct(loads));
      const Wrench hold(u.x(), u.y(), G.x() * u.y() - G.y() * u.x());
      return glpk_extent(p, steer, lim, ForceSet::achievable, hold, 256, circumscribed) -
             mass.total_mass * kGravity * std::sin(a);
    };
    EXPECT_GT(holds(alpha - 1e-4, false), 0.0);
    EXPECT_LT(holds(alpha + 1e-4, true), 0.0);
  }
}

// ---- the grip-balanced law's saturation

// capacity_scale is the largest fraction of a torque vector inside the limits: at it every joint
// and every disc holds (checked here from the limits and B⁻ᵀ directly), a hair beyond it one does
// not, and torques inside already are not scaled.
TEST(Capacity, TheSaturationScaleIsTheLargestFractionInsideTheLimits) {
  RandomRobots random(13);
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE(trial);
    const Case c = random_case(random, trial);
    const auto problem = capacity_problem(c.params, c.steer, c.limits);
    const auto maps = contact_force_maps(c.params, c.steer);
    ASSERT_TRUE(problem && maps);
    const int n = c.params.geometry.count;
    const auto inside = [&](const JointVector& tau) {
      for (int j = 0; j < 2 * n; ++j) {
        if (tau[j] > c.limits.torque_upper[j] * (1 + 1e-12) + 1e-12 ||
            tau[j] < c.limits.torque_lower[j] * (1 + 1e-12) - 1e-12) {
          return false;
        }
      }
      for (int i = 0; i < n; ++i) {
        const Eigen::Matrix2d& B = maps->B[static_cast<std::size_t>(i)];
        const Eigen::Vector2d f = B.transpose().inverse() * tau.segment<2>(2 * i);
        if (f.norm() > c.limits.grip[i] * (1 + 1e-12) + 1e-12) return false;
      }
      return true;
    };
    JointVector tau(2 * n);
    for (int j = 0; j < 2 * n; ++j) tau[j] = random.uniform(-60, 60);
    const double s = capacity_scale(*problem, *maps, tau);
    EXPECT_TRUE(inside(s * tau));
    if (s < 1.0) {
      // (0 where a joint's limit is 0 on the side τ pushes)
      EXPECT_FALSE(inside((s > 0.0 ? s * (1 + 1e-6) : 1e-6) * tau));
    } else {
      EXPECT_TRUE(inside(tau));
    }
    if (s > 0.0) {
      EXPECT_DOUBLE_EQ(capacity_scale(*problem, *maps, 1e-9 * s * tau), 1.0);
    }
  }
}

// saturate_to_capacity: torques that fit are kept; others give torques inside the limits whose
// wrench is along the demand and at least (1 − margin) of the largest the set holds along it (or
// the law's own scaled back, when that is more).
TEST(Capacity, TheSaturationStaysInsideAlongTheDemandNearTheCapacity) {
  RandomRobots random(19);
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE(trial);
    const Case c = random_case(random, trial);
    const auto problem = capacity_problem(c.params, c.steer, c.limits);
    const auto maps = contact_force_maps(c.params, c.steer);
    ASSERT_TRUE(problem && maps);
    const int n = c.params.geometry.count;
    const Wrench F = random.uniform(500, 8000) * random_direction(random);
    // a law's torques for F: the grip-balanced one with random grips
    ModuleVector grip(n);
    for (int i = 0; i < n; ++i) grip[i] = random.uniform(50, 600);
    const JointVector law =
        distribute_torques_by_grip(*maps, F, TensionVector::Zero(2 * n - 3), grip);
    const JointVector tau = saturate_to_capacity(*problem, *maps, F, law, 0.05);
    EXPECT_GE(capacity_scale(*problem, *maps, tau), 1.0 - 1e-9);
    const Wrench made = maps->W * contact_forces(*maps, tau);
    const double along = made.dot(F) / F.squaredNorm();
    EXPECT_LT((made - along * F).norm(), 1e-6 * F.norm());
    const double extent = wrench_extent(*problem, ForceSet::achievable, F);
    EXPECT_GE(along, 0.95 * std::min(1.0, extent) * (1 - 1e-6));
    EXPECT_LE(along, std::min(1.0, extent) * (1 + 1e-6));
    if (capacity_scale(*problem, *maps, law) >= 1.0) {
      EXPECT_TRUE(tau == law);
    }
  }
}

// ---- the sets as polytopes, for drawing (core/math/polytope)

TEST(Polytope, ACubeWithARedundantAndARepeatedPlaneHasSixSquareFaces) {
  std::vector<HalfSpace> h;
  for (int k = 0; k < 3; ++k) {
    h.push_back({Eigen::Vector3d::Unit(k), 1.0});
    h.push_back({-2.0 * Eigen::Vector3d::Unit(k), 2.0});
  }
  h.push_back({Eigen::Vector3d(1, 1, 1), 5.0});  // touches nothing
  h.push_back({Eigen::Vector3d(1, 1, 0), 2.0});  // an edge only
  h.push_back({Eigen::Vector3d::UnitX(), 1.0});  // again
  const std::vector<PolytopeFace> faces = polytope_faces(h);
  ASSERT_EQ(faces.size(), 6u);
  double area = 0;
  for (const PolytopeFace& f : faces) {
    ASSERT_EQ(f.corners.size(), 4u);
    for (const Eigen::Vector3d& c : f.corners) {
      EXPECT_NEAR(c.cwiseAbs().maxCoeff(), 1.0, 1e-12);
      EXPECT_NEAR(c.dot(f.normal), 1.0, 1e-12);
    }
    for (std::size_t i = 1; i + 1 < f.corners.size(); ++i) {  // counter-clockwise from outside
      area +=
          0.5 * (f.corners[i] - f.corners[0]).cross(f.corners[i + 1] - f.corners[0]).dot(f.normal);
    }
  }
  EXPECT_NEAR(area, 24.0, 1e-9);
  EXPECT_NEAR(inscribed_ellipsoid_scale(h, Eigen::Matrix3d::Identity()), 1.0, 1e-12);
}

// Every corner of the drawn velocity and acceleration polytopes is on the set's boundary (its
// extent along its own direction is 1), the faces close up (V − E + F = 2), the zonotope of m
// generators in general position has m(m − 1) faces, and the inscribed ellipsoid touches.
TEST(Polytope, TheDrawnSetsHaveTheirCornersOnTheBoundary) {
  RandomRobots random(5);
  for (int trial = 0; trial < 10; ++trial) {
    SCOPED_TRACE(trial);
    const Case c = random_case(random, trial);
    const auto problem = capacity_problem(c.params, c.steer, c.limits);
    ASSERT_TRUE(problem);
    const double L = c.params.geometry.base_radius;
    const Eigen::Vector3d unscale(1.0, 1.0, 1.0 / L);
    for (const bool velocity : {true, false}) {
      SCOPED_TRACE(velocity ? "velocity" : "acceleration");
      const std::vector<HalfSpace> h = velocity ? velocity_halfspaces(*problem, L)
                                                : actuator_acceleration_halfspaces(*problem, L);
      const std::vector<PolytopeFace> faces = polytope_faces(h);
      ASSERT_GE(faces.size(), 4u);
      std::vector<Eigen::Vector3d> vertices;
      std::size_t edges = 0;
      for (const PolytopeFace& f : faces) {
        edges += f.corners.size();
        for (const Eigen::Vector3d& y : f.corners) {
          const Eigen::Vector3d x = y.cwiseProduct(unscale);
          const double t = velocity ? velocity_extent(*problem, x)
                                    : acceleration_extent(*problem, ForceSet::actuators, x);
          EXPECT_NEAR(t, 1.0, 1e-7);
          bool known = false;
          for (const Eigen::Vector3d& v : vertices) known |= (v - y).norm() < 1e-9 * y.norm();
          if (!known) vertices.push_back(y);
        }
      }
      EXPECT_EQ(static_cast<long>(vertices.size()) - static_cast<long>(edges / 2) +
                    static_cast<long>(faces.size()),
                2);
      if (!velocity) {
        const long m = 2 * c.params.geometry.count;
        EXPECT_EQ(static_cast<long>(faces.size()), m * (m - 1));
      }
      // the largest copy of a shape inside touches one of the planes
      const Eigen::Matrix3d Q = Eigen::Matrix3d::Identity() + 0.3 * Eigen::Matrix3d::Ones();
      const double scale = inscribed_ellipsoid_scale(h, Q);
      double tightest = 1e300;
      for (const HalfSpace& p : h) {
        const double support = scale * std::sqrt(p.normal.dot(Q.inverse() * p.normal));
        EXPECT_LE(support, p.offset * (1 + 1e-12));
        tightest = std::min(tightest, p.offset - support);
      }
      EXPECT_NEAR(tightest, 0.0, 1e-9);
    }
  }
}

// ---- over designs (core/analyses/capacity_sweeps)

// The isotropic acceleration is the least extent over directions: no direction of a fine fan
// below it, and the direction it names reaches it.
TEST(Capacity, IsotropicAccelerationIsTheLeastOverDirections) {
  RandomRobots random(11);
  for (int trial = 0; trial < 12; ++trial) {
    SCOPED_TRACE(trial);
    const RobotParams p = trial % 2 ? random.with_motors(random.robot()) : random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const double mu = random.uniform(0.3, 1.0);
    const auto problem = capacity_problem(
        p, steer, capacity_limits(p, steer, Twist::Zero(), mu * wheel_loads(p, steer)));
    if (!problem) continue;
    for (const ForceSet set : {ForceSet::actuators, ForceSet::grip, ForceSet::achievable}) {
      const Isotropic iso = isotropic_acceleration(p, steer, mu, set);
      const auto extent = [&](double theta) {
        return acceleration_extent(*problem, set, TwistRate(std::cos(theta), std::sin(theta), 0));
      };
      double least = 1e300;
      for (int k = 0; k < 3600; ++k) least = std::min(least, extent(2 * kPi * k / 3600));
      EXPECT_LE(iso.value, least * (1 + 1e-9));
      EXPECT_GE(iso.value, least * (1 - 1e-4));
      EXPECT_NEAR(extent(iso.direction), iso.value, 1e-9 * iso.value);
    }
  }
}

// With ideal joints (30 N m) and disc wheels the grip limits the paper base's worst direction
// from b = r/√6 on: below it the lateral inertia (the forks swinging at v / b) is the larger, and
// the worst acceleration falls with b; above it the rolling direction is the worst, whatever b.
TEST(Capacity, WithIdealJointsTheWorstAccelerationIsFlatFromROverSqrt6) {
  const RobotParams p = paper_robot(3);
  const double r = p.geometry.wheel_radius, threshold = r / std::sqrt(6.0);
  const AccelerationSearchResult result =
      acceleration_design_search(p, {0.002, 0.1}, std::nullopt, 0.9, 11);
  ASSERT_TRUE(result.plateau);
  EXPECT_NEAR(result.plateau->lo, threshold, 1e-5);
  EXPECT_GT(result.plateau->hi, 2.0 * threshold);
  const double top = result.best.worst_acceleration;
  const auto at = [&](double b) {
    return worst_acceleration_over_headings(with_wheel(p, r, b), 0.9, kPi / 36).worst_acceleration;
  };
  EXPECT_NEAR(at(1.2 * threshold), top, 1e-6 * top);
  EXPECT_LT(at(0.8 * threshold), top * (1 - 1e-3));
  EXPECT_LT(at(0.5 * threshold), at(0.8 * threshold));
}

// ---- spot values: paper-4 as the paper has it (ideal joints, [limits] 30 N m and 12/40 rad/s),
// μ 0.9 and the static loads: every wheel along ψ = 0, and radial

TEST(Capacity, SpotValuesForPaper4) {
  const RobotParams p = paper_robot();
  struct Spot {
    bool parallel;
    double direction_deg, velocity, actuators, acceleration_actuators;
  };
  for (const Spot s :
       {Spot{true, 0, 2.000, 2400.0, 11.650}, Spot{true, 90, 0.240, 6000.0, 29.091},
        Spot{true, 30, 0.480, 2771.3, 13.453}, Spot{false, 0, 0.240, 4200.0, 20.376}}) {
    ModuleVector steer(4);
    for (int i = 0; i < 4; ++i)
      steer[i] = s.parallel ? -p.geometry.beta[static_cast<std::size_t>(i)] : 0.0;
    const ModuleVector loads = wheel_loads(p, steer);
    const auto problem =
        capacity_problem(p, steer, capacity_limits(p, steer, Twist::Zero(), 0.9 * loads));
    const Eigen::Vector3d d(std::cos(deg(s.direction_deg)), std::sin(deg(s.direction_deg)), 0.0);
    EXPECT_NEAR(velocity_extent(*problem, d), s.velocity, 5e-4);
    EXPECT_NEAR(wrench_extent(*problem, ForceSet::actuators, d), s.actuators, 0.05);
    EXPECT_NEAR(acceleration_extent(*problem, ForceSet::actuators, d), s.acceleration_actuators,
                5e-4);
    // grip-limited everywhere: every wheel's disc full, the sum of the loads times μ
    EXPECT_NEAR(wrench_extent(*problem, ForceSet::grip, d), 0.9 * loads.sum(), 1e-5 * loads.sum());
    EXPECT_NEAR(wrench_extent(*problem, ForceSet::achievable, d), 0.9 * loads.sum(),
                1e-5 * loads.sum());
  }
}

}  // namespace
}  // namespace omnicaster
