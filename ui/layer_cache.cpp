#include "ui/layer_cache.hpp"

#include <glad/gl.h>

#include <backends/imgui_impl_opengl3.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace omnicaster {

namespace {

// a draw-list callback: what follows blends premultiplied colour
void premultiplied_blending(const ImDrawList*, const ImDrawCmd*) {
  glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

bool same(ImVec2 a, ImVec2 b) {
  return a.x == b.x && a.y == b.y;
}

}  // namespace

void LayerCache::draw(ImDrawList* list, const std::string& name, ImVec2 min, ImVec2 max,
                      std::shared_ptr<const void> source, std::size_t key, const Layer& layer) {
  // whole pixels, so the picture's texels are the frame's pixels
  const ImVec2 lo{std::floor(min.x), std::floor(min.y)};
  const ImVec2 hi{std::ceil(max.x), std::ceil(max.y)};
  if (!(hi.x > lo.x && hi.y > lo.y)) {
    throw std::invalid_argument("LayerCache: empty box for the layer '" + name + "'");
  }
  Picture& picture = pictures_[name];
  if (!(picture.source == source && picture.key == key && same(picture.min, min) &&
        same(picture.max, max) && picture.valid)) {
    picture.min = min;
    picture.max = max;
    picture.source = std::move(source);
    picture.key = key;
    picture.valid = false;  // until rendered
    render(picture, lo, static_cast<int>(hi.x - lo.x), static_cast<int>(hi.y - lo.y), layer);
    picture.valid = true;
    ++pictures_drawn_;
  }
  const auto texture = static_cast<std::intptr_t>(picture.texture.get());
  list->AddCallback(premultiplied_blending, nullptr);
  // GL's rows run bottom-up: the texture's top row is v = 1
  list->AddImage(reinterpret_cast<ImTextureID>(texture), lo, hi, {0, 1}, {1, 0});
  list->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

void LayerCache::render(Picture& picture, ImVec2 lo, int width, int height, const Layer& layer) {
  // the layer in a draw list of its own, clipped to its box
  ImDrawList layer_list(ImGui::GetDrawListSharedData());
  layer_list._ResetForNewFrame();
  layer_list.PushTextureID(ImGui::GetIO().Fonts->TexID);
  layer_list.PushClipRect(picture.min, picture.max);
  layer(&layer_list);
  layer_list.PopClipRect();
  layer_list.PopTextureID();

  // the texture, at this size (a window dragged about keeps its size: no new storage)
  GLint previous_framebuffer = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_framebuffer);
  if (picture.texture_width != width || picture.texture_height != height) {
    glBindTexture(GL_TEXTURE_2D, picture.texture.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    picture.texture_width = width;
    picture.texture_height = height;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, picture.framebuffer.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, picture.texture.get(),
                         0);
  if (const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
      status != GL_FRAMEBUFFER_COMPLETE) {
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_framebuffer));
    throw std::runtime_error("LayerCache: the picture's framebuffer is incomplete (status " +
                             std::to_string(status) + ")");
  }

  // transparent black, then the list with ImGui's own blending: premultiplied colour
  const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (scissor) glEnable(GL_SCISSOR_TEST);
  ImDrawList* lists[] = {&layer_list};
  ImDrawData data;
  data.Valid = true;
  data.CmdLists = lists;
  data.CmdListsCount = 1;
  data.TotalVtxCount = layer_list.VtxBuffer.Size;
  data.TotalIdxCount = layer_list.IdxBuffer.Size;
  data.DisplayPos = lo;
  data.DisplaySize = {static_cast<float>(width), static_cast<float>(height)};
  data.FramebufferScale = {1.0f, 1.0f};
  ImGui_ImplOpenGL3_RenderDrawData(&data);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_framebuffer));
}

}  // namespace omnicaster
