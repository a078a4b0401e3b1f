// Colour, depth and triangle-id buffers, pixel (x, y) at index y*width + x with y = 0 the
// bottom row (the window frame is y up).
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "raster_shared.h"

namespace ro {

// p[0, n) = value: the first `first` stored one by one, then copied onto the rest, doubling
// (memcpy is a vector loop; at -O2 the plain fill is one store a value).
template <class T>
void fill_by_doubling(T* p, size_t n, T value, size_t first) {
  if (n == 0) return;
  first = std::max<size_t>(1, std::min(first, n));
  std::fill(p, p + first, value);
  for (size_t done = first; done < n; done *= 2) std::memcpy(p + done, p, std::min(done, n - done) * sizeof(T));
}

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

  // Colour always; depth, id and texel only where kept (a frame plan may leave them out, and
  // then they are empty: has_depth() and the others say which are there).
  void resize(int w, int h, bool keep_depth = true, bool keep_ids = true, bool keep_texels = true) {
    width = w, height = h;
    const size_t n = size_t(w) * size_t(h);
    auto fit = [n](auto& v, bool keep) {
      if (!keep) v = {};
      else v.resize(n);
    };
    colour.resize(n);
    fit(depth, keep_depth), fit(id, keep_ids), fit(texel, keep_texels);
  }
  bool has_depth() const { return !depth.empty() || size_t(width) * size_t(height) == 0; }
  bool has_ids() const { return !id.empty() || size_t(width) * size_t(height) == 0; }
  bool has_texels() const { return !texel.empty() || size_t(width) * size_t(height) == 0; }

  void clear(std::uint32_t background) {
    std::fill(colour.begin(), colour.end(), background);
    std::fill(depth.begin(), depth.end(), 1.0f);
    std::fill(id.begin(), id.end(), ID_NONE);
    std::fill(texel.begin(), texel.end(), ID_NONE);
  }

  // Rows [y0, y1] only: each render thread clears the band it then draws. One row is filled and
  // then copied onto the others, doubling (memcpy is a vector loop; the fill was one store a pixel).
  void clear_rows(std::uint32_t background, int y0, int y1) {
    const size_t a = index(0, y0), n = index(0, y1 + 1) - a, row = size_t(width);
    auto fill = [&](auto& v, auto value) {
      if (!v.empty()) fill_by_doubling(v.data() + a, n, value, row);
    };
    fill(colour, background), fill(depth, 1.0f), fill(id, ID_NONE), fill(texel, ID_NONE);
  }

  size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
};

}  // namespace ro
