#include "core/math/se2.hpp"

#include <cmath>
#include <numbers>

namespace omnicaster {

Pose2 integrate_twist(const Pose2& pose, const Twist& twist, double dt) {
  const double dtheta = twist[2] * dt;
  // exp map: displacement in {B} = V(dθ) · v dt, with V = [[s, −c], [c, s]] for
  // s = sin dθ / dθ and c = (1 − cos dθ) / dθ (series near zero)
  double s, c;
  if (std::abs(dtheta) < 1e-6) {
    const double t2 = dtheta * dtheta;
    s = 1.0 - t2 / 6.0;
    c = dtheta / 2.0 - dtheta * t2 / 24.0;
  } else {
    s = std::sin(dtheta) / dtheta;
    c = (1.0 - std::cos(dtheta)) / dtheta;
  }
  const double dx = (s * twist[0] - c * twist[1]) * dt;
  const double dy = (c * twist[0] + s * twist[1]) * dt;
  const double ct = std::cos(pose[2]), st = std::sin(pose[2]);
  return {pose[0] + ct * dx - st * dy, pose[1] + st * dx + ct * dy, pose[2] + dtheta};
}

double wrap_angle(double angle) {
  const double two_pi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle + std::numbers::pi, two_pi);
  if (a <= 0.0) a += two_pi;
  return a - std::numbers::pi;
}

Eigen::Vector3d pose_error_in_base(const Pose2& pose, const Pose2& target) {
  const double ct = std::cos(pose[2]), st = std::sin(pose[2]);
  const double dx = target[0] - pose[0], dy = target[1] - pose[1];
  return {ct * dx + st * dy, -st * dx + ct * dy, wrap_angle(target[2] - pose[2])};
}

Twist world_to_base(const Twist& world_twist, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  return {ct * world_twist[0] + st * world_twist[1], -st * world_twist[0] + ct * world_twist[1],
          world_twist[2]};
}

Twist base_to_world(const Twist& base_twist, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  return {ct * base_twist[0] - st * base_twist[1], st * base_twist[0] + ct * base_twist[1],
          base_twist[2]};
}

}  // namespace omnicaster
