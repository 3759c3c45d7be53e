#include "app/frames/capacity_snapshot.hpp"

#include "core/kinematics/platform_kinematics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace omnicaster {

namespace {

std::vector<PolytopeFace> faces_if_inside(const std::vector<HalfSpace>& halfspaces) {
  const bool inside = std::all_of(halfspaces.begin(), halfspaces.end(), [](const HalfSpace& h) {
    return std::isfinite(h.offset) && h.offset > 1e-9 * h.normal.norm();
  });
  return inside && !halfspaces.empty() ? polytope_faces(halfspaces) : std::vector<PolytopeFace>{};
}

}  // namespace

std::shared_ptr<const CapacitySnapshot> capacity_snapshot(const RobotParams& params,
                                                          const ModuleVector& steer,
                                                          const JointVector& joint_speeds,
                                                          const ModuleVector& grip) {
  const auto problem =
      capacity_problem(params, steer, capacity_limits_at(params, joint_speeds, grip));
  if (!problem) return nullptr;
  auto out = std::make_shared<CapacitySnapshot>();
  out->length = params.geometry.base_radius;
  out->velocity = faces_if_inside(velocity_halfspaces(*problem, out->length));
  out->acceleration = faces_if_inside(actuator_acceleration_halfspaces(*problem, out->length));
  constexpr int kDirections = 72;
  for (int k = 0; k < kDirections; ++k) {
    const double theta = 2.0 * std::numbers::pi * k / kDirections;
    out->directions.push_back(theta);
    const TwistRate d(std::cos(theta), std::sin(theta), 0.0);
    for (const ForceSet set : {ForceSet::actuators, ForceSet::grip, ForceSet::achievable}) {
      out->radial[static_cast<std::size_t>(set)].push_back(acceleration_extent(*problem, set, d));
    }
  }
  return out;
}

std::shared_ptr<const std::vector<CapacityPolarSample>> capacity_figure_sweep(
    const RobotParams& params, double friction) {
  constexpr double step = std::numbers::pi / 90.0;
  const std::array<int, 3> counts{3, 4, 5};
  auto out = std::make_shared<std::vector<CapacityPolarSample>>(
      capacity_polar_sweep(params, counts, step, friction));
  for (int k = 0; k < 180; ++k) {
    const double psi = k * step;
    const ModuleVector steer = parallel_steer(params, psi);
    out->push_back({0, psi, isotropic_acceleration(params, steer, friction, ForceSet::actuators),
                    isotropic_acceleration(params, steer, friction, ForceSet::grip),
                    isotropic_acceleration(params, steer, friction, ForceSet::achievable)});
  }
  return out;
}

}  // namespace omnicaster
