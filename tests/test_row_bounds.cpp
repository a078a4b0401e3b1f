// The gpu raster's closed-form row runs (raster_shared.h's first_inside and last_inside) against
// exact integer division, over the ranges the small-edge proof allows (docs/numerics.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "gpu_shared.h"

namespace ro {
namespace {

// The largest step the small-edge bound allows at any subpixel bits (gpu_shared.h's
// small_edge_extent(N) units a pixel's step of 2^N), below 2^23.
constexpr int max_step() {
  int m = 0;
  for (int bits = 1; bits <= 16; ++bits) m = std::max(m, gpu::small_edge_extent(bits) << bits);
  return m;
}
constexpr int MAX_STEP = max_step();
static_assert(MAX_STEP < (1 << 23) && MAX_STEP > 32256 * 256);
constexpr std::int64_t MAX_NEED = (std::int64_t(1) << 31) - 1;

// The least n with n step >= need (step > 0) and the largest (step < 0), exactly.
std::int64_t exact_first(std::int64_t need, std::int64_t step) {
  const std::int64_t q = need / step;  // toward zero
  return q * step >= need ? (q - 1) * step >= need ? q - 1 : q : q + 1;
}
std::int64_t exact_last(std::int64_t need, std::int64_t step) {
  const std::int64_t q = need / step;
  return q * step >= need ? (q + 1) * step >= need ? q + 1 : q : q - 1;
}

// first_inside's contract for a row of w + 1 pixels: the exact bound where it is in [0, w + 1],
// at most 0 below, more than w above.
void expect_first(int need, int step, float inv, int w) {
  const std::int64_t exact = exact_first(need, step);
  const int n = first_inside(need, step, inv, w);
  if (exact >= 0 && exact <= w + 1) EXPECT_EQ(n, exact) << "need " << need << " step " << step << " w " << w;
  else if (exact < 0) EXPECT_LE(n, 0) << "need " << need << " step " << step << " w " << w;
  else EXPECT_GT(n, w) << "need " << need << " step " << step << " w " << w;
}
void expect_last(int need, int step, float inv, int w) {
  const std::int64_t exact = exact_last(need, step);
  const int n = last_inside(need, step, inv, w);
  if (exact >= -1 && exact <= w) EXPECT_EQ(n, exact) << "need " << need << " step " << step << " w " << w;
  else if (exact < -1) EXPECT_LT(n, 0) << "need " << need << " step " << step << " w " << w;
  else EXPECT_GE(n, w) << "need " << need << " step " << step << " w " << w;
}

// inv as the host computes it and a few ulps either side (a device's 1/x may be 2.5 ulps off).
void expect_both(int need, int step, int w) {
  const float inv = 1.0f / float(step);
  for (float i : {inv, std::nextafter(inv, 0.0f), std::nextafter(inv, 2.0f * inv),
                  std::nextafter(std::nextafter(std::nextafter(inv, 0.0f), 0.0f), 0.0f)}) {
    if (step > 0) expect_first(need, step, i, w);
    else expect_last(need, step, i, w);
  }
}

TEST(RowBounds, ExactWhereTheBoundIsAWholeStep) {
  // Tricky: need an exact multiple of step (an edge through a pixel centre, value 0 or the bias
  // there), where the float quotient can land either side of the integer, and one either side.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> step_of(1, MAX_STEP);
  for (int trial = 0; trial < 20000; ++trial) {
    const int w = trial % 128;
    const int step = step_of(rng) * (trial % 2 ? 1 : -1);
    for (int k = -3; k <= w + 3; ++k)
      for (int d : {-1, 0, 1}) {
        const std::int64_t need = std::int64_t(k) * step + d;
        if (std::llabs(need) <= MAX_NEED) expect_both(int(need), step, w);
      }
  }
}

TEST(RowBounds, ExactOverRandomValuesAndTheRangeEnds) {
  // Tricky: needs up to 2^31 - 1 (far outside the row: only the side matters) and the largest
  // steps, where float keeps 24 of the need's 31 bits.
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::int64_t> need_of(-MAX_NEED, MAX_NEED);
  std::uniform_int_distribution<int> step_of(1, MAX_STEP);
  for (int trial = 0; trial < 200000; ++trial) {
    const int step = step_of(rng) * (trial % 2 ? 1 : -1);
    expect_both(int(need_of(rng)), step, trial % 128);
  }
  for (int need : {int(MAX_NEED), -int(MAX_NEED), 0, 1, -1})
    for (int step : {1, -1, MAX_STEP, -MAX_STEP, 256, -256})
      for (int w : {0, 1, 31, 127}) expect_both(need, step, w);
}

// Coarser grids allow wider small triangles (2047 pixels at 4 bits) with smaller steps: rows of
// w + 1 pixels up to small_edge_extent(N) / 2^N + 2 with steps up to small_edge_extent(N) 2^N,
// for every N from 1 to 8, whole steps and random needs.
TEST(RowBounds, ExactOnTheWideRowsOfCoarseGrids) {
  std::mt19937 rng(13);
  std::uniform_int_distribution<int> bits_of(1, 8);
  std::uniform_int_distribution<std::int64_t> need_of(-MAX_NEED, MAX_NEED);
  for (int trial = 0; trial < 4000; ++trial) {
    const int bits = bits_of(rng), extent = gpu::small_edge_extent(bits);
    const int widest = (extent >> bits) + 1;  // the box's last pixel less its first
    const int w = std::uniform_int_distribution<int>(std::min(128, widest), widest)(rng);
    const int step = std::uniform_int_distribution<int>(1, extent << bits)(rng) * (trial % 2 ? 1 : -1);
    ASSERT_LT(std::int64_t(w + 3) * std::llabs(step), std::int64_t(1) << 31);  // n step never overflows
    if (trial < 200)
      for (int k = -3; k <= w + 3; ++k)
        for (int d : {-1, 0, 1}) {
          const std::int64_t need = std::int64_t(k) * step + d;
          if (std::llabs(need) <= MAX_NEED) expect_both(int(need), step, w);
        }
    for (int i = 0; i < 50; ++i) expect_both(int(need_of(rng)), step, w);
  }
}

// The small-edge extent at every subpixel bits is the largest E whose edge values (within
// E + 2 pixels of a vertex) fit 31 bits and whose steps stay below 2^23.
TEST(RowBounds, SmallEdgeExtentIsTheLargestSafeOne) {
  for (int bits = 1; bits <= 16; ++bits) {
    const std::int64_t e = gpu::small_edge_extent(bits), two_pixels = std::int64_t(2) << bits;
    auto safe = [&](std::int64_t x) { return 2 * x * (x + two_pixels) < (std::int64_t(1) << 31) && (x << bits) < (1 << 23); };
    EXPECT_TRUE(safe(e)) << bits;
    EXPECT_FALSE(safe(e + 1)) << bits;
  }
  EXPECT_EQ(gpu::small_edge_extent(8) >> 8, 127);  // pixels, the contract's
}

}  // namespace
}  // namespace ro
