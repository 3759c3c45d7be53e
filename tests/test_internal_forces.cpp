// The contact-force maps and the virtual truss (core/dynamics/internal_forces), each against a
// check of its own: the wrench of a torque vector by the virtual work of the no-slip kinematics
// (the rates of core's inverse kinematics, not the maps), contact forces from each wheel's statics
// written out here, truss forces built from the member definition, power balance, optimality
// against random null-space steps, and the spot values of a separate implementation for paper-4 and
// xr4000.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/control/controllers.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::paper_robot;
using testing::RandomRobots;
using testing::xr4000_robot;

RobotParams shipped(const std::string& name) {
  return name == "xr4000" ? xr4000_robot() : paper_robot(4);
}

// The wrench a torque vector puts on the base, by virtual work: Fᵀẋ = τᵀ q̇(ẋ) for the rates
// q̇ = inverse_kinematics(ẋ) of each unit twist.
Wrench wrench_by_virtual_work(const RobotParams& p, const ModuleVector& steer,
                              const JointVector& tau) {
  Wrench f;
  for (int k = 0; k < 3; ++k) f[k] = tau.dot(inverse_kinematics(p, steer, Twist::Unit(k)));
  return f;
}

// Each wheel's statics with a massless wheel and fork: τ_ρ = r u·f, τ_φ = b u⊥·f.
std::vector<Eigen::Vector2d> wheel_forces(const RobotParams& p, const ModuleVector& steer,
                                          const JointVector& tau) {
  std::vector<Eigen::Vector2d> f;
  for (int i = 0; i < p.geometry.count; ++i) {
    const double psi = p.geometry.beta[static_cast<std::size_t>(i)] + steer[i];
    const Eigen::Vector2d u(std::cos(psi), std::sin(psi)), u_perp(-u.y(), u.x());
    f.push_back(tau[drive_index(i)] / p.geometry.wheel_radius * u +
                tau[steer_index(i)] / p.geometry.caster_offset * u_perp);
  }
  return f;
}

double sum_of_squares(const std::vector<Eigen::Vector2d>& f) {
  double s = 0;
  for (const Eigen::Vector2d& fi : f) s += fi.squaredNorm();
  return s;
}

TensionVector random_tensions(std::mt19937& rng, int m, double scale) {
  std::normal_distribution<double> normal(0.0, scale);
  TensionVector t(m);
  for (int k = 0; k < m; ++k) t[k] = normal(rng);
  return t;
}

TEST(VirtualTruss, FanHasTheSidesThenTheDiagonalsFromModuleZero) {
  const VirtualTruss two = fan_truss(2);
  ASSERT_EQ(two.count, 1);
  EXPECT_EQ(two.members[0].from, 0);
  EXPECT_EQ(two.members[0].to, 1);
  for (int n = 3; n <= kMaxModules; ++n) {
    const VirtualTruss t = fan_truss(n);
    ASSERT_EQ(t.count, 2 * n - 3);
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(t.members[static_cast<std::size_t>(i)].from, i);
      EXPECT_EQ(t.members[static_cast<std::size_t>(i)].to, (i + 1) % n);
    }
    for (int k = 2; k <= n - 2; ++k) {
      const TrussMember d = t.members[static_cast<std::size_t>(n + k - 2)];
      EXPECT_EQ(d.from, 0);
      EXPECT_EQ(d.to, k);
    }
  }
}

TEST(ContactForceMaps, TheLawGivesTheWrenchAndTheTensionsAskedFor) {
  RandomRobots random(7);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const RobotParams p = random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const auto maps = contact_force_maps(p, steer);
    ASSERT_TRUE(maps.has_value());
    const int m = maps->truss.count;
    ASSERT_EQ(m, 2 * p.geometry.count - 3);
    const Wrench force(std::normal_distribution<>(0, 100)(rng),
                       std::normal_distribution<>(0, 100)(rng),
                       std::normal_distribution<>(0, 30)(rng));
    const TensionVector tensions = random_tensions(rng, m, 40.0);
    const JointVector tau = distribute_torques(*maps, force, tensions);
    // the wrench, by virtual work
    EXPECT_LT((wrench_by_virtual_work(p, steer, tau) - force).norm(), 1e-9 * (1 + force.norm()));
    // the tensions: the contact forces minus those of the zero-tension law are the truss's own,
    // a pair ∓t e_ij per member, built here from the definition
    const std::vector<Eigen::Vector2d> f = wheel_forces(p, steer, tau);
    const std::vector<Eigen::Vector2d> f0 =
        wheel_forces(p, steer, distribute_torques(*maps, force, TensionVector::Zero(m)));
    std::vector<Eigen::Vector2d> truss(static_cast<std::size_t>(p.geometry.count),
                                       Eigen::Vector2d::Zero());
    for (int k = 0; k < m; ++k) {
      const TrussMember member = maps->truss.members[static_cast<std::size_t>(k)];
      const Eigen::Vector2d ci = contact_point(module_geometry(p, member.from), steer[member.from]);
      const Eigen::Vector2d cj = contact_point(module_geometry(p, member.to), steer[member.to]);
      const Eigen::Vector2d e = (cj - ci).normalized();
      truss[static_cast<std::size_t>(member.from)] -= tensions[k] * e;
      truss[static_cast<std::size_t>(member.to)] += tensions[k] * e;
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
      EXPECT_LT((f[i] - f0[i] - truss[i]).norm(), 1e-8 * (1 + tensions.norm()));
    }
    // and the read-out gives them back
    EXPECT_LT((torque_tensions(*maps, tau) - tensions).norm(), 1e-8 * (1 + tensions.norm()));
  }
}

TEST(ContactForceMaps, TensionTorquesDoNoWorkAndPowerBalances) {
  RandomRobots random(3);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const RobotParams p = random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const auto maps = contact_force_maps(p, steer);
    ASSERT_TRUE(maps.has_value());
    const int m = maps->truss.count;
    const Twist twist = random.twist();
    const JointVector rates = inverse_kinematics(p, steer, twist);
    // null-space torques: no wrench, no power on consistent rates
    const JointVector internal =
        distribute_torques(*maps, Wrench::Zero(), random_tensions(rng, m, 50));
    EXPECT_LT(wrench_by_virtual_work(p, steer, internal).norm(), 1e-9 * (1 + internal.norm()));
    EXPECT_NEAR(internal.dot(rates), 0.0, 1e-9 * (1 + internal.norm() * rates.norm()));
    // τᵀq̇ = Fᵀẋ for the whole law
    const Wrench force(30, -50, 7);
    const JointVector tau = distribute_torques(*maps, force, random_tensions(rng, m, 50));
    EXPECT_NEAR(tau.dot(rates), force.dot(twist), 1e-9 * (1 + tau.norm() * rates.norm()));
    // consistent rates stretch no member; a slipping wheel does
    EXPECT_LT(elongation_rates(*maps, rates).norm(), 1e-9 * (1 + rates.norm()));
    JointVector slipping = rates;
    slipping[drive_index(0)] += 1.0;
    EXPECT_GT(elongation_rates(*maps, slipping).norm(), 1e-3 * p.geometry.wheel_radius);
  }
}

TEST(ContactForceMaps, EachLawIsOptimalAgainstRandomNullSpaceSteps) {
  RandomRobots random(9);
  std::mt19937 rng(13);
  for (int trial = 0; trial < 100; ++trial) {
    const RobotParams p = random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const auto maps = contact_force_maps(p, steer);
    const auto lpi = left_pseudo_inverse(augmented_inverse_jacobian(p, steer));
    ASSERT_TRUE(maps && lpi);
    const int m = maps->truss.count;
    const Wrench force(100, 40, -20);
    const JointVector zero_internal = distribute_torques(*maps, force, TensionVector::Zero(m));
    const JointVector min_torque = joint_torques(*lpi, force);
    const double least_forces = sum_of_squares(wheel_forces(p, steer, zero_internal));
    for (int step = 0; step < 10; ++step) {
      const JointVector null_step =
          distribute_torques(*maps, Wrench::Zero(), random_tensions(rng, m, 5.0));
      EXPECT_GE(sum_of_squares(wheel_forces(p, steer, zero_internal + null_step)),
                least_forces * (1 - 1e-12));
      EXPECT_GE((min_torque + null_step).norm(), min_torque.norm() * (1 - 1e-12));
    }
    EXPECT_LE(min_torque.norm(), zero_internal.norm() * (1 + 1e-12));
  }
}

// The grip-balanced law: the wrench by virtual work, and no step that makes no wrench lowers
// Σ |f_i|² / c_i; equal grips give the zero-internal law; on a translation every wheel uses the
// same share of its grip; a wheel without grip gets nothing.
TEST(ContactForceMaps, TheGripBalancedLawIsOptimalForItsWeights) {
  RandomRobots random(21);
  std::mt19937 rng(22);
  const auto weighted = [](const std::vector<Eigen::Vector2d>& f, const ModuleVector& grip) {
    double s = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      s += f[i].squaredNorm() / grip[static_cast<Eigen::Index>(i)];
    }
    return s;
  };
  for (int trial = 0; trial < 100; ++trial) {
    const RobotParams p = random.robot();
    const int n = p.geometry.count;
    const ModuleVector steer = random.steer(n);
    const auto maps = contact_force_maps(p, steer);
    ASSERT_TRUE(maps);
    const int m = maps->truss.count;
    ModuleVector grip(n);
    for (int i = 0; i < n; ++i) grip[i] = random.uniform(50.0, 600.0);
    const Wrench force(100, -40, 25);
    const JointVector tau = distribute_torques_by_grip(*maps, force, TensionVector::Zero(m), grip);
    EXPECT_TRUE(wrench_by_virtual_work(p, steer, tau).isApprox(force, 1e-9));
    const double best = weighted(wheel_forces(p, steer, tau), grip);
    for (int step = 0; step < 10; ++step) {
      const JointVector null_step =
          distribute_torques(*maps, Wrench::Zero(), random_tensions(rng, m, 5.0));
      EXPECT_GE(weighted(wheel_forces(p, steer, tau + null_step), grip), best * (1 - 1e-12));
    }
    // equal grips: the least Σ|f_i|², the zero-internal law
    const JointVector even = distribute_torques_by_grip(*maps, force, TensionVector::Zero(m),
                                                        ModuleVector::Constant(n, 300.0));
    EXPECT_TRUE(even.isApprox(distribute_torques(*maps, force, TensionVector::Zero(m)), 1e-9));
    // a push through the grips' centroid Σ c_i C_i / Σ c_i: every wheel uses the same share of
    // its grip (with weights c_i² the heavier wheels would use more)
    {
      Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
      for (int i = 0; i < n; ++i) {
        const double psi = p.geometry.beta[static_cast<std::size_t>(i)] + steer[i];
        const double h = p.geometry.base_radius, b = p.geometry.caster_offset;
        const Eigen::Vector2d contact(h * std::cos(p.geometry.beta[static_cast<std::size_t>(i)]) -
                                          b * std::cos(psi),
                                      h * std::sin(p.geometry.beta[static_cast<std::size_t>(i)]) -
                                          b * std::sin(psi));
        centroid += grip[i] * contact;
      }
      centroid /= grip.sum();
      const Eigen::Vector2d push(100, -40);
      const Wrench through(push.x(), push.y(), centroid.x() * push.y() - centroid.y() * push.x());
      const std::vector<Eigen::Vector2d> f = wheel_forces(
          p, steer, distribute_torques_by_grip(*maps, through, TensionVector::Zero(m), grip));
      for (int i = 1; i < n; ++i) {
        EXPECT_NEAR(f[static_cast<std::size_t>(i)].norm() / grip[i], f[0].norm() / grip[0],
                    1e-9 * f[0].norm() / grip[0]);
      }
    }
    // a wheel in the air carries nothing (the others still make the wrench, where they can)
    if (n >= 4) {
      grip[1] = 0.0;
      const JointVector lifted =
          distribute_torques_by_grip(*maps, force, TensionVector::Zero(m), grip);
      EXPECT_LT(lifted.segment<2>(2).norm(), 1e-6 * lifted.norm());
      EXPECT_TRUE(wrench_by_virtual_work(p, steer, lifted).isApprox(force, 1e-6));
    }
  }
}

TEST(ContactForceMaps, WheelRadiusEqualToTheOffsetMakesTheLeastTorqueTensionFree) {
  RandomRobots random(21);
  for (int trial = 0; trial < 50; ++trial) {
    RobotParams p = random.robot();
    p.geometry.caster_offset = p.geometry.wheel_radius;
    const ModuleVector steer = random.steer(p.geometry.count);
    const auto maps = contact_force_maps(p, steer);
    const auto lpi = left_pseudo_inverse(augmented_inverse_jacobian(p, steer));
    ASSERT_TRUE(maps && lpi);
    const JointVector tau = joint_torques(*lpi, Wrench(120, -80, 15));
    EXPECT_LT(torque_tensions(*maps, tau).norm(), 1e-9 * tau.norm() / p.geometry.wheel_radius);
    // the negative control: r ≠ b carries internal force
    p.geometry.caster_offset = 0.5 * p.geometry.wheel_radius;
    const auto maps_b = contact_force_maps(p, steer);
    const auto lpi_b = left_pseudo_inverse(augmented_inverse_jacobian(p, steer));
    const JointVector tau_b = joint_torques(*lpi_b, Wrench(120, -80, 15));
    EXPECT_GT(internal_force_norm(*maps_b, contact_forces(*maps_b, tau_b)), 1e-3);
  }
}

TEST(ContactForceMaps, InternalVelocityDampingIsDissipative) {
  RandomRobots random(17);
  std::mt19937 rng(19);
  for (int trial = 0; trial < 100; ++trial) {
    const RobotParams p = random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const auto maps = contact_force_maps(p, steer);
    ASSERT_TRUE(maps.has_value());
    JointVector rates(2 * p.geometry.count);  // any rates, slipping or not
    for (int j = 0; j < rates.size(); ++j) rates[j] = std::normal_distribution<>(0, 5)(rng);
    const double gain = 150.0;
    const TensionVector stretch = elongation_rates(*maps, rates);
    const JointVector tau = distribute_torques(*maps, Wrench::Zero(), -gain * stretch);
    EXPECT_NEAR(tau.dot(rates), -gain * stretch.squaredNorm(),
                1e-9 * (1 + gain * stretch.squaredNorm()));
    EXPECT_LE(tau.dot(rates), 1e-12);
  }
}

// Spot values from a separate implementation of the same maps (a design note's table): the
// tensions of the least-torque law at the radial rest pose under F = Λ_aug (0, 1.5, 0).
TEST(ContactForceMaps, SpotValuesForPaper4AndXr4000) {
  struct Case {
    std::string robot;
    Wrench force;
    std::vector<double> tensions;  // of J_LPIᵀF [N], ±0.05
    double internal, total;        // |f_int| and |f| [N], ±0.5
  };
  const std::vector<Case> cases = {
      {"paper-4", {0, 309.2, 0}, {-39.6, -39.6, 39.6, 39.6, 0}, 112, 191},
      {"paper-4", {309.2, 0, 0}, {-39.6, 39.6, 39.6, -39.6, 0}, 112, 191},
      {"xr4000", {0, 250.4, 0}, {-48.0, 0, 48.0, 0, 0}, 96, 158},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.robot);
    const RobotParams p = shipped(c.robot);
    const ModuleVector radial = ModuleVector::Zero(p.geometry.count);
    // the wrench itself: Λ_aug ẍ at the radial pose
    const Eigen::Vector3d accel = c.force.normalized() * 1.5;
    EXPECT_LT((task_space_inertia(p, radial) * accel - c.force).norm(), 0.1);
    const auto maps = contact_force_maps(p, radial);
    const auto lpi = left_pseudo_inverse(augmented_inverse_jacobian(p, radial));
    ASSERT_TRUE(maps && lpi);
    const JointVector min_torque = joint_torques(*lpi, c.force);
    const TensionVector t = torque_tensions(*maps, min_torque);
    for (int k = 0; k < t.size(); ++k)
      EXPECT_NEAR(t[k], c.tensions[static_cast<std::size_t>(k)], 0.05);
    const ContactForces f = contact_forces(*maps, min_torque);
    EXPECT_NEAR(internal_force_norm(*maps, f), c.internal, 0.5);
    EXPECT_NEAR(f.norm(), c.total, 0.5);
    // the zero-internal law: no tension at all
    const JointVector zero = distribute_torques(*maps, c.force, TensionVector::Zero(t.size()));
    EXPECT_LT(torque_tensions(*maps, zero).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(internal_force_norm(*maps, contact_forces(*maps, zero)), 1e-9);
  }
}

TEST(ContactForceMaps, EmptyWhereEveryContactPointIsAtOnePlace) {
  RobotParams p = paper_robot(4);
  p.geometry.caster_offset = p.geometry.base_radius;  // radial wheels put every C_i at the centre
  EXPECT_FALSE(contact_force_maps(p, ModuleVector::Zero(4)).has_value());
  EXPECT_FALSE(internal_damping_rate(p, ModuleVector::Zero(4)).has_value());
  EXPECT_TRUE(contact_force_maps(p, ModuleVector::Constant(4, 0.3)).has_value());
}

TEST(InternalDamping, TheBoundKeepsAnExplicitStepStable) {
  // the rate λ is the fastest decay of internal slip under t = −K ε̇: one explicit step of
  // A Δq̇ = −dt K BᵀE Eᵀ B q̇ multiplies that mode by 1 − dt K λ, stable while dt K λ < 2
  const RobotParams p = shipped("paper-4");
  const double dt = 1e-3;
  const double bound = internal_damping_bound(p, dt);
  EXPECT_GT(bound, 250.0);  // about 2 / (dt · 7 kg⁻¹)
  EXPECT_LT(bound, 300.0);
  const ModuleInertia inertia = resolve_module_inertia(p);
  // iterate the step on random slipping rates at the worst steer angles found, just inside and
  // just outside the bound
  std::mt19937 rng(23);
  ModuleVector worst = ModuleVector::Zero(4);
  double worst_rate = 0;
  for (int k = 0; k < 2000; ++k) {
    ModuleVector steer(4);
    for (int i = 0; i < 4; ++i) steer[i] = std::uniform_real_distribution<>(-3.2, 3.2)(rng);
    if (const auto r = internal_damping_rate(p, steer); r && *r > worst_rate)
      worst_rate = *r, worst = steer;
  }
  EXPECT_LE(worst_rate, max_internal_damping_rate(p) * (1 + 1e-9));  // the search found the worst
  const auto maps = contact_force_maps(p, worst);
  for (const double factor : {0.95, 1.05}) {
    const double gain = factor * 2.0 / (dt * worst_rate);
    JointVector rates(8);
    for (int j = 0; j < 8; ++j) rates[j] = std::normal_distribution<>(0, 1)(rng);
    const double start = rates.norm();
    for (int step = 0; step < 2000; ++step) {
      const JointVector tau =
          distribute_torques(*maps, Wrench::Zero(), -gain * elongation_rates(*maps, rates));
      for (int i = 0; i < 4; ++i) {
        rates[drive_index(i)] += dt * tau[drive_index(i)] / inertia.wheel_spin_inertia;
        rates[steer_index(i)] += dt * tau[steer_index(i)] / inertia.wheel_yaw_inertia;
      }
    }
    if (factor < 1) {
      EXPECT_LT(rates.norm(), 1.01 * start);
    } else {
      EXPECT_GT(rates.norm(), 1e3 * start);
    }
  }
}

}  // namespace
}  // namespace omnicaster
