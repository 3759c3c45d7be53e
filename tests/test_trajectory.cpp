// The sampled trajectory (core/planning/trajectory.hpp) against what it must be: through every
// sample's pose (and twist and acceleration where given), C² across the samples, its twist and
// acceleration the derivatives of its own pose (numeric differentiation of the world-frame pose,
// then expressed in {B}), at rest before the first and after the last sample, and integrated on
// SE(2) its twist gives back its pose.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/math/se2.hpp"
#include "core/planning/trajectory.hpp"

namespace omnicaster {
namespace {

std::vector<TrajectorySample> wavy_samples(bool twists, bool accelerations) {
  std::vector<TrajectorySample> out;
  std::mt19937 rng(7);
  std::uniform_real_distribution<> jitter(-0.05, 0.05);
  double t = 0;
  for (int k = 0; k < 12; ++k) {
    TrajectorySample s;
    s.t = t;
    s.pose = k == 0 ? Pose2::Zero() : Pose2(0.3 * k + jitter(rng), std::sin(0.5 * k), 0.2 * k);
    if (twists) s.twist = k == 0 ? Twist::Zero() : Twist(0.3 + jitter(rng), jitter(rng), 0.1);
    if (accelerations) s.acceleration = TwistRate(jitter(rng), jitter(rng), jitter(rng));
    out.push_back(s);
    t += 0.4 + 0.3 * std::abs(std::sin(k));  // uneven spacing
  }
  return out;
}

// The world-frame position, velocity and acceleration of the pose at t, by central differences.
struct WorldMotion {
  Eigen::Vector3d p, v, a;
};
WorldMotion differentiated(const SampledTrajectory& tr, double t, double h = 1e-4) {
  const Pose2 m = tr.at(t - h).pose, c = tr.at(t).pose, p = tr.at(t + h).pose;
  return {c, (p - m) / (2 * h), (p - 2 * c + m) / (h * h)};
}

TEST(Trajectory, PassesThroughItsSamplesAndTheirTwistsAndAccelerations) {
  for (const bool accelerations : {false, true}) {
    const std::vector<TrajectorySample> samples = wavy_samples(true, accelerations);
    const SampledTrajectory tr(samples);
    for (std::size_t k = 1; k + 1 < samples.size(); ++k) {
      const Reference r = tr.at(samples[k].t);
      EXPECT_TRUE(r.pose.isApprox(samples[k].pose, 1e-12));
      EXPECT_TRUE(r.twist.isApprox(*samples[k].twist, 1e-9)) << k;
      if (accelerations) {
        EXPECT_TRUE(r.acceleration.isApprox(*samples[k].acceleration, 1e-9)) << k;
      }
    }
  }
  const std::vector<TrajectorySample> poses = wavy_samples(false, false);
  const SampledTrajectory tr(poses);
  for (const TrajectorySample& s : poses) EXPECT_TRUE(tr.at(s.t).pose.isApprox(s.pose, 1e-12));
}

TEST(Trajectory, IsTwiceDifferentiableAcrossEverySample) {
  for (const bool twists : {false, true}) {
    const std::vector<TrajectorySample> samples = wavy_samples(twists, false);
    const SampledTrajectory tr(samples);
    for (std::size_t k = 1; k + 1 < samples.size(); ++k) {
      const double t = samples[k].t, e = 1e-7;
      const Reference before = tr.at(t - e), after = tr.at(t + e);
      EXPECT_LT((before.pose - after.pose).norm(), 1e-5);
      EXPECT_LT((before.twist - after.twist).norm(), 1e-4) << k;
      EXPECT_LT((before.acceleration - after.acceleration).norm(), 1e-3) << k;
    }
  }
}

TEST(Trajectory, ItsTwistAndAccelerationAreItsPosesDerivativesInTheBaseFrame) {
  const SampledTrajectory tr(wavy_samples(false, false));
  for (double t = 0.3; t < tr.end_time() - 0.3; t += 0.37) {
    const Reference r = tr.at(t);
    const WorldMotion w = differentiated(tr, t);
    // in {B}: v_B = Rᵀ ṗ; v̇_B = Rᵀ p̈ − w J2 v_B, with R of the pose's own heading
    const double c = std::cos(w.p[2]), s = std::sin(w.p[2]);
    const Twist twist(c * w.v[0] + s * w.v[1], -s * w.v[0] + c * w.v[1], w.v[2]);
    const Eigen::Vector2d rotated(c * w.a[0] + s * w.a[1], -s * w.a[0] + c * w.a[1]);
    const TwistRate rate(rotated.x() + twist[2] * twist[1], rotated.y() - twist[2] * twist[0],
                         w.a[2]);
    EXPECT_TRUE(r.twist.isApprox(twist, 1e-6)) << t;
    EXPECT_LT((r.acceleration - rate).norm(), 1e-3 * (1 + rate.norm())) << t;
  }
}

TEST(Trajectory, ItsTwistIntegratedOnSe2GivesBackItsPose) {
  const SampledTrajectory tr(wavy_samples(false, false));
  Pose2 pose = Pose2::Zero();
  const double dt = 1e-4;
  for (double t = 0; t < tr.end_time(); t += dt)
    pose = integrate_twist(pose, tr.at(t + 0.5 * dt).twist, dt);
  const Pose2 end = tr.at(tr.end_time()).pose;
  EXPECT_LT((pose - end).head<2>().norm(), 1e-5);
  EXPECT_LT(std::abs(wrap_angle(pose[2] - end[2])), 1e-6);
}

TEST(Trajectory, HoldsItsFirstPoseBeforeAndItsLastAtRestAfter) {
  std::vector<TrajectorySample> samples = wavy_samples(false, false);
  for (TrajectorySample& s : samples) s.t += 1.0;  // starting at t = 1 s
  const SampledTrajectory tr(samples);
  const Reference before = tr.at(0.5), after = tr.at(tr.end_time() + 3.0);
  EXPECT_TRUE(before.pose.isApprox(samples.front().pose));
  EXPECT_TRUE(before.twist.isZero());
  EXPECT_TRUE(after.pose.isApprox(samples.back().pose));
  EXPECT_TRUE(after.twist.isZero() && after.acceleration.isZero());
  // from poses alone the clamped spline starts and ends at rest: no step in the twist
  EXPECT_LT(tr.at(samples.front().t + 1e-6).twist.norm(), 1e-4);
  EXPECT_LT(tr.at(tr.end_time() - 1e-6).twist.norm(), 1e-4);
}

TEST(Trajectory, ACircleAtConstantSpeedHasTheCircleTwist) {
  // a quarter turn sampled every 0.05 s with its exact twist: the heading follows the tangent,
  // so the twist in {B} is (v, 0, v / R) throughout and the acceleration zero between samples
  std::vector<TrajectorySample> samples;
  const double radius = 2.0, speed = 0.5, omega = speed / radius;
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.05 * k, angle = omega * t;
    samples.push_back({t, Pose2(radius * std::sin(angle), radius * (1 - std::cos(angle)), angle),
                       Twist(speed, 0.0, omega), TwistRate::Zero()});
  }
  const SampledTrajectory tr(samples);
  for (double t = 0.21; t < 2.9; t += 0.1) {
    const Reference r = tr.at(t);
    EXPECT_TRUE(r.twist.isApprox(Twist(speed, 0.0, omega), 1e-6)) << t;
    EXPECT_LT(r.acceleration.norm(), 1e-5) << t;
    EXPECT_NEAR(r.pose.head<2>().norm(), 2 * radius * std::sin(0.5 * omega * t), 1e-7);
  }
}

}  // namespace
}  // namespace omnicaster
