// The analyses the panels show that change only with the robot (Fig 5 grid, Fig 6 curves, the
// design optimum): computed once per design and shared by every frame.
#pragma once

#include <memory>

#include "ui/snapshot.hpp"

namespace omnicaster {

// Polar sweeps every 1° for N = 3, 4, 5 and for the robot itself; a 48 × 48 (r, b) grid around
// its wheel (r from 0.4 to 2.5 times, b from 0.05 to 2 times its radius) at ψ = 0; the paper
// metric's best b for the robot's r, and its optimal curve over that box. For a figure
// (`figure`), a 200 × 200 grid, Fig 5's contours from the function (120 rows) and, where the
// motors' rotors weigh on the joints, the ideal joints' optimal line and Fig 6 curves.
std::shared_ptr<const DesignAnalyses> compute_design_analyses(const RobotParams& params,
                                                              bool figure = false);

}  // namespace omnicaster
