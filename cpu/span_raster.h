// The fill's inner loop four pixels at a time (SSE2, the x86-64 baseline): edge tests on four
// int32 lanes, then the weights' three divisions and the depth interpolation as four-lane float
// operations, handed on as a FragmentQuad (quad_shading.h shades one in four lanes too). Each lane's operations are the scalar ones (an exact int32 -> float conversion,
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

constexpr int SPAN_BLOCK = 8;  // pixels a side of the blocks tested at their corners

// Every edge value over the box's rows [y0, y1] lies in [lo, hi]. Edge functions are linear, so
// their extremes are at the box's corners: the value at the first pixel plus the steps across
// and up where they are negative (for the low end) or positive (for the high end).
inline bool box_values_within(const TriangleSetup& t, int y0, int y1, int64_t lo, int64_t hi) {
  const i64vec2 first(t.pixel_centre(t.min_x), t.pixel_centre(y0));
  for (int i = 0; i < 3; ++i) {
    const int64_t e = edge_function(t.edge_start(i), t.edge_end(i), first);
    const int64_t across = t.step_x(i) * (t.max_x - t.min_x), up = t.step_y(i) * (y1 - y0);
    if (e + std::min<int64_t>(across, 0) + std::min<int64_t>(up, 0) < lo) return false;
    if (e + std::max<int64_t>(across, 0) + std::max<int64_t>(up, 0) > hi) return false;
  }
  return true;
}

// ... in int32; then float(int32) equals float(int64) exactly.
inline bool box_fits_i32(const TriangleSetup& t, int y0, int y1) {
  return box_values_within(t, y0, y1, std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max());
}

// ... as exact doubles, with room for the four lanes' steps beyond the box (every integer of
// magnitude up to 2^53 is a double).
inline bool box_fits_f64(const TriangleSetup& t, int y0, int y1) {
  constexpr int64_t limit = int64_t(1) << 52;
  return box_values_within(t, y0, y1, -limit, limit);
}

// Four horizontally adjacent pixels from (x, y): lane k is pixel (x + k, y) and is covered
// where bit k of `mask` is set; its weights and depth are the scalar path's.
struct FragmentQuad {
  alignas(16) float w0[4], w1[4], w2[4], z[4];
  glm::vec3 weights(int k) const { return {w0[k], w1[k], w2[k]}; }
};

// Calls quad(x, y, mask, q) for the covered pixels of rows [y_first, y_last], each pixel in
// exactly one call (the pixels of rasterize_rows, in blocks: strips of SPAN_BLOCK rows bottom
// first, blocks left to right, rows within a block bottom first), with w = barycentric(e0, e1,
// e2, area2) and z = interpolate(z0, z1, z2, w). Edge values in int32 lanes where they fit,
// else in double lanes where they are exact; beyond 2^52, or without SSE2, it falls back to
// rasterize_rows's int64 edges, its runs of covered pixels cut into quads.
template <class Quad>
void rasterize_quads(const TriangleSetup& t, int y_first, int y_last, float z0, float z1, float z2, Quad&& quad) {
  const int min_y = std::max(t.min_y, y_first), max_y = std::min(t.max_y, y_last);
  if (t.offscreen() || min_y > max_y) return;
  FragmentQuad q{};  // lanes never written stay 0, not a denormal or NaN that slows every lane
  auto scalar = [&] {  // int64 edges; runs of up to four covered pixels of a row make a quad
    int qx = 0, qy = 0, count = 0;
    auto flush = [&] {
      if (count) quad(qx, qy, (1 << count) - 1, q);
      count = 0;
    };
    rasterize_rows(t, min_y, max_y, [&](int x, int y, int64_t e0, int64_t e1, int64_t e2) {
      if (count == 4 || (count && (y != qy || x != qx + count))) flush();
      if (!count) qx = x, qy = y;
      const glm::vec3 w = barycentric(e0, e1, e2, t.area2);
      q.w0[count] = w.x, q.w1[count] = w.y, q.w2[count] = w.z, q.z[count] = interpolate(z0, z1, z2, w);
      ++count;
    });
    flush();
  };
#if defined(__SSE2__)
  const bool narrow = box_fits_i32(t, min_y, max_y);
  if (!narrow && !box_fits_f64(t, min_y, max_y)) return scalar();
  const i64vec2 first(t.pixel_centre(t.min_x), t.pixel_centre(min_y));
  int64_t row[3], step_x[3], step_y[3];
  for (int i = 0; i < 3; ++i) {
    row[i] = edge_function(t.edge_start(i), t.edge_end(i), first);
    step_x[i] = t.step_x(i), step_y[i] = t.step_y(i);
  }
  const __m128 area = _mm_set1_ps(float(t.area2));
  const __m128 vz0 = _mm_set1_ps(z0), vz1 = _mm_set1_ps(z1), vz2 = _mm_set1_ps(z2);
  const __m128i lanes = _mm_setr_epi32(0, 1, 2, 3);
  // The weights and depth of the lanes of `mask` from their edge values as floats.
  auto emit = [&](int x, int y, int mask, __m128 f0, __m128 f1, __m128 f2) {
    const __m128 a0 = _mm_div_ps(f0, area), a1 = _mm_div_ps(f1, area), a2 = _mm_div_ps(f2, area);
    // interpolate(): (z0 * w.x + z1 * w.y) + z2 * w.z
    const __m128 vz = _mm_add_ps(_mm_add_ps(_mm_mul_ps(vz0, a0), _mm_mul_ps(vz1, a1)), _mm_mul_ps(vz2, a2));
    _mm_store_ps(q.w0, a0), _mm_store_ps(q.w1, a1), _mm_store_ps(q.w2, a2), _mm_store_ps(q.z, vz);
    quad(x, y, mask, q);
  };
  // Four pixels from (x, y) on, with edge values e there, of which the first `count` are in the
  // block; `test`: false in a block every pixel of which is inside all three edges.
  //  - narrow (every value fits int32): int32 lanes; lane k's offset k * step_x is wrapped to 32
  //    bits, so a lane inside the box holds its true value and lanes past its end are masked out;
  //  - wide: the values as doubles, exact below 2^53 (box_fits_f64), so the test is exact and
  //    float(double(e)) is float(e), one rounding of an exact value.
  __m128i lane_step[3], bias_minus_1[3];
  __m128d lane_lo[3], lane_hi[3], bias_f64[3];
  for (int i = 0; i < 3; ++i) {
    auto wrap = [](int64_t v) { return std::int32_t(std::uint32_t(std::uint64_t(v))); };
    lane_step[i] = _mm_setr_epi32(0, wrap(step_x[i]), wrap(2 * step_x[i]), wrap(3 * step_x[i]));
    bias_minus_1[i] = _mm_set1_epi32(narrow ? std::int32_t(t.bias[i] - 1) : 0);  // e >= bias <=> e > bias - 1
    lane_lo[i] = _mm_setr_pd(0.0, double(step_x[i])), lane_hi[i] = _mm_setr_pd(double(2 * step_x[i]), double(3 * step_x[i]));
    bias_f64[i] = _mm_set1_pd(double(t.bias[i]));
  }
  auto group = [&](int x, int y, const int64_t* e, int count, bool test) {
    int mask = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmplt_epi32(lanes, _mm_set1_epi32(count))));
    __m128 f[3];
    if (narrow) {
      for (int i = 0; i < 3; ++i) {
        const __m128i ev = _mm_add_epi32(_mm_set1_epi32(std::int32_t(e[i])), lane_step[i]);
        if (test) mask &= _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(ev, bias_minus_1[i])));
        f[i] = _mm_cvtepi32_ps(ev);
      }
    } else {
      for (int i = 0; i < 3; ++i) {
        const __m128d base = _mm_set1_pd(double(e[i]));
        const __m128d lo = _mm_add_pd(base, lane_lo[i]), hi = _mm_add_pd(base, lane_hi[i]);
        if (test)
          mask &= _mm_movemask_pd(_mm_cmpge_pd(lo, bias_f64[i])) | _mm_movemask_pd(_mm_cmpge_pd(hi, bias_f64[i])) << 2;
        f[i] = _mm_movelh_ps(_mm_cvtpd_ps(lo), _mm_cvtpd_ps(hi));
      }
    }
    if (mask) emit(x, y, mask, f[0], f[1], f[2]);
  };
  // The box in blocks of SPAN_BLOCK x SPAN_BLOCK pixels. An edge function is linear, so over a
  // block its extremes are at the block's corners: a block outside one edge at all four corners
  // is skipped, and one inside all three at all four corners is filled without a per-pixel test.
  for (int by = min_y; by <= max_y; by += SPAN_BLOCK) {
    const int rows = std::min(SPAN_BLOCK, max_y - by + 1);
    int64_t block[3] = {row[0], row[1], row[2]};  // edge values at the block's first pixel
    for (int bx = t.min_x; bx <= t.max_x; bx += SPAN_BLOCK) {
      const int columns = std::min(SPAN_BLOCK, t.max_x - bx + 1);
      bool outside = false, test = false;
      for (int i = 0; i < 3; ++i) {
        const int64_t across = step_x[i] * (columns - 1), up = step_y[i] * (rows - 1);
        const int64_t lo = block[i] + std::min<int64_t>(across, 0) + std::min<int64_t>(up, 0);
        const int64_t hi = block[i] + std::max<int64_t>(across, 0) + std::max<int64_t>(up, 0);
        outside |= hi < t.bias[i];
        test |= lo < t.bias[i];
      }
      if (!outside) {
        int64_t line[3] = {block[0], block[1], block[2]};
        for (int y = by; y < by + rows; ++y) {
          int64_t e[3] = {line[0], line[1], line[2]};
          for (int x = bx; x < bx + columns; x += 4) {
            group(x, y, e, bx + columns - x, test);
            for (int i = 0; i < 3; ++i) e[i] += 4 * step_x[i];
          }
          for (int i = 0; i < 3; ++i) line[i] += step_y[i];
        }
      }
      for (int i = 0; i < 3; ++i) block[i] += SPAN_BLOCK * step_x[i];
    }
    for (int i = 0; i < 3; ++i) row[i] += SPAN_BLOCK * step_y[i];
  }
#else
  scalar();
#endif
}

// Calls fragment(x, y, w, z) once for every covered pixel, as rasterize_quads finds them.
template <class Fragment>
void rasterize_rows_weights(const TriangleSetup& t, int y_first, int y_last, float z0, float z1, float z2,
                            Fragment&& fragment) {
  rasterize_quads(t, y_first, y_last, z0, z1, z2, [&](int x, int y, int mask, const FragmentQuad& q) {
    for (int k = 0; mask; ++k, mask >>= 1)
      if (mask & 1) fragment(x + k, y, q.weights(k), q.z[k]);
  });
}

}  // namespace ro
