// Publication figures: the panels' widgets alone in one full-frame window, on white,
// with a title, axis labels and a legend — Fig 4 (ellipses), Fig 5 (design map), Fig 6 (polar).
#pragma once

#include <optional>
#include <string_view>

#include "ui/snapshot.hpp"

namespace omnicaster {

// fig4..fig6 as in the paper; ellipsoids: Fig 4's ellipses as the full ellipsoids in 3D; duty: a
// run's operating points on the motors' envelopes (a motor datasheet's picture); capacity: Fig 6's
// form for the isotropic achievable acceleration, beside the accelerations at the given steering
enum class FigureKind { fig4, fig5, fig6, ellipsoids, duty, capacity };
inline constexpr NameTable<FigureKind, 6> kFigureKinds{{{
    {FigureKind::fig4, "fig4"},
    {FigureKind::fig5, "fig5"},
    {FigureKind::fig6, "fig6"},
    {FigureKind::ellipsoids, "ellipsoids"},
    {FigureKind::duty, "duty"},
    {FigureKind::capacity, "capacity"},
}}};

inline constexpr const char* kFigureWindow = "Figure";

// The font size [px] a figure of this size reads best with: make the ImguiFrame with it (the
// figure scales its lines and margins with ImGui's current font size, so any size works).
float figure_font_size(int width, int height);

// Draws the figure over the whole width×height frame, inside an ImGui frame (between
// ImguiFrame::begin_frame and end_frame), in a window named kFigureWindow. Fig 4 uses
// `analysis`; Fig 5 `design->design_grid` and `design->optimum`; Fig 6 `design->polar_reference`
// and `polar_current`; the duty figure `duty` (not null) and `params`' motors; the capacity figure
// `capacity_polar` (not null) and `capacity`; all use `metric`
// and `params` for labels.
// @throws std::invalid_argument for a null `snapshot.design` (or `duty` for the duty figure,
//   `capacity_polar` for the capacity figure) or a
//   non-positive size.
void draw_figure(FigureKind kind, const Snapshot& snapshot, int width, int height);

}  // namespace omnicaster
