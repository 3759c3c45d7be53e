// Plot layers that stay the same from frame to frame (a design map, a polar plot's grid and
// curves), kept as pictures: drawn once into an ImDrawList of their own, rendered through ImGui's
// OpenGL backend into a texture, then shown each frame as one image until what they show changes.
// On llvmpipe a design map is about 5000 triangles a frame; its picture is two.
//
// The picture holds premultiplied colour (the layer drawn over transparent black with ImGui's
// blending), composited with ONE, ONE_MINUS_SRC_ALPHA: the frame then matches the layer drawn
// straight into it to within 8-bit rounding.
#pragma once

#include <imgui.h>

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "ui/gl_objects.hpp"

namespace omnicaster {

class LayerCache {
 public:
  // The layer as drawn into `list`, at the screen coordinates of the frame.
  using Layer = std::function<void(ImDrawList* list)>;

  // Needs a current GL 3.3 context with glad loaded and ImGui's OpenGL3 backend initialised (an
  // ImguiFrame), for its whole life.
  LayerCache() = default;
  LayerCache(const LayerCache&) = delete;
  LayerCache& operator=(const LayerCache&) = delete;

  // Inside an ImGui frame: adds to `list` the picture of `layer` over the pixels [min, max) —
  // the one kept under `name` if it was drawn from the same `source` and `key` over the same box,
  // else `layer` is drawn anew into the picture first. `source` is what the layer shows (kept
  // alive with its picture, so one pointer is one set of data); `key` is everything else it
  // depends on (choices, labels), hashed by the caller. Restores the framebuffer binding.
  // @throws std::invalid_argument for an empty box; std::runtime_error if GL cannot make the
  //   picture's framebuffer.
  void draw(ImDrawList* list, const std::string& name, ImVec2 min, ImVec2 max,
            std::shared_ptr<const void> source, std::size_t key, const Layer& layer);

  // How many pictures have been drawn (misses), for tests and the status line.
  long pictures_drawn() const { return pictures_drawn_; }

 private:
  struct Picture {
    GlName texture{GlName::Kind::texture};
    GlName framebuffer{GlName::Kind::framebuffer};
    bool valid = false;     // drawn from min, max, source and key
    int texture_width = 0;  // of the texture's storage
    int texture_height = 0;
    ImVec2 min{0, 0};
    ImVec2 max{0, 0};
    std::shared_ptr<const void> source;
    std::size_t key = 0;
  };
  // `layer` into the picture's texture, width×height pixels from `lo` (the box in whole pixels)
  void render(Picture& picture, ImVec2 lo, int width, int height, const Layer& layer);

  std::map<std::string, Picture> pictures_;
  long pictures_drawn_ = 0;
};

// Combines `value`'s hash into `seed` (for LayerCache keys).
template <typename T>
void hash_combine(std::size_t& seed, const T& value) {
  seed ^= std::hash<T>{}(value) + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2);
}

}  // namespace omnicaster
