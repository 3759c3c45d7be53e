#include "core/planning/caster_swing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/base/check.hpp"
#include "core/math/se2.hpp"
#include "core/model/module_geometry.hpp"

namespace omnicaster {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// points along a swing at which the bound is evaluated (each a sine, a cosine and a logarithm);
// the bound's minimum over them is within 0.5% of the true one for the swings of the shipped
// robots (tests/test_caster_swing.cpp checks it against a fine march)
constexpr int kSwingPoints = 48;

// One caster's equation along the direction: dΔ/ds = c − k sin Δ.
struct Swing {
  double k;        // |v_S| / b [1/m per unit t]
  double c;        // d_w
  double stable;   // Δ_s
  double root;     // √(k² − c²)
  double rate;     // φ̇_max
  double braking;  // a

  // min over Δ from `from` to the extreme `to` of limit(Δ)² + 2 a s(Δ), square-rooted, with
  // s(Δ) = |F(Δ) − F(from)| / √(k² − c²) and F(Δ) = ln |sin((Δ − Δ_s)/2) / cos((Δ + Δ_s)/2)|;
  // the sines and cosines along the grid by rotation (one logarithm a point)
  double bound(double from, double to) const {
    const double h = (to - from) / kSwingPoints;
    const double ch = std::cos(h), sh = std::sin(h), chh = std::cos(0.5 * h),
                 shh = std::sin(0.5 * h);
    double sd = std::sin(from), cd = std::cos(from);  // Δ
    const double a0 = 0.5 * (from - stable), b0 = 0.5 * (from + stable);
    double sa = std::sin(a0), ca = std::cos(a0);  // (Δ − Δ_s)/2
    double sb = std::sin(b0), cb = std::cos(b0);  // (Δ + Δ_s)/2
    const double start_f = std::log(std::abs(sa / cb));
    double best = kInfinity;
    for (int j = 0; j <= kSwingPoints; ++j) {
      const double g = std::abs(k * sd - c);
      const double s = std::abs(std::log(std::abs(sa / cb)) - start_f) / root;
      const double limit = g > 0.0 ? rate / g : kInfinity;
      best = std::min(best, limit * limit + 2.0 * braking * s);
      const double sd1 = sd * ch + cd * sh, cd1 = cd * ch - sd * sh;
      const double sa1 = sa * chh + ca * shh, ca1 = ca * chh - sa * shh;
      const double sb1 = sb * chh + cb * shh, cb1 = cb * chh - sb * shh;
      sd = sd1, cd = cd1, sa = sa1, ca = ca1, sb = sb1, cb = cb1;
    }
    return std::sqrt(best);
  }
};

double module_swing_limit(const ModuleGeometry& g, double steer, const Twist& d,
                          const SwingLimits& limits, double enough) {
  const Eigen::Vector2d axis = steer_axis(g);
  const Eigen::Vector2d v(d[0] - d[2] * axis.y(), d[1] + d[2] * axis.x());
  const double c = d[2];
  const double k = v.norm() / g.caster_offset;
  const double largest = k + std::abs(c);
  if (!(largest > 0.0)) return kInfinity;  // this caster does not turn
  // below this speed no angle asks too much of it: enough for the caller, or a caster that
  // circles for ever, whose largest rate comes within a turn
  const double safe = limits.steer_rate / largest;
  if (safe >= enough || k <= std::abs(c)) return safe;
  const double delta = wrap_angle(std::atan2(v.y(), v.x()) - heading(g, steer));
  const double now = std::abs(k * std::sin(delta) - c);
  const double instant = now > 0.0 ? limits.steer_rate / now : kInfinity;
  // trailing side: |k sin Δ − c| only falls on the way to Δ_s
  if (std::abs(delta) <= 0.5 * kPi) return instant;

  // the swing ahead, in (π/2, 3π/2): down through π/2 if Δ₀ is below the leading root, else up
  // through 3π/2; within the margin of the root, from the margin on either side it may fall
  const double stable = std::asin(c / k);
  const Swing swing{k, c, stable, std::sqrt(k * k - c * c), limits.steer_rate, limits.braking};
  const double leading = kPi - stable;
  const double at = delta < 0.0 ? delta + 2.0 * kPi : delta;
  const double margin = limits.unstable_margin;
  double bound = instant;
  if (at <= leading + margin) {
    bound = std::min(bound, swing.bound(std::min(at, leading - margin), 0.5 * kPi));
  }
  if (at >= leading - margin) {
    bound = std::min(bound, swing.bound(std::max(at, leading + margin), 1.5 * kPi));
  }
  return bound;
}

}  // namespace

double swing_speed_limit(const RobotParams& params, const ModuleVector& steer,
                         const Twist& direction, const SwingLimits& limits, double enough) {
  expect(steer.size() == params.geometry.count, "one steer angle per module");
  expect(direction.allFinite(), "a finite direction");
  expect(limits.steer_rate > 0.0 && limits.braking >= 0.0 && limits.unstable_margin > 0.0,
         "positive limits");
  double bound = kInfinity;
  for (int i = 0; i < params.geometry.count; ++i) {
    bound = std::min(
        bound, module_swing_limit(module_geometry(params, i), steer[i], direction, limits, enough));
  }
  return bound;
}

}  // namespace omnicaster
