// The Ellipsoids panel and figure: the inertia and maneuverability ellipsoids of the snapshot's
// configuration in 3D (ui/panels/ellipsoid_plot.hpp), the angular axis scaled by L.
#pragma once

#include "core/analyses/ellipsoids.hpp"
#include "ui/panels/draw.hpp"
#include "ui/panels/ellipsoid_plot.hpp"
#include "ui/snapshot.hpp"

namespace omnicaster {

// Both ellipsoids at the snapshot's steer angles, with L = `length` (h, the base radius, when not
// positive), and their ω = 0 sections.
struct SnapshotEllipsoids {
  double length;  // L [m]
  // false when a matrix is singular (J_aug⁻¹ loses rank for some two-module steer angles): the
  // plots then say so instead of drawing
  bool valid = true;
  Ellipsoid inertia;
  Ellipsoid maneuverability;
  Ellipse inertia_section;
  Ellipse maneuverability_section;
  // the snapshot's capacity polytopes at this L (empty without): the velocity set around the
  // maneuverability ellipsoid, the actuators' accelerations around the inertia ellipsoid
  std::vector<PolytopeFace> velocity_set;
  std::vector<PolytopeFace> acceleration_set;
};
SnapshotEllipsoids snapshot_ellipsoids(const Snapshot& s, double length = 0.0);

// The two plots side by side in `box` with their condition numbers below, each beside the
// unit-consistent planar one (the inertia's of the snapshot's metric).
void draw_ellipsoid_pair(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                         const Snapshot& s, const SnapshotEllipsoids& e,
                         const widgets::EllipsoidView& view);

}  // namespace omnicaster
