// The Wheels table's dial (ui/README.md): one module seen from above, drawn with ImDrawList.
#pragma once

#include <imgui.h>

#include "core/model/robot_params.hpp"
#include "ui/panels/draw.hpp"
#include "ui/snapshot.hpp"

namespace omnicaster::widgets {

// A module seen from above in {B}: its steer-axis direction β (tick on the rim), the wheel along
// ψ = β + φ, an arrow ∝ ρ̇ / ρ̇max along ±u, and an arc ∝ φ̇ / φ̇max at the rim.
void wheel_dial(ImDrawList* list, const draw::Theme& theme, ImVec2 centre, float radius,
                const WheelSnapshot& wheel, const Limits& limits, ImU32 colour);

}  // namespace omnicaster::widgets
