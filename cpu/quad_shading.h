// Fragment shading of a FragmentQuad (span_raster.h) in four float lanes (SSE2). Each lane's
// operations are shade()'s (shading.h) in the same order: interpolate's (a0 * w0 + a1 * w1) +
// a2 * w2, modulate's products, texel_index's clamp, product and truncation, texel_channel's
// division, and quantize_channel's clamp, * 255, + 0.5 and truncation. So each packed colour
// and texel index is pack_rgb(shade())'s bit for bit (test_shading: QuadShadingEqualsScalar).
// Only the texel fetch itself is per lane.
#pragma once
#include <cstdint>

#include "shading.h"
#include "span_raster.h"

namespace ro {

#if defined(__SSE2__)
namespace quad_detail {

// quantize_channel on four lanes: clamp to [0, 1], * 255 + 0.5, truncate.
inline __m128i quantize(__m128 c) {
  const __m128 clamped = _mm_min_ps(_mm_max_ps(c, _mm_setzero_ps()), _mm_set1_ps(1.0f));
  return _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(clamped, _mm_set1_ps(255.0f)), _mm_set1_ps(0.5f)));
}

inline void pack(__m128 r, __m128 g, __m128 b, std::uint32_t colour[4]) {
  const __m128i rgb = _mm_or_si128(_mm_or_si128(quantize(r), _mm_slli_epi32(quantize(g), 8)),
                                   _mm_slli_epi32(quantize(b), 16));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(colour), _mm_or_si128(rgb, _mm_set1_epi32(std::int32_t(0xff000000u))));
}

// texel_index on four lanes: floor(size * clamp(s, 0, 1)) (a truncation: the product is not
// negative), at most size - 1.
inline __m128i texel_index4(__m128 s, int size) {
  const __m128 c = _mm_min_ps(_mm_max_ps(s, _mm_setzero_ps()), _mm_set1_ps(1.0f));
  const __m128i i = _mm_cvttps_epi32(_mm_mul_ps(_mm_set1_ps(float(size)), c));
  const __m128i last = _mm_set1_epi32(size - 1), over = _mm_cmpgt_epi32(i, last);
  return _mm_or_si128(_mm_and_si128(over, last), _mm_andnot_si128(over, i));
}

// The point-sampled texels at (s, t) of the lanes of `mask`: their indices T*width + S into
// `texel`, their channels c / 255 (texel_colour's division, four lanes at once) into r, g, b.
inline void texel_lanes(const Texture& tex, __m128 s, __m128 t, int mask, std::uint32_t texel[4], __m128& r,
                        __m128& g, __m128& b) {
  alignas(16) std::int32_t column[4], row[4], rgb[4] = {0, 0, 0, 0};
  _mm_store_si128(reinterpret_cast<__m128i*>(column), texel_index4(s, tex.width));
  _mm_store_si128(reinterpret_cast<__m128i*>(row), texel_index4(t, tex.height));
  for (int k = 0; k < 4; ++k) {
    if (!(mask >> k & 1)) continue;
    texel[k] = std::uint32_t(row[k]) * std::uint32_t(tex.width) + std::uint32_t(column[k]);
    const std::uint8_t* p = &tex.rgb[size_t(texel[k]) * 3];
    rgb[k] = std::int32_t(p[0] | p[1] << 8 | p[2] << 16);
  }
  const __m128i packed = _mm_load_si128(reinterpret_cast<const __m128i*>(rgb)), byte = _mm_set1_epi32(0xff);
  const __m128 scale = _mm_set1_ps(255.0f);
  r = _mm_div_ps(_mm_cvtepi32_ps(_mm_and_si128(packed, byte)), scale);
  g = _mm_div_ps(_mm_cvtepi32_ps(_mm_and_si128(_mm_srli_epi32(packed, 8), byte)), scale);
  b = _mm_div_ps(_mm_cvtepi32_ps(_mm_srli_epi32(packed, 16)), scale);
}

}  // namespace quad_detail
#endif

// colour[k] = pack_rgb(shade(mode, a, q.weights(k), q.z[k], texel[k])) for the lanes k of `mask`;
// texel[k] is the sampled texel's index, or ID_NONE. Other lanes hold unspecified values.
inline void shade_quad(Mode mode, const TriangleAttributes& a, const FragmentQuad& q, int mask,
                       std::uint32_t colour[4], std::uint32_t texel[4]) {
#if defined(__SSE2__)
  using namespace quad_detail;
  for (int k = 0; k < 4; ++k) texel[k] = ID_NONE;
  const __m128 w0 = _mm_load_ps(q.w0), w1 = _mm_load_ps(q.w1), w2 = _mm_load_ps(q.w2);
  auto interpolate4 = [&](float a0, float a1, float a2) {
    return _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(a0), w0), _mm_mul_ps(_mm_set1_ps(a1), w1)),
                      _mm_mul_ps(_mm_set1_ps(a2), w2));
  };
  const WindowVertex &v0 = *a.v[0], &v1 = *a.v[1], &v2 = *a.v[2];
  // The texel's channels per lane (white without a texture), as texel_colour gives them.
  auto texels = [&](__m128& r, __m128& g, __m128& b) {
    if (!a.texture) {
      r = g = b = _mm_set1_ps(1.0f);
      return;
    }
    texel_lanes(*a.texture, interpolate4(v0.uv.x, v1.uv.x, v2.uv.x), interpolate4(v0.uv.y, v1.uv.y, v2.uv.y), mask,
                texel, r, g, b);
  };
  auto gouraud = [&](__m128& r, __m128& g, __m128& b) {
    r = interpolate4(v0.colour.x, v1.colour.x, v2.colour.x);
    g = interpolate4(v0.colour.y, v1.colour.y, v2.colour.y);
    b = interpolate4(v0.colour.z, v1.colour.z, v2.colour.z);
  };
  __m128 r, g, b;
  switch (mode) {
    case Mode::depth: {
      const __m128 z = _mm_load_ps(q.z);
      return pack(z, z, z, colour);
    }
    case Mode::faceted:
      for (int k = 0; k < 4; ++k) colour[k] = pack_rgb(a.faceted);
      return;
    case Mode::smooth:
      gouraud(r, g, b);
      return pack(r, g, b, colour);
    case Mode::texture:
      texels(r, g, b);
      return pack(r, g, b, colour);
    case Mode::texture_faceted:
      texels(r, g, b);
      return pack(_mm_mul_ps(r, _mm_set1_ps(a.faceted.x)), _mm_mul_ps(g, _mm_set1_ps(a.faceted.y)),
                  _mm_mul_ps(b, _mm_set1_ps(a.faceted.z)), colour);
    case Mode::texture_smooth:
    case Mode::multi_object: {
      __m128 gr, gg, gb;
      texels(r, g, b);
      gouraud(gr, gg, gb);
      return pack(_mm_mul_ps(r, gr), _mm_mul_ps(g, gg), _mm_mul_ps(b, gb), colour);
    }
    case Mode::wireframe: break;
  }
#endif
  for (int k = 0; k < 4; ++k) {
    texel[k] = ID_NONE;
    if (mask >> k & 1) colour[k] = pack_rgb(shade(mode, a, q.weights(k), q.z[k], texel[k]));
  }
}

}  // namespace ro
