// The telemetry of a run: one row of named columns per control step (simulate --telemetry).
// Columns and units are listed in the README (simulate).
#pragma once

#include <string>
#include <vector>

#include "app/run/simulation.hpp"

namespace omnicaster {

// The column names for a base of `modules` modules, in row order.
std::vector<std::string> telemetry_columns(int modules);
// One row of `step` for the robot `params` as it is at that step, in the order of
// telemetry_columns.
std::vector<double> telemetry_row(const ControlStep& step, const RobotParams& params);

}  // namespace omnicaster
