// Fragment shading of a FragmentQuad (span_raster.h) in four float lanes (SSE2). Each lane's
// operations are shade()'s (shading.h) in the same order: interpolate's (a0 * w0 + a1 * w1) +
// a2 * w2, modulate's products, texel_index's clamp, product and truncation, texel_channel's
// division, and quantize_channel's clamp, * 255, + 0.5 and truncation. So each packed colour
// and texel index is pack_rgb(shade())'s bit for bit (test_shading: QuadShadingEqualsScalar).
// The texel fetch itself is per lane, its channels from shading.h's TEXEL_CHANNELS.
#pragma once
#include <cstdint>

#include "shading.h"
#include "span_raster.h"

namespace ro {

#if defined(__SSE2__)
namespace quad_detail {

// Small enough to inline, and forced to: called from a switch, GCC kept them out of line, and the
// lanes then went through memory.
#if defined(__GNUC__)
#define RO_LANES_INLINE [[gnu::always_inline]] inline
#else
#define RO_LANES_INLINE inline
#endif

struct Lanes3 {
  __m128 x, y, z;  // one colour channel (or uv coordinate) per member, four lanes each
};

// interpolate(): (a0 * w0 + a1 * w1) + a2 * w2.
RO_LANES_INLINE __m128 interpolate4(float a0, float a1, float a2, const __m128 w[3]) {
  return _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(a0), w[0]), _mm_mul_ps(_mm_set1_ps(a1), w[1])),
                    _mm_mul_ps(_mm_set1_ps(a2), w[2]));
}
RO_LANES_INLINE Lanes3 interpolate4(glm::vec3 a0, glm::vec3 a1, glm::vec3 a2, const __m128 w[3]) {
  return {interpolate4(a0.x, a1.x, a2.x, w), interpolate4(a0.y, a1.y, a2.y, w), interpolate4(a0.z, a1.z, a2.z, w)};
}

// modulate(): channel by channel products.
RO_LANES_INLINE Lanes3 modulate4(Lanes3 a, Lanes3 b) {
  return {_mm_mul_ps(a.x, b.x), _mm_mul_ps(a.y, b.y), _mm_mul_ps(a.z, b.z)};
}
RO_LANES_INLINE Lanes3 modulate4(Lanes3 a, glm::vec3 b) {
  return {_mm_mul_ps(a.x, _mm_set1_ps(b.x)), _mm_mul_ps(a.y, _mm_set1_ps(b.y)), _mm_mul_ps(a.z, _mm_set1_ps(b.z))};
}

// quantize_channel on four lanes: clamp to [0, 1], * 255 + 0.5, truncate.
RO_LANES_INLINE __m128i quantize(__m128 c) {
  const __m128 clamped = _mm_min_ps(_mm_max_ps(c, _mm_setzero_ps()), _mm_set1_ps(1.0f));
  return _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(clamped, _mm_set1_ps(255.0f)), _mm_set1_ps(0.5f)));
}

RO_LANES_INLINE void pack(Lanes3 c, std::uint32_t colour[4]) {
  const __m128i rgb = _mm_or_si128(_mm_or_si128(quantize(c.x), _mm_slli_epi32(quantize(c.y), 8)),
                                   _mm_slli_epi32(quantize(c.z), 16));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(colour), _mm_or_si128(rgb, _mm_set1_epi32(std::int32_t(0xff000000u))));
}

// texel_index on four lanes: floor(size * clamp(s, 0, 1)) (a truncation: the product is not
// negative), at most size - 1.
RO_LANES_INLINE __m128i texel_index4(__m128 s, int size) {
  const __m128 c = _mm_min_ps(_mm_max_ps(s, _mm_setzero_ps()), _mm_set1_ps(1.0f));
  const __m128i i = _mm_cvttps_epi32(_mm_mul_ps(_mm_set1_ps(float(size)), c));
  const __m128i last = _mm_set1_epi32(size - 1), over = _mm_cmpgt_epi32(i, last);
  return _mm_or_si128(_mm_and_si128(over, last), _mm_andnot_si128(over, i));
}

// The point-sampled texels of the lanes of `mask` (white without a texture): their indices
// T*width + S into `texel`, their channels c / 255 (texel_colour's division, four lanes at once).
RO_LANES_INLINE Lanes3 texels(const TriangleAttributes& a, const __m128 w[3], int mask, std::uint32_t texel[4]) {
  if (!a.texture) return {_mm_set1_ps(1.0f), _mm_set1_ps(1.0f), _mm_set1_ps(1.0f)};
  const Texture& tex = *a.texture;
  const WindowVertex &v0 = *a.v[0], &v1 = *a.v[1], &v2 = *a.v[2];
  alignas(16) std::int32_t column[4], row[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(column), texel_index4(interpolate4(v0.uv.x, v1.uv.x, v2.uv.x, w), tex.width));
  _mm_store_si128(reinterpret_cast<__m128i*>(row), texel_index4(interpolate4(v0.uv.y, v1.uv.y, v2.uv.y, w), tex.height));
  // Every lane fetched, covered or not (texel_index4 keeps any index inside the texture, a NaN
  // too), so the lanes are built from registers: filled lane by lane under the mask, the compiler
  // put them in memory and the vector load after four narrow stores stalled (store forwarding).
  // Channels c / 255 from TEXEL_CHANNELS (texel_channel's division, done once at compile time).
  const std::uint32_t width = std::uint32_t(tex.width);
  const std::uint32_t t0 = std::uint32_t(row[0]) * width + std::uint32_t(column[0]);
  const std::uint32_t t1 = std::uint32_t(row[1]) * width + std::uint32_t(column[1]);
  const std::uint32_t t2 = std::uint32_t(row[2]) * width + std::uint32_t(column[2]);
  const std::uint32_t t3 = std::uint32_t(row[3]) * width + std::uint32_t(column[3]);
  const std::uint8_t *p0 = &tex.rgb[size_t(t0) * 3], *p1 = &tex.rgb[size_t(t1) * 3];
  const std::uint8_t *p2 = &tex.rgb[size_t(t2) * 3], *p3 = &tex.rgb[size_t(t3) * 3];
  texel[0] = mask & 1 ? t0 : ID_NONE, texel[1] = mask & 2 ? t1 : ID_NONE;
  texel[2] = mask & 4 ? t2 : ID_NONE, texel[3] = mask & 8 ? t3 : ID_NONE;
  auto channel = [&](int c) {
    return _mm_setr_ps(TEXEL_CHANNELS[p0[c]], TEXEL_CHANNELS[p1[c]], TEXEL_CHANNELS[p2[c]], TEXEL_CHANNELS[p3[c]]);
  };
  return {channel(0), channel(1), channel(2)};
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
  const __m128 w[3] = {_mm_load_ps(q.w0), _mm_load_ps(q.w1), _mm_load_ps(q.w2)};
  const WindowVertex &v0 = *a.v[0], &v1 = *a.v[1], &v2 = *a.v[2];
  switch (mode) {
    case Mode::depth: {
      const __m128 z = _mm_load_ps(q.z);
      return pack({z, z, z}, colour);
    }
    case Mode::faceted:
      for (int k = 0; k < 4; ++k) colour[k] = pack_rgb(a.faceted);
      return;
    case Mode::smooth: return pack(interpolate4(v0.colour, v1.colour, v2.colour, w), colour);
    case Mode::texture: return pack(texels(a, w, mask, texel), colour);
    case Mode::texture_faceted: return pack(modulate4(texels(a, w, mask, texel), a.faceted), colour);
    case Mode::texture_smooth:
    case Mode::multi_object:
      return pack(modulate4(texels(a, w, mask, texel), interpolate4(v0.colour, v1.colour, v2.colour, w)), colour);
    case Mode::wireframe: break;
  }
#endif
  for (int k = 0; k < 4; ++k) {
    texel[k] = ID_NONE;
    if (mask >> k & 1) colour[k] = pack_rgb(shade(mode, a, q.weights(k), q.z[k], texel[k]));
  }
}

}  // namespace ro
