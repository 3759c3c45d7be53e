// Where two RGB frames of one size differ, for the panel tests: how many pixels changed, and how
// many of those lie outside the rectangles where a change is expected.
#pragma once

#include <initializer_list>
#include <vector>

#include "ui/panels/panels.hpp"

namespace omnicaster::testing {

struct FrameChange {
  long changed = 0;
  long outside = 0;
};

inline FrameChange frame_change(const std::vector<unsigned char>& a,
                                const std::vector<unsigned char>& b, int width, int height,
                                std::initializer_list<PanelRect> expected) {
  FrameChange out;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t k = 3 * (static_cast<std::size_t>(y) * width + x);
      if (a[k] == b[k] && a[k + 1] == b[k + 1] && a[k + 2] == b[k + 2]) continue;
      ++out.changed;
      bool inside = false;
      for (const PanelRect& r : expected)
        inside = inside || (x >= r.x && x < r.x + r.w && y >= r.y && y < r.y + r.h);
      out.outside += inside ? 0 : 1;
    }
  }
  return out;
}

}  // namespace omnicaster::testing
