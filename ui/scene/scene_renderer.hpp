// The 3D view: draws a Snapshot with GL 3.3 core into the bound framebuffer — sky, floor with a
// metric grid, blob shadows, trails, the inertia and maneuverability ellipses, fog, the robot
// (chassis, steer rings, forks, rolling wheels), its steer arrows and contact-force arrows —
// anti-aliased. Text (grid and module labels, the legend with the ellipses' scales) goes through
// ImGui: see draw_labels.
//
// A frame, in the app's loop:
//   scene.draw(snapshot, w, h);                    // 1. the 3D view, replaces the whole frame
//   ui.begin_frame(w, h, dt);                      // 2. ImGui
//   SceneRenderer::draw_labels(ImGui::GetBackgroundDrawList(), snapshot, w, h);
//   ... panels ...
//   ui.end_frame();                                // 3. ImGui over the view
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>

#include "ui/scene/camera.hpp"
#include "ui/snapshot.hpp"

struct ImDrawList;

namespace omnicaster {

struct SceneRendererOptions {
  // Every line on the floor (grid, trails, ellipse rims) is anti-aliased in its own shader; the
  // robot's edges need more:
  // - robot: only the robot's bounding rectangle on screen is drawn at 2×2 samples per pixel
  //   (supersampled), then averaged and composited over the floor (exact, since the floor lies
  //   behind everything standing on it). On llvmpipe this is cheaper than its multisampling,
  //   whose cost per pixel is the same at any sample count (llvmpipe has only 4×).
  // - frame: the whole frame multisampled, resolved into the output framebuffer.
  // - none: straight into the output framebuffer, which then needs a depth buffer (the headless
  //   frame's has one).
  enum class Antialiasing { robot, frame, none } antialiasing = Antialiasing::robot;
  int samples = 4;  // MSAA samples per pixel for `frame` (clamped to GL_MAX_SAMPLES)
  // the robot's back faces skipped before rasterization (half its triangles; about 2 ms a frame
  // supersampled on llvmpipe); off only to check that nothing visible is culled
  bool cull_back_faces = true;
};

// What the last draw did (for tests and the status line).
struct SceneStats {
  std::size_t triangles =
      0;            // all triangles drawn: robot, floor overlays and lines, grid, sky, fog
  int samples = 1;  // samples per anti-aliased pixel: 4 (robot: 2×2; frame: MSAA), or 1 (none)
  long antialiased_pixels = 0;  // the robot's rectangle, or the whole frame
};

class SceneRenderer {
 public:
  // Compiles the programs and creates the buffers. Needs a current GL 3.3 core context with glad
  // loaded; uses that context for its whole life.
  // @throws std::runtime_error if a program fails to build or GL reports an error.
  explicit SceneRenderer(const SceneRendererOptions& options = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Draws the snapshot over the whole width×height frame at viewport (0, 0, w, h) of the output
  // framebuffer, the one bound for drawing when it is called: 0 in a window, the frame's own
  // headless (replacing what was there). The multisampled target grows to what the frame needs.
  // Same snapshot and size → same pixels. Leaves the output bound for reading and drawing,
  // viewport (0, 0, w, h), no program, vertex array or texture bound, and depth test, blending,
  // culling and scissor off.
  // @throws std::invalid_argument for a non-positive size, a size beyond GL_MAX_RENDERBUFFER_SIZE,
  //   or a non-finite pose or camera; std::runtime_error if a framebuffer is incomplete.
  // With a `region` (the panels' free region), the camera frames that region
  // (camera_matrices); the whole frame is cleared, and drawn (ScenePixels::frame: translucent
  // panels show it) or only inside the region (ScenePixels::region: opaque panels cover the rest,
  // which keeps the floor's colour; on llvmpipe the region is what the frame costs).
  // `surround`, with ScenePixels::region: the colour the frame outside the region is cleared to
  // instead of the floor's (the opaque panels' own, so that they need no clear of their own: on
  // llvmpipe clearing the whole frame is a fill per tile, while a clear of part of it shades
  // every pixel like a draw, so the smaller of the two parts should be the partial one).
  enum class ScenePixels { frame, region };
  void draw(const Snapshot& snapshot, int width, int height, const ViewRegion& region = {},
            ScenePixels pixels = ScenePixels::frame,
            const std::optional<std::array<float, 3>>& surround = std::nullopt);

  // Text for the view, drawn into `draw_list` (ImGui's background list, inside an ImGui frame):
  // a legend (the region's bottom left) with the trails' colours and the ellipses' and force
  // arrows' scales, the 1 m grid lines' values where they meet the region's edges, and module
  // numbers beside their rings, all inside the region draw() was given. No GL; only ImGui.
  static void draw_labels(ImDrawList* draw_list, const Snapshot& snapshot, int width, int height,
                          const ViewRegion& region = {});

  const SceneStats& stats() const { return stats_; }

 private:
  struct Gl;  // the GL objects, kept out of this header with the GL types
  std::unique_ptr<Gl> gl_;
  SceneStats stats_;
};

}  // namespace omnicaster
