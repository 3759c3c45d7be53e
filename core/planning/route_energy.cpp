#include "core/planning/route_energy.hpp"

#include "core/dynamics/motors.hpp"

namespace omnicaster {

double electrical_power(const RobotParams& params, const PointValues& values) {
  double power = 0.0;
  for (int j = 0; j < values.joint_torques.size(); ++j)
    power +=
        motor_point(params, j, values.joint_torques[j], values.joint_rates[j]).electrical_power;
  return power;
}

double path_energy(const RobotParams& params, const TimedPath& timed) {
  // each interval at its own s̈ at both ends
  double energy = 0.0;
  for (std::size_t k = 0; k + 1 < timed.points.size(); ++k) {
    const TimedPoint &a = timed.points[k], &b = timed.points[k + 1];
    energy += 0.5 *
              (electrical_power(params, a.values) + electrical_power(params, b.values_before)) *
              (b.t - a.t);
  }
  return energy;
}

}  // namespace omnicaster
