// The Capacity plot: the largest planar acceleration of the base along each direction in {B}
// (α = 0) under its motors, under its grip, and under both (what it can do), as a polar plot on a
// linear radial axis from 0, with the commanded and the measured acceleration marked.
#pragma once

#include <imgui.h>

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ui/panels/draw.hpp"

namespace omnicaster::widgets {

// A polar plot of values ≥ 0 against an angle on a linear radial axis from 0: closed curves,
// solid or dashed, one filled, and marks (a commanded point with its ray, a measured ring).
struct PolarSeries {
  std::span<const double> angles;  // [rad], 0 along +x (right), counter-clockwise
  std::span<const double> values;
  ImU32 colour = 0;
  bool dashed = false;
  bool filled = false;
  std::string label;
};
struct LinearPolarInput {
  std::vector<PolarSeries> series;
  std::optional<Eigen::Vector2d> commanded;  // (x, y) in the values' unit
  std::optional<Eigen::Vector2d> measured;
  std::string commanded_label = "ẍ_d";
  std::string measured_label = "ẍ";
  std::string unit;   // by the centre
  std::string title;  // above the plot
};

// Where the plot puts the origin and how many pixels one unit is.
struct PolarScale {
  ImVec2 centre;
  float radius;  // the outer ring [px]
  double outer;  // its value
  double step;   // between rings
  int decimals;  // of the ring labels
};
PolarScale linear_polar_scale(const draw::Theme& theme, const plot::Box& box,
                              const LinearPolarInput& in, bool legend);
// A point (x, y) on the plot.
ImVec2 polar_point(const PolarScale& f, const Eigen::Vector2d& a);
// Draws it into `box`, the legend along the bottom when `legend`.
void linear_polar_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                       const LinearPolarInput& in, bool legend);

// The capacity plot: each set's largest acceleration along θ in {B} (α = 0) [m/s²], what the
// base can do (`achievable`) filled, the motors' and the grip's dashed.
struct CapacityPlotInput {
  std::span<const double> directions;             // θ_k [rad]
  std::array<std::span<const double>, 3> radial;  // actuators, grip, achievable [m/s²]
  std::optional<Eigen::Vector2d> commanded;       // ẍ_d (x, y) [m/s²]
  std::optional<Eigen::Vector2d> measured;        // the base's (x, y) [m/s²]
  std::string title;
};
LinearPolarInput capacity_series(const draw::Theme& theme, const CapacityPlotInput& in);
void capacity_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                   const CapacityPlotInput& in, bool legend);

}  // namespace omnicaster::widgets
