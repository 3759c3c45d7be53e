#include "app/reports/design_report.hpp"

#include <cmath>
#include <numbers>

#include "core/base/units.hpp"

namespace omnicaster {

namespace {

nlohmann::json candidate_json(const DesignCandidate& c) {
  return {{"caster_offset", c.caster_offset},
          {"wheel_radius", c.wheel_radius},
          {"worst_condition", json_number(c.worst_condition)},
          {"worst_heading_deg", rad_to_deg(c.worst_heading)}};
}

nlohmann::json acceleration_json(const AccelerationCandidate& c) {
  return {{"caster_offset", c.caster_offset},
          {"wheel_radius", c.wheel_radius},
          {"worst_acceleration", json_number(c.worst_acceleration)},
          {"worst_heading_deg", rad_to_deg(c.worst_heading)}};
}

}  // namespace

ConditionDesign condition_design(const RobotParams& params, Interval offset,
                                 std::optional<Interval> radius, InertiaMetric metric) {
  ConditionDesign d{metric, design_search(params, offset, std::nullopt, metric), {}, {}};
  if (radius) {
    d.line = optimal_line(params, offset, *radius, metric);
    if (!d.line->radius) d.over_both = design_search(params, offset, radius, metric, 21);
  }
  return d;
}

nlohmann::json design_json(const ConditionDesign& d) {
  nlohmann::json table = nlohmann::json::array();
  for (const DesignCandidate& c : d.result.table) table.push_back(candidate_json(c));
  nlohmann::json summary = {{"caster_offset", d.result.best.caster_offset},
                            {"wheel_radius", d.result.best.wheel_radius},
                            {"worst_condition", json_number(d.result.best.worst_condition)},
                            {"metric", kInertiaMetrics.name(d.metric)},
                            {"table", table}};
  if (d.line) {
    nlohmann::json samples = nlohmann::json::array();
    for (const DesignCandidate& c : d.line->samples) samples.push_back(candidate_json(c));
    summary["line"] = samples;
    summary["optimal_ratio"] = d.line->ratio ? nlohmann::json(*d.line->ratio) : nullptr;
    summary["radius_range"] = d.line->radius
                                  ? nlohmann::json({d.line->radius->lo, d.line->radius->hi})
                                  : nlohmann::json(nullptr);
    summary["best_over_both"] = d.over_both ? candidate_json(d.over_both->best) : nullptr;
  }
  return summary;
}

AccelerationDesign acceleration_design(const RobotParams& params, Interval offset,
                                       std::optional<Interval> radius, double friction) {
  AccelerationSearchResult result =
      acceleration_design_search(params, offset, radius, friction, radius ? 11 : 21);
  const double r = result.best.wheel_radius;
  return {friction, std::move(result),
          worst_acceleration_over_headings(with_wheel(params, r, r / std::sqrt(6.0)), friction,
                                           std::numbers::pi / 36),
          worst_acceleration_over_headings(params, friction, std::numbers::pi / 36)};
}

nlohmann::json design_json(const AccelerationDesign& d) {
  nlohmann::json table = nlohmann::json::array();
  for (const AccelerationCandidate& c : d.result.table) table.push_back(acceleration_json(c));
  nlohmann::json summary = acceleration_json(d.result.best);
  summary["objective"] = "acceleration";
  summary["friction"] = d.friction;
  summary["at_r_over_sqrt6"] = acceleration_json(d.at_r_over_sqrt6);
  summary["as_built"] = acceleration_json(d.as_built);
  summary["plateau"] = d.result.plateau
                           ? nlohmann::json({d.result.plateau->lo, d.result.plateau->hi})
                           : nlohmann::json(nullptr);
  summary["table"] = table;
  return summary;
}

Table polar_table(const std::vector<PolarSample>& samples) {
  Table table{
      {"count", "heading_deg", "cond_paper", "cond_locked", "cond_free", "cond_maneuverability"},
      {}};
  for (const PolarSample& s : samples) {
    table.rows.push_back({double(s.count), rad_to_deg(s.heading), s.cond.inertia_paper,
                          s.cond.inertia_locked, s.cond.inertia_free, s.cond.maneuverability});
  }
  return table;
}

Table capacity_polar_table(const std::vector<CapacityPolarSample>& samples) {
  Table table{{"count", "heading_deg", "accel_actuators", "accel_grip", "accel_achievable",
               "achievable_direction_deg"},
              {}};
  for (const CapacityPolarSample& s : samples) {
    table.rows.push_back({double(s.count), rad_to_deg(s.heading), s.actuators.value, s.grip.value,
                          s.achievable.value, rad_to_deg(s.achievable.direction)});
  }
  return table;
}

}  // namespace omnicaster
