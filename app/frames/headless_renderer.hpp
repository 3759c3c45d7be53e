// Headless frames: an OSMesa context, the 3D view and the ImGui panels drawn together, read back
// as top-down RGB (app/README.md, Platform facts). The same drawing code serves the window (app/
// owns the platform).
#pragma once

#include <memory>
#include <vector>

#include "ui/snapshot.hpp"

namespace omnicaster {

enum class FigureKind;  // ui/panels

class HeadlessRenderer {
 public:
  // @throws std::runtime_error when the GL context or the UI font cannot be set up.
  HeadlessRenderer(int width, int height);
  ~HeadlessRenderer();
  HeadlessRenderer(const HeadlessRenderer&) = delete;
  HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

  // The 3D view with the panels on top; `dt` advances ImGui's clock (1/fps: deterministic).
  std::vector<unsigned char> render(const Snapshot& snapshot, float dt);
  // A publication figure alone.
  std::vector<unsigned char> render_figure(FigureKind kind, const Snapshot& snapshot);

  int width() const;
  int height() const;

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

}  // namespace omnicaster
