// The Plan panel (ui/README.md): a planned route's timing. Above, the phase plane: the speed ṡ
// along the path parameter s under its limit curve (the largest ṡ each point's own limits allow),
// the stops between pieces, and where the base is in the plan now; below, the share of each limit
// the plan uses against time (joint torques of their envelopes, joint rates, grip, the [limits]
// speeds and accelerations), with now.
#pragma once

#include "ui/panels/draw.hpp"
#include "ui/snapshot.hpp"

namespace omnicaster {

// Where the plan is at the run's time `t`: its s, ṡ and time into the plan (clamped to the plan's
// ends), interpolated between its grid points.
struct PlanPosition {
  double s = 0.0;
  double speed = 0.0;
  double t = 0.0;
};
// @pre profile.t has two points or more, non-decreasing.
PlanPosition plan_position(const PlanProfile& profile, double t);

// The panel's content in the current window for `s.route` (a note where there is none).
void plan_panel(const Snapshot& s, const draw::Theme& theme);

}  // namespace omnicaster
