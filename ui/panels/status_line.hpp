// The status line along the bottom (time, speed, frame rate, the view's camera and overlays,
// each a command) and the caption over the view (ui/README.md).
#pragma once

#include "ui/panels/panels.hpp"

namespace omnicaster {

void status_panel(const Snapshot& s, PanelCommands& commands);
// The caption centred along the top of `rect`, while it is non-empty.
void caption_window(const Snapshot& s, const PanelRect& rect);

}  // namespace omnicaster
