// The 3D view's camera as pure math (no GL): view and projection matrices for a CameraView and the
// base pose, and the projection of world points to pixels. World frame: z up, metres.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "core/base/types.hpp"
#include "ui/snapshot.hpp"

namespace omnicaster {

// Everything a frame needs from the camera. Matrices follow OpenGL: eye space looks down −z,
// clip → normalised device coordinates (NDC) by the perspective divide, NDC x, y, z in [−1, 1].
struct CameraMatrices {
  Eigen::Matrix4d view;        // world → eye
  Eigen::Matrix4d projection;  // eye → clip
  Eigen::Matrix4d view_proj;   // projection · view: world → clip
  Eigen::Vector3d eye;         // p_WE, the eye in world [m]
  Eigen::Vector3d target;      // p_WT, the point the view is centred on, in world [m]
  double near_plane;           // [m]
  double far_plane;            // [m]
  bool orthographic;           // top mode
  // the frame's normalised device coordinates from the region's: ndc = scale ⊙ ndc_region +
  // offset (1, 0 for the whole frame)
  Eigen::Vector2d ndc_scale;
  Eigen::Vector2d ndc_offset;
};

// The part of a frame the 3D view is framed in [px], from the frame's top-left corner: the region
// the panels leave free. Empty (the default): the whole frame.
struct ViewRegion {
  double x = 0, y = 0, w = 0, h = 0;
  bool empty() const { return !(w > 0.0 && h > 0.0); }
};

// The pitch the orbit modes actually use: clamped to [0, π/2 − 0.002] so the view never looks
// from below the floor or degenerates straight down (the top mode is for that).
double clamped_pitch(double pitch);

// The camera for one frame of width×height pixels (aspect = width / height):
// - follow: target = the base position on the floor (x, y, 0); the eye orbits it at `distance`,
//   azimuth θ + `yaw` (so the view turns with the base), elevation `pitch`; perspective.
// - fixed: as follow about `view.target`, azimuth `yaw` in the world frame.
// - top: straight down onto the base position, world +x to the right and +y up on screen;
//   orthographic, framing as a perspective view at `distance` would (half-height d·tan(fov/2)).
//   yaw and pitch are ignored.
// With a `region`, the camera frames that part of the frame as it would a frame of the region's
// size (the target at the region's centre, fov_y across its height; an off-centre frustum), and
// the rest of the frame shows the same scene beyond its edges, under the panels. A region
// smaller than 16 px either way, or empty, is the whole frame.
// @throws std::invalid_argument for a non-positive size, a non-finite pose or camera value, or a
//   non-positive distance or field of view (fov_y must be in (0, π)).
CameraMatrices camera_matrices(const CameraView& view, const Pose2& base_pose, int width,
                               int height, const ViewRegion& region = {});
// The region camera_matrices frames: `region` clipped to the frame, or the whole frame.
ViewRegion framed_region(const ViewRegion& region, int width, int height);

// Right-handed look-at (gluLookAt): eye space x right, y up, looking down −z.
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up);
// gluPerspective: vertical field of view fov_y [rad], aspect = width / height.
Eigen::Matrix4d perspective(double fov_y, double aspect, double near_plane, double far_plane);
// glOrtho, symmetric about the view axis.
Eigen::Matrix4d orthographic(double half_width, double half_height, double near_plane,
                             double far_plane);

// Where a world point lands in a width×height image, in continuous pixel coordinates with (0, 0)
// at the top-left corner of the top-left pixel, x right, y down (rows top-down, as
// OsmesaContext::read_rgb returns them): pixel (i, j) covers [i, i+1) × [j, j+1), its centre is
// (i + 0.5, j + 0.5). Points behind the eye (clip w ≤ 0) give (NaN, NaN).
Eigen::Vector2d project_to_pixel(const Eigen::Matrix4d& view_proj, const Eigen::Vector3d& world,
                                 int width, int height);

// The point of the floor (z = 0, world xy) under the pixel `pixel` of a width×height image (as
// project_to_pixel's coordinates): where the ray from the eye through it meets the floor; none
// where it does not (a pixel above the horizon).
std::optional<Eigen::Vector2d> floor_point(const Eigen::Matrix4d& view_proj,
                                           const Eigen::Vector2d& pixel, int width, int height);

}  // namespace omnicaster
