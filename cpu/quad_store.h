// The per-fragment tests and stores of a FragmentQuad (span_raster.h) at pixels i0 .. i0 + 3 of
// one row: four lanes at once (SSE2) where all four pixels lie in the row (`whole`), lane by lane
// at the row's end. Each lane's comparisons are the scalar ones (IEEE <, <=, >=, false for NaN),
// and a lane that fails keeps its pixel's old value, so the buffers are the scalar loop's.
#pragma once
#include <cstdint>

#include "span_raster.h"

namespace ro {

#if defined(__SSE2__)
namespace quad_detail {
// All ones in the lanes whose bit of `mask` is set.
inline __m128i lane_mask(int mask) {
  const __m128i bits = _mm_setr_epi32(1, 2, 4, 8);
  return _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(mask), bits), bits);
}
inline __m128i blend(__m128i mask, __m128i fresh, __m128i old) {
  return _mm_or_si128(_mm_and_si128(mask, fresh), _mm_andnot_si128(mask, old));
}
}  // namespace quad_detail
#endif

// The lanes of `mask` inside the near/far planes (`near_far`; z == 1.0 fails unless the depth test
// follows, as z < the cleared 1.0 then fails) and nearer than the stored depth (`depth_test`,
// strictly: the earlier triangle wins a tie); their depth is written where the test runs or
// `write_depth` asks. `depth` may be null when neither does.
inline int depth_test_quad(float* depth, const FragmentQuad& q, int mask, bool near_far, bool depth_test,
                           bool write_depth, bool whole) {
  const bool touch_depth = depth_test || write_depth;
#if defined(__SSE2__)
  if (whole) {
    using namespace quad_detail;
    const __m128 z = _mm_load_ps(q.z);
    __m128i pass = lane_mask(mask);
    if (near_far) {
      const __m128 upper = depth_test ? _mm_cmple_ps(z, _mm_set1_ps(1.0f)) : _mm_cmplt_ps(z, _mm_set1_ps(1.0f));
      pass = _mm_and_si128(pass, _mm_castps_si128(_mm_and_ps(_mm_cmpge_ps(z, _mm_setzero_ps()), upper)));
    }
    if (touch_depth) {
      const __m128 old = _mm_loadu_ps(depth);
      if (depth_test) pass = _mm_and_si128(pass, _mm_castps_si128(_mm_cmplt_ps(z, old)));
      _mm_storeu_ps(depth, _mm_castsi128_ps(blend(pass, _mm_castps_si128(z), _mm_castps_si128(old))));
    }
    return _mm_movemask_ps(_mm_castsi128_ps(pass));
  }
#else
  (void)whole;
#endif
  int kept = 0;
  for (int k = 0; k < 4; ++k) {
    const float z = q.z[k];
    if (!(mask >> k & 1) || (near_far && !(z >= 0.0f && (depth_test ? z <= 1.0f : z < 1.0f)))) continue;
    if (depth_test && !(z < depth[k])) continue;
    if (touch_depth) depth[k] = z;
    kept |= 1 << k;
  }
  return kept;
}

// dst[k] = values[k] for the lanes k of `mask`.
inline void store_quad(std::uint32_t* dst, const std::uint32_t values[4], int mask, bool whole) {
#if defined(__SSE2__)
  if (whole) {
    using namespace quad_detail;
    const __m128i old = _mm_loadu_si128(reinterpret_cast<const __m128i*>(dst));
    const __m128i fresh = _mm_loadu_si128(reinterpret_cast<const __m128i*>(values));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst), blend(lane_mask(mask), fresh, old));
    return;
  }
#else
  (void)whole;
#endif
  for (int k = 0; k < 4; ++k)
    if (mask >> k & 1) dst[k] = values[k];
}

}  // namespace ro
