// Classification of each pixel and the per-class figures.
#include <cmath>
#include <algorithm>
#include <cstdlib>

#include "diff.h"

namespace ro {
namespace {

int channel(std::uint32_t rgba, int c) { return int((rgba >> (8 * c)) & 0xffu); }

// The decisions are taken in the order of their cause: coverage and visibility are integer
// decisions of the rasterizer (any winner difference is one, even where the colours happen to
// agree); only with the same winner can a colour difference be a texel or shading one.
DiffClass classify(const FrameData& a, const FrameData& b, size_t i, bool winners, bool texels, int magnitude) {
  if (winners) {
    const bool covered_a = a.winner[i] >= 0, covered_b = b.winner[i] >= 0;
    if (covered_a != covered_b) return DiffClass::coverage;
    if (a.winner[i] != b.winner[i]) return DiffClass::visibility;
  }
  if (magnitude == 0) return DiffClass::same;
  if (texels && a.texel[i] != b.texel[i]) return DiffClass::texel;
  return magnitude == 1 ? DiffClass::shading_1lsb : DiffClass::shading_more;
}

struct Accumulator {
  DiffStats stats;
  double sum_abs = 0.0, sum_sq = 0.0;
  size_t channels = 0;

  void add(int x, int y, const int d[3]) {
    ++stats.pixels;
    for (int c = 0; c < 3; ++c) {
      if (d[c] > stats.max_abs[c]) stats.max_abs[c] = d[c], stats.max_at[c] = {x, y};
      sum_abs += d[c], sum_sq += double(d[c]) * d[c];
    }
    channels += 3;
  }

  // `over_channels`: how many channel values the mean, RMS and PSNR are taken over.
  DiffStats finish(size_t frame_pixels, size_t over_channels) {
    stats.percent = frame_pixels ? 100.0 * double(stats.pixels) / double(frame_pixels) : 0.0;
    if (over_channels) {
      const double mse = sum_sq / double(over_channels);
      stats.mean_abs = sum_abs / double(over_channels);
      stats.rms = std::sqrt(mse);
      stats.psnr_db = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : INFINITY;
    } else {
      stats.psnr_db = INFINITY;
    }
    return stats;
  }
};

}  // namespace

PairDiff compare_frames(const FrameData& a, const FrameData& b) {
  PairDiff d;
  d.width = a.width, d.height = a.height;
  const size_t n = size_t(a.width) * size_t(a.height);
  // Which optional buffers both frames have, whole (checked once, not per pixel).
  d.has_winners = a.winner.size() == n && b.winner.size() == n;
  const bool has_depth = a.depth.size() == n && b.depth.size() == n;
  const bool has_texels = a.texel.size() == n && b.texel.size() == n;
  d.classes.assign(n, DiffClass::same);
  d.magnitude.assign(n, 0);
  std::array<Accumulator, DIFF_CLASS_COUNT> per_class;
  Accumulator all;
  std::array<int, DIFF_CLASS_COUNT> examples{};
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const size_t i = size_t(y) * size_t(a.width) + size_t(x);
      int delta[3], magnitude = 0;
      for (int c = 0; c < 3; ++c) {
        delta[c] = std::abs(channel(a.colour[i], c) - channel(b.colour[i], c));
        magnitude = std::max(magnitude, delta[c]);
      }
      if (has_depth && a.depth[i] != b.depth[i]) {
        ++d.depth_differing;
        d.depth_max_abs = std::max(d.depth_max_abs, std::fabs(double(a.depth[i]) - double(b.depth[i])));
      }
      const DiffClass cls = classify(a, b, i, d.has_winners, has_texels, magnitude);
      d.classes[i] = cls;
      d.magnitude[i] = std::uint8_t(magnitude);
      per_class[int(cls)].add(x, y, delta);
      if (cls == DiffClass::same) continue;
      all.add(x, y, delta);
      if (examples[int(cls)]++ < EXAMPLES_PER_CLASS) {
        DiffExample e{x, y, cls, {a.colour[i], b.colour[i]}, {1.0f, 1.0f}, {-1, -1}, {-1, -1}};
        if (has_depth) e.depth[0] = a.depth[i], e.depth[1] = b.depth[i];
        if (d.has_winners) e.winner[0] = a.winner[i], e.winner[1] = b.winner[i];
        if (has_texels) e.texel[0] = a.texel[i], e.texel[1] = b.texel[i];
        d.examples.push_back(e);
      }
    }
  for (int c = 0; c < DIFF_CLASS_COUNT; ++c) d.per_class[c] = per_class[c].finish(n, per_class[c].channels);
  // The whole-frame mean, RMS and PSNR are over every pixel, equal ones included.
  d.all = all.finish(n, 3 * n);
  return d;
}

}  // namespace ro
