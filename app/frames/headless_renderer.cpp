#include "app/frames/headless_renderer.hpp"

#include <imgui.h>

#include <optional>
#include <stdexcept>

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
  LayerCache layers;     // after ui: it renders through ImGui's backend
  bool pending = false;  // a pipelined frame drawn and not read back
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

ViewRegion HeadlessRenderer::lay_out(const Snapshot& snapshot, float dt) {
  const int w = width(), h = height();
  // the panels and the view's labels in one ImGui frame; the view is framed in the region the
  // panels leave free
  parts_->ui.begin_frame(w, h, dt);
  const PanelRect free = panel_layout(snapshot.panels, static_cast<int>(snapshot.wheels.size()), w,
                                      h, ImGui::GetFontSize())
                             .scene;
  const ViewRegion region{free.x, free.y, free.w, free.h};
  // the labels kept inside the view, as the panels' clears would keep them when the frame is not
  // cleared to the panels' colour first
  ImDrawList* labels = ImGui::GetBackgroundDrawList();
  labels->PushClipRect({free.x, free.y}, {free.x + free.w, free.y + free.h}, true);
  SceneRenderer::draw_labels(labels, snapshot, w, h, region);
  labels->PopClipRect();
  draw_panels(snapshot, parts_->panels, w, h, &parts_->layers);
  parts_->ui.end_layout();
  return region;
}

void HeadlessRenderer::draw(const Snapshot& snapshot, const ViewRegion& region) {
  // headless, the panels are opaque: the view is drawn where they leave it free, then the
  // labels and the panels over it. The panels and the view tile the frame (a test in
  // tests/test_layout.cpp holds it for every choice of panels), and the part not cleared with
  // the whole frame costs a draw: the larger part is cleared with the frame.
  PanelState::BackgroundFill& fill = parts_->panels.background_fill;
  double panels_area = 0.0;
  for (const PanelRect& r : fill.rectangles) panels_area += static_cast<double>(r.w) * r.h;
  const double view_area = region.w * region.h;
  fill.done = !region.empty() && panels_area > view_area;
  parts_->scene.draw(snapshot, width(), height(), region, SceneRenderer::ScenePixels::region,
                     fill.done ? std::optional(fill.colour) : std::nullopt);
  // llvmpipe rasterises the view while this thread hands it the panels
  parts_->context.start_drawing();
  parts_->ui.draw();
}

std::vector<unsigned char> HeadlessRenderer::render(const Snapshot& snapshot, float dt) {
  if (parts_->pending) {
    throw std::logic_error("HeadlessRenderer::render with a pipelined frame due");
  }
  draw(snapshot, lay_out(snapshot, dt));
  return parts_->context.read_rgb();
}

bool HeadlessRenderer::render_pipelined(const Snapshot& snapshot, float dt,
                                        std::vector<unsigned char>& previous) {
  // two frames in turn: this one is drawn into the other framebuffer while llvmpipe may still
  // be drawing the last, which is read (waiting for its own commands only) once this one is
  // queued behind it, so llvmpipe's threads need not wait for this thread between frames
  const ViewRegion region = lay_out(snapshot, dt);
  parts_->context.switch_frame();
  draw(snapshot, region);
  parts_->context.end_frame();
  const bool read = parts_->pending;
  if (read) parts_->context.read_rgba(previous, /*previous=*/true);
  parts_->pending = true;
  return read;
}

bool HeadlessRenderer::finish_pipeline(std::vector<unsigned char>& last) {
  if (!parts_->pending) return false;
  parts_->pending = false;
  parts_->context.read_rgba(last);
  return true;
}

std::vector<unsigned char> HeadlessRenderer::render_figure(FigureKind kind,
                                                           const Snapshot& snapshot) {
  if (parts_->pending) {
    throw std::logic_error("HeadlessRenderer::render_figure with a pipelined frame due");
  }
  const int w = width(), h = height();
  if (!parts_->figure_ui) parts_->figure_ui.emplace(kDejaVuSansPath, figure_font_size(w, h));
  parts_->figure_ui->begin_frame(w, h, 1.0f / 30.0f);
  draw_figure(kind, snapshot, w, h);
  parts_->figure_ui->end_frame();
  return parts_->context.read_rgb();
}

}  // namespace omnicaster
