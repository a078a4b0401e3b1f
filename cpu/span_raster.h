// The fill's inner loop four pixels at a time (SSE2, the x86-64 baseline): edge tests on four
// int32 lanes, then the weights' three divisions and the depth interpolation as four-lane float
// operations. Each lane's operations are the scalar ones (an exact int32 -> float conversion,
// IEEE division, multiply and add in the same order, no fused multiply-add), so every weight and
// depth is the scalar path's bit for bit; tests: every agreement test, test_numeric_variants
// (the generic fixed-point path at N = 8) and the strict cpu-gpu compares.
#pragma once
#include <cstdint>
#include <limits>

#include "rasterizer.h"
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace ro {

// Every edge value over the box's rows [y0, y1] fits in int32 (edge functions are linear, so
// their extremes are at the box's corners); then float(int32) equals float(int64) exactly.
inline bool box_fits_i32(const TriangleSetup& t, int y0, int y1) {
  constexpr int64_t lo = std::numeric_limits<std::int32_t>::min(), hi = std::numeric_limits<std::int32_t>::max();
  for (int i = 0; i < 3; ++i)
    for (int x : {t.min_x, t.max_x})
      for (int y : {y0, y1}) {
        const int64_t e = edge_at(t, i, x, y);
        if (e < lo || e > hi) return false;
      }
  return true;
}

// Calls fragment(x, y, w, z) for every covered pixel of rows [y_first, y_last] in the same order
// as rasterize_rows, with w = barycentric(e0, e1, e2, area2) and z = interpolate(z0, z1, z2, w).
// Falls back to rasterize_rows where an edge value could leave int32 or without SSE2.
template <class Fragment>
void rasterize_rows_weights(const TriangleSetup& t, int y_first, int y_last, float z0, float z1, float z2,
                            Fragment&& fragment) {
  const int min_y = std::max(t.min_y, y_first), max_y = std::min(t.max_y, y_last);
  if (t.offscreen() || min_y > max_y) return;
  auto scalar = [&] {
    rasterize_rows(t, min_y, max_y, [&](int x, int y, int64_t e0, int64_t e1, int64_t e2) {
      const glm::vec3 w = barycentric(e0, e1, e2, t.area2);
      fragment(x, y, w, interpolate(z0, z1, z2, w));
    });
  };
#if defined(__SSE2__)
  if (!box_fits_i32(t, min_y, max_y)) return scalar();
  const i64vec2 first(pixel_centre(t.min_x), pixel_centre(min_y));
  int64_t row[3], step_x[3], step_y[3];
  __m128i lane_step[3], bias_minus_1[3];
  for (int i = 0; i < 3; ++i) {
    const i64vec2 a = t.edge_start(i), b = t.edge_end(i);
    row[i] = edge_function(a, b, first);
    step_x[i] = edge_step_x(a, b), step_y[i] = edge_step_y(a, b);
    // Lane k's offset k * step_x, wrapped to 32 bits: a lane inside the box then holds its true
    // value (it fits), and lanes past the box's right end are masked out.
    auto wrap = [](int64_t v) { return std::int32_t(std::uint32_t(std::uint64_t(v))); };
    lane_step[i] = _mm_setr_epi32(0, wrap(step_x[i]), wrap(2 * step_x[i]), wrap(3 * step_x[i]));
    bias_minus_1[i] = _mm_set1_epi32(std::int32_t(t.bias[i] - 1));  // e >= bias <=> e > bias - 1
  }
  const __m128 area = _mm_set1_ps(float(t.area2));
  const __m128 vz0 = _mm_set1_ps(z0), vz1 = _mm_set1_ps(z1), vz2 = _mm_set1_ps(z2);
  const __m128i lanes = _mm_setr_epi32(0, 1, 2, 3);
  alignas(16) float w0[4], w1[4], w2[4], z[4];
  for (int y = min_y; y <= max_y; ++y) {
    int64_t e[3] = {row[0], row[1], row[2]};
    for (int x = t.min_x; x <= t.max_x; x += 4) {
      __m128i ev[3], inside = _mm_cmplt_epi32(lanes, _mm_set1_epi32(t.max_x - x + 1));
      for (int i = 0; i < 3; ++i) {
        ev[i] = _mm_add_epi32(_mm_set1_epi32(std::int32_t(e[i])), lane_step[i]);
        inside = _mm_and_si128(inside, _mm_cmpgt_epi32(ev[i], bias_minus_1[i]));
        e[i] += 4 * step_x[i];
      }
      int mask = _mm_movemask_ps(_mm_castsi128_ps(inside));
      if (!mask) continue;
      const __m128 a0 = _mm_div_ps(_mm_cvtepi32_ps(ev[0]), area), a1 = _mm_div_ps(_mm_cvtepi32_ps(ev[1]), area);
      const __m128 a2 = _mm_div_ps(_mm_cvtepi32_ps(ev[2]), area);
      // interpolate(): (z0 * w.x + z1 * w.y) + z2 * w.z
      const __m128 vz = _mm_add_ps(_mm_add_ps(_mm_mul_ps(vz0, a0), _mm_mul_ps(vz1, a1)), _mm_mul_ps(vz2, a2));
      _mm_store_ps(w0, a0), _mm_store_ps(w1, a1), _mm_store_ps(w2, a2), _mm_store_ps(z, vz);
      for (int k = 0; mask; ++k, mask >>= 1)
        if (mask & 1) fragment(x + k, y, glm::vec3(w0[k], w1[k], w2[k]), z[k]);
    }
    for (int i = 0; i < 3; ++i) row[i] += step_y[i];
  }
#else
  scalar();
#endif
}

}  // namespace ro
