// Colour, depth and triangle-id buffers, pixel (x, y) at index y*width + x with y = 0 the
// bottom row (the window frame is y up).
#pragma once
#include <cstdint>
#include <vector>

#include "raster_shared.h"

namespace ro {

struct Framebuffer {
  int width = 0, height = 0;
  std::vector<std::uint32_t> colour;  // RGBA8, R in the low byte
  std::vector<float> depth;           // window z, cleared to 1.0 (the far plane)
  std::vector<std::uint32_t> id;      // global triangle index of the winner, or ID_NONE
  // Linear index T*width + S of the texel the winner sampled, or ID_NONE where no texture was
  // sampled; lets compare tell a texel-boundary flip from a shading difference.
  std::vector<std::uint32_t> texel;

  Framebuffer() = default;
  Framebuffer(int w, int h) { resize(w, h); }

  void resize(int w, int h) {
    width = w, height = h;
    const size_t n = size_t(w) * size_t(h);
    colour.resize(n), depth.resize(n), id.resize(n), texel.resize(n);
  }

  void clear(std::uint32_t background) {
    std::fill(colour.begin(), colour.end(), background);
    std::fill(depth.begin(), depth.end(), 1.0f);
    std::fill(id.begin(), id.end(), ID_NONE);
    std::fill(texel.begin(), texel.end(), ID_NONE);
  }

  size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
};

}  // namespace ro
