#include "core/planning/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/check.hpp"
#include "core/math/se2.hpp"

namespace omnicaster {

namespace {

// Position, velocity and acceleration of every sample, one world component.
struct Knots {
  std::vector<double> p, v, a;
};

// The clamped cubic spline through p at times t with zero end slopes: its slopes and second
// derivatives at the knots (the tridiagonal system for the second derivatives, Thomas'
// algorithm).
void clamped_cubic_spline(const std::vector<double>& t, Knots& k) {
  const std::size_t n = t.size();
  k.v.assign(n, 0.0);
  k.a.assign(n, 0.0);
  if (n < 2) return;
  std::vector<double> h(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) h[i] = t[i + 1] - t[i];
  // rows: h_{i−1} M_{i−1} + 2(h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 (slope_i − slope_{i−1}),
  // with the clamped ends 2 h_0 M_0 + h_0 M_1 = 6 slope_0 and h M_{n−2} + 2 h M_{n−1} = −6 slope
  const auto slope = [&](std::size_t i) { return (k.p[i + 1] - k.p[i]) / h[i]; };
  std::vector<double> lower(n, 0.0), diag(n, 0.0), upper(n, 0.0), rhs(n, 0.0);
  diag[0] = 2.0 * h[0];
  upper[0] = h[0];
  rhs[0] = 6.0 * slope(0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    lower[i] = h[i - 1];
    diag[i] = 2.0 * (h[i - 1] + h[i]);
    upper[i] = h[i];
    rhs[i] = 6.0 * (slope(i) - slope(i - 1));
  }
  lower[n - 1] = h[n - 2];
  diag[n - 1] = 2.0 * h[n - 2];
  rhs[n - 1] = -6.0 * slope(n - 2);
  for (std::size_t i = 1; i < n; ++i) {
    const double m = lower[i] / diag[i - 1];
    diag[i] -= m * upper[i - 1];
    rhs[i] -= m * rhs[i - 1];
  }
  k.a[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) k.a[i] = (rhs[i] - upper[i] * k.a[i + 1]) / diag[i];
  for (std::size_t i = 0; i + 1 < n; ++i) {
    k.v[i] = slope(i) - h[i] * (2.0 * k.a[i] + k.a[i + 1]) / 6.0;
  }
  k.v[n - 1] = 0.0;
}

// Accelerations from the velocities: central differences, one-sided at the ends.
void differentiated(const std::vector<double>& t, Knots& k) {
  const std::size_t n = t.size();
  k.a.assign(n, 0.0);
  if (n < 2) return;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? i : i + 1;
    k.a[i] = (k.v[hi] - k.v[lo]) / (t[hi] - t[lo]);
  }
}

// The quintic through (p, v, a) at both ends of a piece of length h, in τ ∈ [0, 1].
std::array<double, 6> quintic(double p0, double v0, double a0, double p1, double v1, double a1,
                              double h) {
  const double c0 = p0, c1 = v0 * h, c2 = 0.5 * a0 * h * h;
  const double P = p1 - (c0 + c1 + c2), V = v1 * h - (c1 + 2.0 * c2), A = a1 * h * h - 2.0 * c2;
  return {c0,
          c1,
          c2,
          10.0 * P - 4.0 * V + 0.5 * A,
          -15.0 * P + 7.0 * V - A,
          6.0 * P - 3.0 * V + 0.5 * A};
}

}  // namespace

SampledTrajectory::SampledTrajectory(const std::vector<TrajectorySample>& samples) {
  expect(!samples.empty(), "at least one sample");
  const bool twists = samples.front().twist.has_value();
  const bool accelerations = samples.front().acceleration.has_value();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TrajectorySample& s = samples[i];
    expect(std::isfinite(s.t) && s.pose.allFinite(), "finite samples");
    expect(i == 0 || s.t > samples[i - 1].t, "strictly increasing sample times");
    expect(s.twist.has_value() == twists && s.acceleration.has_value() == accelerations,
           "every sample with a twist or none, likewise the accelerations");
    expect(!accelerations || twists, "accelerations with the twists");
    times_.push_back(s.t);
  }
  first_ = samples.front().pose;
  last_ = samples.back().pose;
  std::array<Knots, 3> knots;
  for (int c = 0; c < 3; ++c) {
    Knots& k = knots[static_cast<std::size_t>(c)];
    for (const TrajectorySample& s : samples) k.p.push_back(s.pose[c]);
  }
  if (!twists) {
    for (Knots& k : knots) clamped_cubic_spline(times_, k);
  } else {
    // world-frame rates from the {B} twists and their rates: ẋ = R v, ẍ = R (v̇ + w J2 v)
    for (const TrajectorySample& s : samples) {
      const Twist world = base_to_world(*s.twist, s.pose[2]);
      for (int c = 0; c < 3; ++c) knots[static_cast<std::size_t>(c)].v.push_back(world[c]);
      if (accelerations) {
        const Twist& v = *s.twist;
        const TwistRate spun = *s.acceleration + TwistRate(-v[2] * v[1], v[2] * v[0], 0.0);
        const Twist rate = base_to_world(spun, s.pose[2]);
        for (int c = 0; c < 3; ++c) knots[static_cast<std::size_t>(c)].a.push_back(rate[c]);
      }
    }
    if (!accelerations) {
      for (Knots& k : knots) differentiated(times_, k);
    }
  }
  for (std::size_t i = 0; i + 1 < times_.size(); ++i) {
    const double h = times_[i + 1] - times_[i];
    Piece piece;
    for (std::size_t c = 0; c < 3; ++c) {
      const Knots& k = knots[c];
      piece[c] = quintic(k.p[i], k.v[i], k.a[i], k.p[i + 1], k.v[i + 1], k.a[i + 1], h);
    }
    pieces_.push_back(piece);
  }
}

Reference SampledTrajectory::at(double t) const {
  Reference out;
  if (!(t > times_.front())) {
    out.pose = first_;
    return out;
  }
  if (t >= times_.back()) {
    out.pose = last_;
    return out;
  }
  // the piece holding t, and the world-frame position, velocity and acceleration in it
  const auto upper = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t i = static_cast<std::size_t>(upper - times_.begin()) - 1;
  const double h = times_[i + 1] - times_[i];
  const double tau = (t - times_[i]) / h;
  Eigen::Vector3d p, v, a;
  for (std::size_t c = 0; c < 3; ++c) {
    const std::array<double, 6>& k = pieces_[i][c];
    const auto e = static_cast<Eigen::Index>(c);
    p[e] = k[0] + tau * (k[1] + tau * (k[2] + tau * (k[3] + tau * (k[4] + tau * k[5]))));
    v[e] = (k[1] + tau * (2 * k[2] + tau * (3 * k[3] + tau * (4 * k[4] + tau * 5 * k[5])))) / h;
    a[e] = (2 * k[2] + tau * (6 * k[3] + tau * (12 * k[4] + tau * 20 * k[5]))) / (h * h);
  }
  // in {B} of the pose: v_B = Rᵀ ẋ, v̇_B = Rᵀ ẍ − w J2 v_B
  out.pose = p;
  out.twist = world_to_base(v, p[2]);
  const Twist base_rate = world_to_base(a, p[2]);
  out.acceleration =
      base_rate - TwistRate(-out.twist[2] * out.twist[1], out.twist[2] * out.twist[0], 0.0);
  return out;
}

}  // namespace omnicaster
