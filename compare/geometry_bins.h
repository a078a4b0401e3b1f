// The frame's triangles (or outline segments) by screen tile, so a judged pixel looks only at
// the few that can reach it. Built once per case, only when the case has differing pixels.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ro {

class GeometryBins {
 public:
  GeometryBins(int width, int height, int tile) : tile_(tile), cols_((width + tile - 1) / tile), rows_((height + tile - 1) / tile) {
    bins_.resize(std::size_t(cols_) * std::size_t(rows_));
  }
  // Item `index` reaches the pixels whose centres lie in [x0, x1] x [y0, y1] (pixels, unclamped).
  void add(std::uint32_t index, double x0, double y0, double x1, double y1) {
    if (!(x1 >= 0.0 && y1 >= 0.0 && x0 <= double(cols_ * tile_) && y0 <= double(rows_ * tile_))) return;  // off screen, or NaN
    const int c0 = clamp_tile(x0, cols_), c1 = clamp_tile(x1, cols_), r0 = clamp_tile(y0, rows_), r1 = clamp_tile(y1, rows_);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) bins_[std::size_t(r) * std::size_t(cols_) + std::size_t(c)].push_back(index);
  }
  const std::vector<std::uint32_t>& at(int x, int y) const {
    return bins_[std::size_t(y / tile_) * std::size_t(cols_) + std::size_t(x / tile_)];
  }

 private:
  int clamp_tile(double v, int count) const { return int(std::clamp(std::floor(v / tile_), 0.0, double(count - 1))); }
  int tile_, cols_, rows_;
  std::vector<std::vector<std::uint32_t>> bins_;
};

}  // namespace ro
