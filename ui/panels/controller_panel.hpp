// The Controller panel (ui/README.md): the controller's mode, gains and limits, the reference
// against the measured twist, the pose error, the odometry's drift, what limits the reference,
// and the torque law (a choice that returns a command).
#pragma once

#include "ui/panels/panels.hpp"

namespace omnicaster {

void controller_panel(const Snapshot& s, PanelCommands& commands);

}  // namespace omnicaster
