// A joint kind's operating points on its motor's torque–speed envelope, as a motor datasheet draws
// it (README.md, Motors): motor speed across, motor torque up, all four quadrants; the current
// limit (peak), the stall line, the braking limit and the continuous rating. For ideal joints, the
// joint's own torque and speed in the [limits] box.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/model/robot_params.hpp"
#include "ui/panels/draw.hpp"

namespace omnicaster::widgets {

struct OperatingPoints {
  std::string title;    // "drives", "steers"
  const Motor* motor;   // null: ideal joints
  double torque_limit;  // ideal joints: the [limits] torque [N m]
  double speed_limit;   // ideal joints: the [limits] rate [rad/s]
  // per module, (speed [rad/s], torque [N m]) at the motor (core/dynamics/motors.hpp, motor_point),
  // oldest first: a trail whose last point is the current one, or a whole run's points
  std::vector<std::vector<Eigen::Vector2d>> points;
  bool trails = true;  // a line through each module's points and its last one marked; else dots
};

// The envelope's lines in the plot's units (rpm, N m): for each direction of speed, the driving
// limit (the current limit, then the stall line down to the no-load speed) and the braking limit
// out to `speed_span` [rpm].
std::vector<std::vector<Eigen::Vector2d>> envelope_lines(const Motor& motor, double speed_span);

// The plot in `box`; `quadrant_labels` writes "driving" and "braking" in their quadrants.
void operating_points_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                           const OperatingPoints& in, bool quadrant_labels);
// Its legend: the envelope's lines and one entry per module.
std::vector<draw::LegendEntry> operating_points_legend(const draw::Theme& theme, const Motor* motor,
                                                       int modules);

}  // namespace omnicaster::widgets
