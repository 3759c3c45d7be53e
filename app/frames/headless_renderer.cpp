#include "app/frames/headless_renderer.hpp"

#include <imgui.h>

#include <optional>

#include "app/platform/osmesa_context.hpp"
#include "ui/imgui_frame.hpp"
#include "ui/panels/figures.hpp"
#include "ui/panels/panels.hpp"
#include "ui/scene/scene_renderer.hpp"

namespace omnicaster {

// The context first: everything after it needs GL.
struct HeadlessRenderer::Parts {
  Parts(int width, int height) : context(width, height) {}
  OsmesaContext context;
  SceneRenderer scene;
  ImguiFrame ui;
  std::optional<ImguiFrame> figure_ui;  // figures read best with a larger font
  PanelState panels;
  LayerCache layers;  // after ui: it renders through ImGui's backend
};

HeadlessRenderer::HeadlessRenderer(int width, int height)
    : parts_(std::make_unique<Parts>(width, height)) {}
HeadlessRenderer::~HeadlessRenderer() = default;

int HeadlessRenderer::width() const {
  return parts_->context.width();
}
int HeadlessRenderer::height() const {
  return parts_->context.height();
}

std::vector<unsigned char> HeadlessRenderer::render(const Snapshot& snapshot, float dt) {
  const int w = width(), h = height();
  // the 3D view framed in the region the panels leave free, then the panels and labels over it
  // in one ImGui frame
  parts_->ui.begin_frame(w, h, dt);
  const PanelRect free = panel_layout(snapshot.panels, static_cast<int>(snapshot.wheels.size()), w,
                                      h, ImGui::GetFontSize())
                             .scene;
  const ViewRegion region{free.x, free.y, free.w, free.h};
  // headless, the panels are opaque: the view is drawn where they leave it free
  parts_->scene.draw(snapshot, w, h, region, SceneRenderer::ScenePixels::region);
  SceneRenderer::draw_labels(ImGui::GetBackgroundDrawList(), snapshot, w, h, region);
  draw_panels(snapshot, parts_->panels, w, h, &parts_->layers);
  parts_->ui.end_frame();
  return parts_->context.read_rgb();
}

std::vector<unsigned char> HeadlessRenderer::render_figure(FigureKind kind,
                                                           const Snapshot& snapshot) {
  const int w = width(), h = height();
  if (!parts_->figure_ui) parts_->figure_ui.emplace(kDejaVuSansPath, figure_font_size(w, h));
  parts_->figure_ui->begin_frame(w, h, 1.0f / 30.0f);
  draw_figure(kind, snapshot, w, h);
  parts_->figure_ui->end_frame();
  return parts_->context.read_rgb();
}

}  // namespace omnicaster
