// `design`'s and `sweep polar`'s reports (README.md, Design search): the searches' results and
// their JSON, shared by the command line and the Python package.
#pragma once

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/reports/json_output.hpp"
#include "core/analyses/capacity_sweeps.hpp"
#include "core/analyses/design_search.hpp"
#include "core/analyses/sweeps.hpp"

namespace omnicaster {

// The best b for the robot's own r; with r free, also the best b across the radius range, which
// is a line b = ratio · r when the optimum is not one design (core/README.md, Analyses).
struct ConditionDesign {
  InertiaMetric metric;
  DesignSearchResult result;
  std::optional<OptimalLine> line;
  std::optional<DesignSearchResult> over_both;  // a 2-D search, when the optimum is one design
};
ConditionDesign condition_design(const RobotParams& params, Interval caster_offset,
                                 std::optional<Interval> wheel_radius, InertiaMetric metric);
nlohmann::json design_json(const ConditionDesign& design);

// The design maximising the least achievable acceleration over planar directions and headings
// (core/analyses/capacity_sweeps.hpp), beside b = r/√6 (the ideal-joint optimum of the paper's
// metric) and the design as built.
struct AccelerationDesign {
  double friction;
  AccelerationSearchResult result;
  AccelerationCandidate at_r_over_sqrt6;
  AccelerationCandidate as_built;
};
// @pre 0 < friction.
AccelerationDesign acceleration_design(const RobotParams& params, Interval caster_offset,
                                       std::optional<Interval> wheel_radius, double friction);
nlohmann::json design_json(const AccelerationDesign& design);

// `sweep polar`'s tables, one row per (N, ψ), angles in degrees.
Table polar_table(const std::vector<PolarSample>& samples);
Table capacity_polar_table(const std::vector<CapacityPolarSample>& samples);

}  // namespace omnicaster
