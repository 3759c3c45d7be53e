// What surrounds the robot, built per frame from the camera (no GL): the sky above the horizon,
// the metric grid on the floor, and the fog that fades the floor into the horizon. The floor
// itself is the clear colour: everything on it is drawn in painter's order without depth, since
// from an eye above the floor any solid in front of a floor point hides it.
//
// Cheap on purpose: on llvmpipe every full-screen shaded pass costs milliseconds, so nothing here
// covers more of the frame than it must (the grid is thin lines, the sky and fog are bands).
#pragma once

#include <vector>

#include "ui/scene/camera.hpp"
#include "ui/scene/mesh_builder.hpp"

namespace omnicaster {

// Where the floor fades into the horizon colour: the distance from the camera target [m].
struct FogRange {
  double start;
  double end;
};
FogRange fog_range(const CameraView& view);

// The radius about the base within which the 0.1 m lines show [m].
inline constexpr double kMinorGridRadius = 1.6;

struct Backdrop {
  std::vector<FlatVertex> sky;  // in normalised device coordinates (z = 0), opaque
  LineMesh minor_grid;          // 0.1 m lines, faded in the shader about the base (minor_fade)
  LineMesh grid;                // 1 m lines, then the world axes
  FlatMesh fog;                 // world, z = 0: rings of rising opacity out to the horizon
  // where the grid fades out (its lines would crowd to a band below the horizon): about (x, y)
  // from `fade_start` to `fade_end` [m]; fade_end = 0 for none (top view)
  Eigen::Vector2d fade_centre = Eigen::Vector2d::Zero();
  double fade_start = 0;
  double fade_end = 0;
  // the minor lines' fade: about the base from 0.6 to 1 × kMinorGridRadius
  Eigen::Vector2d minor_fade_centre = Eigen::Vector2d::Zero();

  void clear() {
    sky.clear();
    minor_grid.clear();
    grid.clear();
    fog.clear();
  }
};

// Fills `backdrop` for the camera (from camera_matrices for the same view and base pose).
// Grid: 1 m lines (world axes tinted: x axis red, y axis green) over the fogged extent about the
// target (perspective) or the view (top), faded where 1 m cells shrink below ~6 px on screen;
// 0.1 m lines within kMinorGridRadius of the base, fading towards its edge (one segment each: the
// fade is the line shader's, since llvmpipe's cost is about a microsecond per triangle).
void build_backdrop(const CameraMatrices& camera, const CameraView& view, const Pose2& base_pose,
                    int width, int height, Backdrop& backdrop);

}  // namespace omnicaster
