// The casters' swing bound (core/planning/caster_swing.hpp) against the kinematics it summarises:
// a base braking along the twist from the bound, its steer angles integrated through J_aug⁻¹
// (Eq 11) step by step, keeps every steer rate within the limit, and from just above the bound it
// does not; a pure translation against the tangent half-angle form of the swing; a trailing wheel
// needs only its rate now; a caster that circles for ever is bounded by its largest rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/kinematics/platform_kinematics.hpp"
#include "core/math/se2.hpp"
#include "core/model/module_geometry.hpp"
#include "core/planning/caster_swing.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::kPi;

// The steer rates per unit speed along `direction` at `steer` (Eq 11, the steer rows).
ModuleVector steer_rates_per_speed(const RobotParams& p, const ModuleVector& steer,
                                   const Twist& direction) {
  const JointVector rates = inverse_kinematics(p, steer, direction);
  ModuleVector out(p.geometry.count);
  for (int i = 0; i < p.geometry.count; ++i) out[i] = rates[steer_index(i)];
  return out;
}

// The largest |φ̇_i| of a base starting at speed t0 along `direction` and braking at `braking`
// (t falls as √(t0² − 2 a s) along the distance s), its steer angles integrated by RK4 in s.
double largest_rate_while_braking(const RobotParams& p, ModuleVector steer,
                                  const Twist& direction, double t0, double braking) {
  const double total = t0 * t0 / (2.0 * braking);
  const double ds = std::min(p.geometry.caster_offset / 400.0, total / 2000.0);
  double largest = 0.0;
  for (double s = 0.0; s < total; s += ds) {
    const double t = std::sqrt(std::max(0.0, t0 * t0 - 2.0 * braking * s));
    const ModuleVector k1 = steer_rates_per_speed(p, steer, direction);
    largest = std::max(largest, t * k1.cwiseAbs().maxCoeff());
    const ModuleVector k2 = steer_rates_per_speed(p, steer + 0.5 * ds * k1, direction);
    const ModuleVector k3 = steer_rates_per_speed(p, steer + 0.5 * ds * k2, direction);
    const ModuleVector k4 = steer_rates_per_speed(p, steer + ds * k3, direction);
    steer += ds / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return largest;
}

// How far wheel i is from leading along the direction [rad] (the unstable root of its swing).
double distance_from_leading(const RobotParams& p, const ModuleVector& steer,
                             const Twist& d, int i) {
  const ModuleGeometry g = module_geometry(p, i);
  const Eigen::Vector2d s = steer_axis(g);
  const Eigen::Vector2d v(d[0] - d[2] * s.y(), d[1] + d[2] * s.x());
  const double k = v.norm() / g.caster_offset, c = d[2];
  if (k <= std::abs(c)) return kPi;
  const double delta = std::atan2(v.y(), v.x()) - heading(g, steer[i]);
  return std::abs(wrap_angle(delta - (kPi - std::asin(c / k))));
}

TEST(CasterSwing, BrakingFromTheBoundKeepsEverySteerRateAndFromAboveItDoesNot) {
  testing::RandomRobots random(41);
  const double rate = 10.0;
  int tight = 0;
  for (int trial = 0; trial < 40; ++trial) {
    RobotParams p = random.robot();
    p.geometry.count = std::min(p.geometry.count, 5);  // keep the integration short
    p.geometry.beta = polar_symmetric_angles(p.geometry.count, random.uniform(-0.3, 0.3));
    ModuleVector steer(p.geometry.count);
    for (int i = 0; i < p.geometry.count; ++i) steer[i] = random.uniform(-kPi, kPi);
    const double angle = random.uniform(-kPi, kPi);
    const Twist direction(std::cos(angle), std::sin(angle), random.uniform(-1.0, 1.0));
    const SwingLimits limits{rate, random.uniform(0.5, 4.0), 0.02};
    const double bound = swing_speed_limit(p, steer, direction, limits);
    ASSERT_GT(bound, 0.0);
    if (!std::isfinite(bound)) continue;
    // from just below: within the limit (the bound's 48 points along a swing are within 0.5%)
    EXPECT_LE(largest_rate_while_braking(p, steer, direction, 0.999 * bound, limits.braking),
              rate * 1.005)
        << "trial " << trial;
    // from above, where no wheel starts within the margin of leading (there the bound is
    // conservative on purpose): beyond it
    bool near_leading = false;
    for (int i = 0; i < p.geometry.count; ++i)
      near_leading |= distance_from_leading(p, steer, direction, i) < 0.1;
    if (!near_leading) {
      EXPECT_GT(largest_rate_while_braking(p, steer, direction, 1.02 * bound, limits.braking),
                rate)
          << "trial " << trial;
      ++tight;
    }
  }
  EXPECT_GE(tight, 20);  // most trials test tightness too
}

TEST(CasterSwing, APureTranslationMatchesTheHalfAngleFormOfTheSwing) {
  // one module at β = 0 moving along −x while its wheel points back toward +x, 0.3 rad short of
  // leading: the swing obeys dΔ/ds = −sin Δ / b, i.e. tan(Δ/2) = tan(Δ₀/2) e^{−s/b}
  RobotParams p = testing::paper_robot(2);
  const double b = p.geometry.caster_offset, rate = 12.0, braking = 1.5 / 0.8;
  const double delta0 = kPi - 0.3;
  const Twist direction(-0.8, 0.0, 0.0);
  // Δ is the angle from u to v_S = direction: ψ = π − Δ₀ for both wheels (module 1 at β = π)
  ModuleVector steer(2);
  steer << wrap_angle(kPi - delta0), wrap_angle(kPi - delta0 - kPi);
  const double bound = swing_speed_limit(p, steer, direction, {rate, braking, 0.02});
  // the test's own minimum over the swing, in units of t (|direction| = 0.8 m/s per unit t)
  const double speed = direction.head<2>().norm();
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= 200000; ++j) {
    const double delta = delta0 + (0.5 * kPi - delta0) * j / 200000.0;
    const double s = b * std::log(std::tan(0.5 * delta0) / std::tan(0.5 * delta)) / speed;
    const double limit = rate * b / (speed * std::sin(delta));
    best = std::min(best, limit * limit + 2.0 * braking * s);
  }
  EXPECT_NEAR(bound, std::sqrt(best), 2e-3 * std::sqrt(best));
  // and the swing binds well below the base's speed at the start (0.3 rad from leading)
  EXPECT_LT(bound * speed, 0.6);
}

TEST(CasterSwing, ATrailingWheelNeedsOnlyItsRateNow) {
  RobotParams p = testing::paper_robot(4);
  const Twist direction(0.5, 0.2, 0.0);
  // every wheel 0.4 rad off trailing the motion: the rate only falls from here
  ModuleVector steer(4);
  const double motion = std::atan2(direction.y(), direction.x());
  for (int i = 0; i < 4; ++i)
    steer[i] = wrap_angle(motion + 0.4 - p.geometry.beta[static_cast<std::size_t>(i)]);
  const double rate = 12.0;
  const double bound = swing_speed_limit(p, steer, direction, {rate, 1.0, 0.02});
  const double now = steer_rates_per_speed(p, steer, direction).cwiseAbs().maxCoeff();
  EXPECT_NEAR(bound, rate / now, 1e-12 * rate / now);
}

TEST(CasterSwing, ACasterThatCirclesForEverIsBoundedByItsLargestRate) {
  // a spin about the base centre with h < b is impossible; instead spin about a point within b
  // of module 0's steer axis: S_0 = (h, 0), the centre of rotation at (h, 0.5 b)
  RobotParams p = testing::paper_robot(4);
  const double h = p.geometry.base_radius, b = p.geometry.caster_offset;
  const double w = 1.0;
  const Twist direction(0.5 * b * w, -h * w, w);  // v = −w J2 p_centre
  const ModuleGeometry g = module_geometry(p, 0);
  const Eigen::Vector2d s = steer_axis(g);
  const double k = Eigen::Vector2d(direction[0] - w * s.y(), direction[1] + w * s.x()).norm() / b;
  ASSERT_LT(k, std::abs(w));  // it circles
  const double rate = 12.0;
  const double bound = swing_speed_limit(p, ModuleVector::Zero(4), direction, {rate, 1.0, 0.02});
  EXPECT_LE(bound, rate / (k + std::abs(w)) * (1 + 1e-12));
  // braking slowly enough for three turns of that caster (dΔ/ds = w − k sin Δ), its rate comes
  // within 1% of the limit
  const double turns = 3.0 * 2.0 * kPi / (std::abs(w) - k);
  EXPECT_GE(largest_rate_while_braking(p, ModuleVector::Zero(4), direction, bound,
                                       bound * bound / (2.0 * turns)),
            rate * 0.99);
}

}  // namespace
}  // namespace omnicaster
