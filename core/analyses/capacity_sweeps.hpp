// The capacity over designs (core/README.md, Capacity): the isotropic acceleration, the least of
// the achievable accelerations over planar directions, against the common heading (Fig 6's form)
// and the caster offset (and wheel radius) that maximise its worst case over headings: the
// paper's design question asked with the motors' limits and the wheels' grip.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/analyses/capacity.hpp"
#include "core/analyses/design_search.hpp"

namespace omnicaster {

// The least extent of `set`'s accelerations over planar directions (α zero), at rest at `steer` on
// a level floor of friction μ: the least of 72 directions, refined by golden section between its
// neighbours. Zero where forward kinematics is undefined.
Isotropic isotropic_acceleration(const RobotParams& params, const ModuleVector& steer,
                                 double friction, ForceSet set);

struct CapacityPolarSample {
  int count;             // N
  double heading;        // ψ [rad]
  Isotropic actuators;   // [m/s², rad]
  Isotropic grip;        // [m/s², rad]
  Isotropic achievable;  // [m/s², rad]
};
// For each N in `counts`, modules in polar symmetry, every wheel along ψ = 0, step, … < 2π.
std::vector<CapacityPolarSample> capacity_polar_sweep(const RobotParams& params,
                                                      std::span<const int> counts,
                                                      double heading_step, double friction);

struct AccelerationCandidate {
  double wheel_radius;        // r [m]
  double caster_offset;       // b [m]
  double worst_acceleration;  // the least over headings of the isotropic achievable [m/s²]
  double worst_heading;       // ψ [rad] where it occurs
};
AccelerationCandidate worst_acceleration_over_headings(const RobotParams& params, double friction,
                                                       double heading_step);

struct AccelerationSearchResult {
  AccelerationCandidate best;
  std::vector<AccelerationCandidate> table;  // the coarse grid that seeded the refinement, r-major
  // With r fixed: the offsets that all reach the best figure within kPlateauTolerance, when the
  // optimum is a range rather than one b (the worst direction's limit does not depend on b), its
  // ends found to 1e-6 of the interval.
  std::optional<Interval> plateau;
};
inline constexpr double kPlateauTolerance = 1e-6;
// Coarse grid over b (× r when given), then golden-section refinement around the best cell,
// maximising the worst-direction, worst-heading achievable acceleration; with r fixed, the
// plateau of equally good offsets when there is one.
// @pre valid intervals, grid_points >= 3, heading_step > 0.
AccelerationSearchResult acceleration_design_search(const RobotParams& params,
                                                    Interval caster_offset,
                                                    std::optional<Interval> wheel_radius,
                                                    double friction, int grid_points = 21,
                                                    double heading_step = std::numbers::pi / 36);

}  // namespace omnicaster
