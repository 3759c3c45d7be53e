// An ellipsoid over (vx, vy, L ω) drawn in 3D with ImGui's draw list: a lit, translucent surface
// (triangles sorted back to front), its principal axes and its ω = 0 section, under an
// orthographic view that turns about the vertical (yaw) and tips (pitch). The picture is pure
// geometry (EllipsoidPicture), so tests can check what is drawn without ImGui.
#pragma once

#include <imgui.h>

#include <array>
#include <string>
#include <vector>

#include "core/analyses/ellipsoids.hpp"
#include "core/math/polytope.hpp"
#include "ui/panels/draw.hpp"

namespace omnicaster::widgets {

// The orthographic view: eye direction from azimuth `yaw` about the ω axis and elevation `pitch`.
struct EllipsoidView {
  double yaw = -0.9;    // [rad]
  double pitch = 0.55;  // [rad], clamped to ±1.4
};

// The ellipsoid projected into a box: everything in pixels, depth towards the viewer.
struct EllipsoidPicture {
  struct Triangle {
    std::array<ImVec2, 3> corners;
    float depth;     // mean depth of the corners (larger = nearer)
    float lighting;  // Lambert term in [0, 1] of the surface normal
  };
  std::vector<Triangle> surface;              // back to front
  std::array<std::array<ImVec2, 2>, 3> axes;  // each principal axis, end to end (−a d, +a d)
  std::vector<ImVec2> section;                // the ω = 0 section, closed
  std::array<ImVec2, 3> frame_axes;           // the tips of the vx, vy and L ω axes
  ImVec2 centre;
  double pixels_per_unit;  // the drawing scale [px per unit of the semi-axes]
  // with a polytope: its faces, behind the ellipsoid and in front of it, and the factor c the
  // ellipsoid was scaled by (the largest copy inside the polytope, xᵀ Q x = c²; 1 without)
  struct Face {
    std::vector<ImVec2> corners;
    float lighting;
  };
  std::vector<Face> polytope_back;
  std::vector<Face> polytope_front;
  double ellipsoid_scale = 1.0;
};

// Pixels of a point x = (vx, vy, L ω) for this view, centre and scale.
ImVec2 project(const EllipsoidView& view, ImVec2 centre, double scale, const Eigen::Vector3d& x);

// The picture of `e` (and of its ω = 0 `section`) fitted into `box` (the largest semi-axis 0.42
// of the box's smaller side, or `pixels_per_unit` when positive). With a `polytope` (its faces in
// the same coordinates) the polytope is fitted instead, and the ellipsoid drawn as its largest
// copy inside it, at the same scale.
EllipsoidPicture ellipsoid_picture(const Ellipsoid& e, const Ellipse& section,
                                   const EllipsoidView& view, const plot::Box& box,
                                   double pixels_per_unit = 0.0,
                                   const std::vector<PolytopeFace>* polytope = nullptr);

// the section's colour: the theme's orange (Okabe–Ito)
inline constexpr int kSectionSeries = 1;

struct EllipsoidPlotInput {
  const Ellipsoid* ellipsoid = nullptr;
  Ellipse section;
  ImU32 colour = 0;
  std::string title;      // above the plot
  std::string rate_axis;  // the label of the L ω axis, with L
  std::array<std::string, 2> planar_axes{"vx", "vy"};
  EllipsoidView view;
  // the set around it (translucent faces), the ellipsoid its largest copy inside; null: alone
  const std::vector<PolytopeFace>* polytope = nullptr;
};
// Draws the picture into `box`: the frame axes (vx, vy, L ω), the surface, the principal axes
// and the section over it, the title at the top.
void ellipsoid_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                    const EllipsoidPlotInput& in);

}  // namespace omnicaster::widgets
