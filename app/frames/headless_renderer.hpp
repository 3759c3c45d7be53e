// Headless frames: an OSMesa context, the 3D view and the ImGui panels drawn together, read back
// as top-down RGB (app/README.md, Platform facts). The same drawing code serves the window (app/
// owns the platform).
#pragma once

#include <memory>
#include <vector>

#include "ui/snapshot.hpp"

namespace omnicaster {

enum class FigureKind;  // ui/panels
struct ViewRegion;      // ui/scene/camera.hpp

class HeadlessRenderer {
 public:
  // @throws std::runtime_error when the GL context or the UI font cannot be set up.
  HeadlessRenderer(int width, int height);
  ~HeadlessRenderer();
  HeadlessRenderer(const HeadlessRenderer&) = delete;
  HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

  // The 3D view with the panels on top; `dt` advances ImGui's clock (1/fps: deterministic).
  // @throws std::logic_error while a pipelined frame is pending (call finish_pipeline first).
  std::vector<unsigned char> render(const Snapshot& snapshot, float dt);

  // The same frames, pipelined: lays `snapshot`'s frame out (the panels' ImGui frame: no GL),
  // draws it into the other of two framebuffers and starts llvmpipe on it without waiting, then
  // reads the frame begun by the previous call into `previous` (true; false on the first call).
  // The caller's next physics and this call's next layout and drawing run while llvmpipe's
  // threads rasterise. The frames are render()'s byte for byte, as RGBA (alpha 255, the layout
  // read back fastest), one call late; finish_pipeline() reads the last one. `previous` may be a
  // recycled buffer (its storage is reused).
  bool render_pipelined(const Snapshot& snapshot, float dt, std::vector<unsigned char>& previous);
  bool finish_pipeline(std::vector<unsigned char>& last);
  // A publication figure alone.
  std::vector<unsigned char> render_figure(FigureKind kind, const Snapshot& snapshot);

  int width() const;
  int height() const;

 private:
  // the panels' ImGui frame and the view's labels, laid out (no GL); returns the view's region
  ViewRegion lay_out(const Snapshot& snapshot, float dt);
  void draw(const Snapshot& snapshot, const ViewRegion& region);
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

}  // namespace omnicaster
