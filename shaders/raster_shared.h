// Constants and equations of the numeric contract (DESIGN.md), written once and included by
// both the C++ reference rasterizer and the GLSL compute shaders, so the two cannot drift.
//
// Rules for this file: every float expression is written with explicit operations in a fixed
// order (no built-in normalize/dot/length, whose implementations differ between GLM and GPU
// drivers), and every float result that could be contracted into a fused multiply-add is marked
// PRECISE (GLSL `precise`; C++ builds with -ffp-contract=off instead).
#ifndef RASTER_SHARED_H
#define RASTER_SHARED_H

#ifdef __cplusplus
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <glm/ext/vector_int2_sized.hpp>
#define RO_FN inline
#define RO_CONST inline constexpr
#define PRECISE
#define RO_INOUT(T) T&
namespace ro {
using glm::ivec2;
using glm::ivec4;
using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;
using i64vec2 = glm::i64vec2;
using uint = std::uint32_t;
using std::int64_t;
using glm::clamp;
using glm::max;
using glm::min;
using std::abs;
using std::ceil;
using std::floor;
using std::sqrt;
// roundEven: std::nearbyint rounds to nearest, ties to even, in the default rounding mode.
RO_FN float round_even(float x) { return std::nearbyint(x); }
#else
#define RO_FN
#define RO_CONST const
#define PRECISE precise
#define RO_INOUT(T) inout T
float round_even(float x) { return roundEven(x); }
#endif

// Subpixel precision: window x,y are snapped to multiples of 2^-SUBPIXEL_BITS pixels
// (8, as lavapipe reports in subPixelPrecisionBits).
#ifdef __cplusplus
RO_CONST int SUBPIXEL_BITS = 8;
#else
// The study's fixed-point variants (docs/study.md) specialise the shaders' bits (specialization
// constant 2, gpu_renderer.cpp); 8 is the contract, which the C++ side always uses here.
layout(constant_id = 2) const int SUBPIXEL_BITS = 8;
#endif
RO_CONST int64_t SUBPIXEL_ONE = int64_t(1) << SUBPIXEL_BITS;
RO_CONST int64_t SUBPIXEL_HALF = int64_t(1) << (SUBPIXEL_BITS - 1);

// Guard band. Snapped coordinates satisfy |X|,|Y| <= GUARD_BAND_FIXED. With the largest
// framebuffer (MAX_FRAMEBUFFER_SIDE) the sample positions are below 2^22 fixed units, so every
// difference is below 2^30 + 2^22, every product of two below 2^60 and every edge function (a
// difference of two products) and twice-area below 2^61 < 2^63: no int64 overflow is possible.
// A triangle with a vertex beyond the band is clipped against it (clip_to_guard_band below), so
// what is drawn always satisfies this bound; nothing visible is dropped, nothing wraps.
RO_CONST int64_t GUARD_BAND_FIXED = int64_t(1) << 29;
RO_CONST float GUARD_BAND_PIXELS = 2097152.0;  // GUARD_BAND_FIXED / 2^SUBPIXEL_BITS
RO_CONST int MAX_FRAMEBUFFER_SIDE = 16384;

// Within the guard band (false for NaN): window x and y no further than GUARD_BAND_PIXELS.
RO_FN bool inside_guard_band(vec3 w) {
  return abs(w.x) <= GUARD_BAND_PIXELS && abs(w.y) <= GUARD_BAND_PIXELS;
}

// Window x and y finite (false for NaN and infinities): written as a comparison, which both
// C++ and the shader compilers keep, rather than isnan/isinf.
RO_CONST float FLOAT32_MAX = 3.40282347e38f;
RO_FN bool finite_xy(vec3 w) { return abs(w.x) <= FLOAT32_MAX && abs(w.y) <= FLOAT32_MAX; }

// Id buffer value for "no triangle".
RO_CONST uint ID_NONE = 0xffffffffu;

// model-to-window transform of a point, w = 1 (orthographic), in a fixed operation order.
RO_FN vec3 transform_point(mat4 m, vec3 p) {
  PRECISE float x = ((m[0][0] * p.x + m[1][0] * p.y) + m[2][0] * p.z) + m[3][0];
  PRECISE float y = ((m[0][1] * p.x + m[1][1] * p.y) + m[2][1] * p.z) + m[3][1];
  PRECISE float z = ((m[0][2] * p.x + m[1][2] * p.y) + m[2][2] * p.z) + m[3][2];
  return vec3(x, y, z);
}

// Linear part only (normals, directions): the upper-left 3x3 of m.
RO_FN vec3 transform_direction(mat4 m, vec3 d) {
  PRECISE float x = (m[0][0] * d.x + m[1][0] * d.y) + m[2][0] * d.z;
  PRECISE float y = (m[0][1] * d.x + m[1][1] * d.y) + m[2][1] * d.z;
  PRECISE float z = (m[0][2] * d.x + m[1][2] * d.y) + m[2][2] * d.z;
  return vec3(x, y, z);
}

RO_FN float dot3(vec3 a, vec3 b) {
  PRECISE float r = (a.x * b.x + a.y * b.y) + a.z * b.z;
  return r;
}

RO_FN vec3 cross3(vec3 a, vec3 b) {
  PRECISE float x = a.y * b.z - a.z * b.y;
  PRECISE float y = a.z * b.x - a.x * b.z;
  PRECISE float z = a.x * b.y - a.y * b.x;
  return vec3(x, y, z);
}

// v / |v|, with the zero vector mapped to itself (a light at the surface point, or a
// degenerate normal, then gives no diffuse light rather than NaN).
RO_FN vec3 safe_normalize(vec3 v) {
  float len2 = dot3(v, v);
  if (!(len2 > 0.0)) return vec3(0.0, 0.0, 0.0);
  float len = sqrt(len2);
  return vec3(v.x / len, v.y / len, v.z / len);
}

// Lambert: D * I_L * max(0, n.l), n and l unit (or zero) vectors.
RO_FN vec3 lambert(vec3 diffuse, vec3 intensity, vec3 n, vec3 l) {
  float ndotl = max(dot3(n, l), 0.0f);
  PRECISE float r = (diffuse.x * intensity.x) * ndotl;
  PRECISE float g = (diffuse.y * intensity.y) * ndotl;
  PRECISE float b = (diffuse.z * intensity.z) * ndotl;
  return vec3(r, g, b);
}

// Lambert at a point p with unit-or-zero normal n, light at light_pos (same frame).
RO_FN vec3 lambert_at(vec3 diffuse, vec3 intensity, vec3 light_pos, vec3 p, vec3 n) {
  vec3 l = safe_normalize(light_pos - p);
  return lambert(diffuse, intensity, n, l);
}

// Centroid (a+b+c)/3, summed in this order.
RO_FN vec3 centroid3(vec3 a, vec3 b, vec3 c) {
  PRECISE vec3 s = (a + b) + c;
  return vec3(s.x / 3.0f, s.y / 3.0f, s.z / 3.0f);
}

// Window coordinate -> fixed point with `bits` fraction bits, ties to even. The multiplication
// by a power of two is exact.
RO_FN int64_t snap_bits(float window_coord, int bits) {
  return int64_t(round_even(window_coord * float(int64_t(1) << bits)));
}
// The contract's SUBPIXEL_BITS.
RO_FN int64_t snap(float window_coord) { return snap_bits(window_coord, SUBPIXEL_BITS); }

// Fixed-point position of pixel i's centre, i + 0.5, with `bits` fraction bits (the study's
// fixed variants, frame/fixed_grid.h), and with the contract's SUBPIXEL_BITS.
RO_FN int64_t pixel_centre_bits(int i, int bits) { return (int64_t(i) << bits) + (int64_t(1) << (bits - 1)); }
RO_FN int64_t pixel_centre(int i) { return pixel_centre_bits(i, SUBPIXEL_BITS); }

// Edge function of the directed edge a->b at p: twice the signed area of (a, b, p).
// Positive when p lies to the left of a->b, i.e. inside a counter-clockwise triangle (y up).
RO_FN int64_t edge_function(i64vec2 a, i64vec2 b, i64vec2 p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Incremental stepping: how edge_function(a, b, p) changes when p moves one pixel right or up
// (dE/dx = -(b.y - a.y), dE/dy = b.x - a.x, times one pixel in fixed units).
RO_FN int64_t edge_step_x(i64vec2 a, i64vec2 b) { return -(b.y - a.y) * SUBPIXEL_ONE; }
RO_FN int64_t edge_step_y(i64vec2 a, i64vec2 b) { return (b.x - a.x) * SUBPIXEL_ONE; }

// Pixel bounding box of snapped coordinates a, b, c along one axis, clamped to [0, size-1].
// Pixel i's centre is (i + 1/2) * ONE, so the pixels from (min X) >> S to (max X) >> S hold
// every centre the triangle can cover (arithmetic shifts: floor for negative X too).
RO_FN int box_first_bits(int64_t a, int64_t b, int64_t c, int bits) {
  return int(max(min(min(a, b), c) >> bits, int64_t(0)));
}
RO_FN int box_last_bits(int64_t a, int64_t b, int64_t c, int size, int bits) {
  return int(min(max(max(a, b), c) >> bits, int64_t(size) - int64_t(1)));
}
RO_FN int box_first(int64_t a, int64_t b, int64_t c) { return box_first_bits(a, b, c, SUBPIXEL_BITS); }
RO_FN int box_last(int64_t a, int64_t b, int64_t c, int size) { return box_last_bits(a, b, c, size, SUBPIXEL_BITS); }

// The float numeric variants' pixel box (docs/study.md): the centres i + 1/2 within [lo, hi] of
// the unsnapped coordinates, one pixel to spare, clamped in float before converting (the
// coordinates may lie far beyond any int).
RO_FN int float_box_first(float lo) { return int(max(floor(lo - 0.5f), 0.0f)); }
RO_FN int float_box_last(float hi, int size) { return int(min(floor(hi + 0.5f), float(size - 1))); }

// A row's covered run in closed form, for the gpu raster's 32-bit edge values (rasterizer.comp's
// row_bounds): pixel n of the row (n = 0 its first) is inside an edge when n step >= need, its
// bias less its value at pixel 0. first_inside (step > 0) returns the least such n where that is
// in [0, w + 1], at most 0 where it is below and more than w where it is above; last_inside (step
// < 0) the largest, at least w where it is above w, below 0 where it is below. With |need| < 2^31
// and 0 < |step| < 2^23 (as the small-edge proof gives, docs/numerics.md), the float quotient is
// within one of the exact one for every n that the clamp keeps, and the integer test either side
// corrects it; inv, step's reciprocal, may be off by a few ulps (a device's 1/x). The tests check
// both against exact division (tests/test_row_bounds.cpp).
RO_FN int first_inside(int need, int step, float inv, int w) {
  int n = int(ceil(clamp(float(need) * inv, -1.0f, float(w + 1))));
  if (n * step < need) n += 1;
  else if ((n - 1) * step >= need) n -= 1;
  return n;
}
RO_FN int last_inside(int need, int step, float inv, int w) {
  int n = int(floor(clamp(float(need) * inv, -1.0f, float(w + 1))));
  if (n * step < need) n -= 1;
  else if ((n + 1) * step >= need) n += 1;
  return n;
}

// Top-left rule for counter-clockwise triangles in the y-up window frame, as seen on screen:
// a left edge runs downwards (b.y < a.y); a top edge is horizontal and runs right-to-left.
RO_FN bool is_top_left(i64vec2 a, i64vec2 b) {
  return b.y < a.y || (b.y == a.y && b.x < a.x);
}

// A sample with edge value e is inside the edge when e > 0, or e == 0 on a top or left edge.
// Written as e >= bias with bias 0 (top-left) or 1 (other edges), since e is an integer.
RO_FN int64_t edge_bias(i64vec2 a, i64vec2 b) { return is_top_left(a, b) ? int64_t(0) : int64_t(1); }

// Barycentric weights from the integer edge values (e0 is the edge opposite vertex 0) and
// twice the triangle's area (e0 + e1 + e2 at every sample).
RO_FN vec3 barycentric(int64_t e0, int64_t e1, int64_t e2, int64_t area2) {
  float a = float(area2);
  return vec3(float(e0) / a, float(e1) / a, float(e2) / a);
}

RO_FN float interpolate(float a0, float a1, float a2, vec3 w) {
  PRECISE float r = (a0 * w.x + a1 * w.y) + a2 * w.z;
  return r;
}

RO_FN vec3 interpolate3(vec3 a0, vec3 a1, vec3 a2, vec3 w) {
  return vec3(interpolate(a0.x, a1.x, a2.x, w), interpolate(a0.y, a1.y, a2.y, w),
              interpolate(a0.z, a1.z, a2.z, w));
}

// ---- Guard-band clipping -----------------------------------------------------------------
// A triangle with a vertex beyond the guard band is clipped against it in window space
// (Sutherland-Hodgman, planes x >= -G, x <= G, y >= -G, y <= G with G = GUARD_BAND_PIXELS), the
// polygon snapped, and drawn as the fan (0, k+1, k+2) of its vertices. Each polygon vertex keeps
// its barycentric weights in the source triangle, so attributes are interpolated from the source
// triangle's vertices as if it had not been clipped.
// Watertight: an intersection is always computed from the edge's endpoint inside the plane
// towards the one outside (clip_intersect's argument order), whichever triangle the edge belongs
// to, so two triangles sharing an edge get the same points bit for bit, hence the same snapped
// segment, which the top-left rule then splits between them exactly.
// A triangle cut by the near plane and 4 band planes has at most 8 vertices; 2 spare for rounding.
RO_CONST int CLIP_MAX_VERTICES = 10;
RO_CONST int CLIP_MAX_TRIANGLES = 8;  // its fan
RO_CONST float FLOAT32_MIN_NORMAL = 1.17549435e-38f;

struct ClipVertex {
  float x;  // window coordinates, pixels
  float y;
  vec3 b;   // barycentric weights of the source triangle's vertices at this point
};

struct ClipPolygon {
  int n;
  ClipVertex v[CLIP_MAX_VERTICES];
};

// Subnormals flushed to zero on both sides: GPU drivers may flush them (llvmpipe does), C++ does not.
RO_FN float flush_subnormal(float x) { return abs(x) < FLOAT32_MIN_NORMAL ? 0.0f : x; }

// a + t * (b - a) for t in [0,1], without overflow for any finite a and b: halving is exact, and
// doubling a rounded half gives the rounded whole, so this is the plain formula wherever that
// is finite.
RO_FN float clip_lerp(float a, float b, float t) {
  PRECISE float half_a = flush_subnormal(0.5f * a);
  PRECISE float half_b = flush_subnormal(0.5f * b);
  PRECISE float h = flush_subnormal(half_b - half_a);
  PRECISE float th = flush_subnormal(t * h);
  PRECISE float r = a + 2.0f * th;
  return flush_subnormal(r);
}

RO_FN float clip_coord(ClipVertex v, int plane) { return plane < 2 ? v.x : v.y; }
// The band is G = GUARD_BAND_PIXELS in the contract; the numeric variants of the error study
// (cpu/numeric_variant.h) pass their own.
RO_FN float clip_bound(int plane, float band) { return (plane & 1) == 0 ? -band : band; }

RO_FN bool clip_inside(ClipVertex v, int plane, float band) {
  const float c = clip_coord(v, plane);
  return (plane & 1) == 0 ? c >= -band : c <= band;
}

// The point where the segment from `inner` (inside plane) to `outer` (outside) meets the plane.
// On the plane's axis it is exactly the bound; the other coordinate and the weights are
// interpolated. x is already inside [-G, G] when the y planes run; the clamp keeps rounding from
// pushing it out, so every polygon vertex satisfies the range proof above.
RO_FN ClipVertex clip_intersect(ClipVertex inner, ClipVertex outer, int plane, float band) {
  const float bound = clip_bound(plane, band);
  const float ci = clip_coord(inner, plane), co = clip_coord(outer, plane);
  PRECISE float num = 0.5f * bound - 0.5f * ci;
  PRECISE float den = 0.5f * co - 0.5f * ci;
  const float t = flush_subnormal(num / den);  // in [0, 1): |num| <= |den|, same sign
  ClipVertex r;
  if (plane < 2) {
    r.x = bound;
    r.y = clip_lerp(inner.y, outer.y, t);
  } else {
    r.x = clamp(clip_lerp(inner.x, outer.x, t), -band, band);
    r.y = bound;
  }
  r.b = vec3(clip_lerp(inner.b.x, outer.b.x, t), clip_lerp(inner.b.y, outer.b.y, t),
             clip_lerp(inner.b.z, outer.b.z, t));
  return r;
}

// One Sutherland-Hodgman pass: the part of `poly` inside `plane`, in the same winding.
RO_FN ClipPolygon clip_polygon_plane(ClipPolygon poly, int plane, float band) {
  ClipPolygon res;
  res.n = 0;
  for (int i = 0; i < poly.n; ++i) {
    const ClipVertex cur = poly.v[i];
    const ClipVertex next = poly.v[i + 1 == poly.n ? 0 : i + 1];
    const bool cur_in = clip_inside(cur, plane, band), next_in = clip_inside(next, plane, band);
    if (cur_in && res.n < CLIP_MAX_VERTICES) res.v[res.n++] = cur;
    if (cur_in != next_in && res.n < CLIP_MAX_VERTICES)
      res.v[res.n++] = cur_in ? clip_intersect(cur, next, plane, band) : clip_intersect(next, cur, plane, band);
  }
  return res;
}

RO_FN ClipVertex clip_vertex(vec3 w, vec3 b) {
  ClipVertex v;
  v.x = w.x;
  v.y = w.y;
  v.b = b;
  return v;
}

// A triangle clipped to the guard band and snapped: the polygon's vertices (n of them, 0 when
// nothing is left), their weights in the source triangle, and twice the polygon's signed area
// (the sum over its fan), which decides facing as area2 does for an unclipped triangle.
struct ClippedTriangle {
  int n;
  i64vec2 p[CLIP_MAX_VERTICES];
  vec3 b[CLIP_MAX_VERTICES];
  int64_t area2;
};

// A polygon of finite window coordinates clipped to a band of `band` pixels and snapped with
// `bits` subpixel bits (the contract: SUBPIXEL_BITS and GUARD_BAND_PIXELS).
RO_FN ClippedTriangle clip_polygon_to_band(ClipPolygon poly, float band, int bits) {
  for (int plane = 0; plane < 4; ++plane) poly = clip_polygon_plane(poly, plane, band);
  ClippedTriangle c;
  c.n = poly.n < 3 ? 0 : poly.n;
  c.area2 = int64_t(0);
  for (int i = 0; i < c.n; ++i) {
    c.p[i] = i64vec2(snap_bits(poly.v[i].x, bits), snap_bits(poly.v[i].y, bits));
    c.b[i] = poly.v[i].b;
  }
  // Each fan triangle's |area2| < 2^61; they tile a polygon inside the band, whose twice-area
  // is at most 2 * (2 * GUARD_BAND_FIXED)^2 = 2^61: the sum cannot overflow.
  for (int k = 0; k + 2 < c.n; ++k) c.area2 += edge_function(c.p[0], c.p[k + 1], c.p[k + 2]);
  return c;
}

// w0, w1, w2 must be finite (finite_xy); clip_to_guard_band below is the contract's band and bits.
RO_FN ClippedTriangle clip_to_band(vec3 w0, vec3 w1, vec3 w2, float band, int bits) {
  ClipPolygon poly;
  poly.n = 3;
  poly.v[0] = clip_vertex(w0, vec3(1.0f, 0.0f, 0.0f));
  poly.v[1] = clip_vertex(w1, vec3(0.0f, 1.0f, 0.0f));
  poly.v[2] = clip_vertex(w2, vec3(0.0f, 0.0f, 1.0f));
  return clip_polygon_to_band(poly, band, bits);
}

RO_FN ClippedTriangle clip_to_guard_band(vec3 w0, vec3 w1, vec3 w2) {
  return clip_to_band(w0, w1, w2, GUARD_BAND_PIXELS, SUBPIXEL_BITS);
}

// Fan triangle k of a clipped polygon: vertex `corner` (0, 1, 2) is polygon vertex 0, k+1, k+2.
RO_FN int fan_vertex(int k, int corner) { return corner == 0 ? 0 : k + corner; }

// The source triangle's weights at a sample of a fan triangle, from the fan triangle's own
// weights w and its vertices' source weights b0, b1, b2.
RO_FN vec3 source_barycentric(vec3 b0, vec3 b1, vec3 b2, vec3 w) { return interpolate3(b0, b1, b2, w); }

// The part of the segment a-b inside the guard band (a wireframe edge of a clipped triangle),
// clipped plane by plane with clip_intersect's (inside, outside) order, so an edge and its
// reverse give the same points; false when nothing is left.
RO_FN bool clip_segment_to_band(RO_INOUT(ClipVertex) a, RO_INOUT(ClipVertex) b, float band) {
  for (int plane = 0; plane < 4; ++plane) {
    const bool a_in = clip_inside(a, plane, band), b_in = clip_inside(b, plane, band);
    if (!a_in && !b_in) return false;
    if (!a_in) a = clip_intersect(b, a, plane, band);
    else if (!b_in) b = clip_intersect(a, b, plane, band);
  }
  return true;
}

RO_FN bool clip_segment(RO_INOUT(ClipVertex) a, RO_INOUT(ClipVertex) b) {
  return clip_segment_to_band(a, b, GUARD_BAND_PIXELS);
}

// ---- Perspective: the near plane in clip space (DESIGN.md, Perspective; docs/perspective.md) ----
// A vertex's homogeneous window coordinates h = viewport * projection * view * model * (p, 1) are
// (x w, y w, z w, w): x, y, z its window coordinates and w its clip w (the eye-space depth, -z_eye).
// transform_point gives the first three (the rows are the same), clip_w the fourth; orthographic
// frames have w = 1 and never come here.
RO_FN float clip_w(mat4 m, vec3 p) {
  PRECISE float w = ((m[0][3] * p.x + m[1][3] * p.y) + m[2][3] * p.z) + m[3][3];
  return w;
}

// The near plane is clipped as w >= near: in exact arithmetic the same plane as z_clip >= -w_clip
// (at the near plane w = near), and an intersection then gets w = near exactly, so w > 0 holds
// after the clip however the lerp rounds (a near of 1e-6 beside a far of 1e6 included).
struct HomVertex {
  vec4 h;  // homogeneous window coordinates
  vec3 b;  // barycentric weights of the source triangle's vertices at this point
};

RO_FN HomVertex hom_vertex(vec4 h, vec3 b) {
  HomVertex v;
  v.h = h;
  v.b = b;
  return v;
}

// The point where the segment from `inner` (w >= near) to `outer` (w < near) meets the near plane:
// w is exactly `near`, the rest interpolated, always from the inside endpoint (as clip_intersect),
// so two triangles sharing an edge get the same point bit for bit.
RO_FN HomVertex near_intersect(HomVertex inner, HomVertex outer, float near) {
  PRECISE float num = 0.5f * near - 0.5f * inner.h.w;
  PRECISE float den = 0.5f * outer.h.w - 0.5f * inner.h.w;
  const float t = flush_subnormal(num / den);  // in [0, 1]: num <= 0 and den < num
  HomVertex r;
  r.h = vec4(clip_lerp(inner.h.x, outer.h.x, t), clip_lerp(inner.h.y, outer.h.y, t),
             clip_lerp(inner.h.z, outer.h.z, t), near);
  r.b = vec3(clip_lerp(inner.b.x, outer.b.x, t), clip_lerp(inner.b.y, outer.b.y, t),
             clip_lerp(inner.b.z, outer.b.z, t));
  return r;
}

// The perspective divide of a clipped vertex: window x and y, and weights b / w, which are affine
// in the window (as 1/w is), so the guard-band clip and the fan interpolate them linearly.
RO_FN ClipVertex divide_vertex(HomVertex v) {
  ClipVertex r;
  r.x = v.h.x / v.h.w;
  r.y = v.h.y / v.h.w;
  r.b = vec3(v.b.x / v.h.w, v.b.y / v.h.w, v.b.z / v.h.w);
  return r;
}

// A perspective triangle clipped to the near plane, divided, clipped to the band and snapped. The
// polygon's weights are b / w (perspective_weights turns them back into the source triangle's
// weights at a sample; depth is interpolated from the vertices' h.z with them as they are).
// near_clipped: a vertex was behind the near plane; band_clipped: a divided vertex beyond the
// band; finite: every divided vertex finite (else nothing is drawn: Cull::non_finite).
struct PerspectiveClip {
  ClippedTriangle c;
  bool near_clipped;
  bool band_clipped;
  bool finite;
};

// The near clip and the divide alone: the polygon in window coordinates (unsnapped), weights b / w,
// empty when nothing is left or a coordinate is not finite (`finite` false).
RO_FN ClipPolygon near_clip_divided(vec4 h0, vec4 h1, vec4 h2, float near, RO_INOUT(bool) near_clipped,
                                    RO_INOUT(bool) finite) {
  HomVertex tri[3];
  tri[0] = hom_vertex(h0, vec3(1.0f, 0.0f, 0.0f));
  tri[1] = hom_vertex(h1, vec3(0.0f, 1.0f, 0.0f));
  tri[2] = hom_vertex(h2, vec3(0.0f, 0.0f, 1.0f));
  near_clipped = false;
  finite = true;
  ClipPolygon poly;
  poly.n = 0;
  for (int i = 0; i < 3; ++i)  // NaN or infinite homogeneous x, y or w: nothing to clip
    if (!finite_xy(vec3(tri[i].h.x, tri[i].h.y, 0.0f)) || !finite_xy(vec3(tri[i].h.w, 0.0f, 0.0f))) finite = false;
  for (int i = 0; i < 3 && finite; ++i) {
    const HomVertex cur = tri[i], next = tri[i == 2 ? 0 : i + 1];
    const bool cur_in = cur.h.w >= near, next_in = next.h.w >= near;
    if (!cur_in) near_clipped = true;
    if (cur_in) poly.v[poly.n++] = divide_vertex(cur);
    if (cur_in != next_in)
      poly.v[poly.n++] = divide_vertex(cur_in ? near_intersect(cur, next, near) : near_intersect(next, cur, near));
  }
  for (int i = 0; i < poly.n; ++i)
    if (!finite_xy(vec3(poly.v[i].x, poly.v[i].y, 0.0f))) finite = false;
  if (!finite || poly.n < 3) poly.n = 0;
  return poly;
}

RO_FN PerspectiveClip clip_perspective(vec4 h0, vec4 h1, vec4 h2, float near, float band, int bits) {
  PerspectiveClip r;
  bool near_clipped = false, finite = true;
  const ClipPolygon poly = near_clip_divided(h0, h1, h2, near, near_clipped, finite);
  r.near_clipped = near_clipped;
  r.finite = finite;
  r.band_clipped = false;
  for (int i = 0; i < poly.n; ++i)
    if (!(abs(poly.v[i].x) <= band && abs(poly.v[i].y) <= band)) r.band_clipped = true;
  r.c = clip_polygon_to_band(poly, band, bits);
  return r;
}

// The source triangle's weights at a sample from the interpolated b / w: renormalised by their sum
// (1 / w there), so colours and texture coordinates are perspective-correct.
RO_FN vec3 perspective_weights(vec3 q) {
  PRECISE float s = (q.x + q.y) + q.z;
  return vec3(q.x / s, q.y / s, q.z / s);
}

// A perspective wireframe edge a-b (homogeneous): clipped to the near plane, divided, clipped to
// the band (inside-to-outside throughout, so an edge and its reverse give the same points); false
// when nothing is left.
RO_FN bool clip_segment_perspective(vec4 ha, vec4 hb, float near, float band, RO_INOUT(ClipVertex) a,
                                    RO_INOUT(ClipVertex) b) {
  HomVertex va = hom_vertex(ha, vec3(0.0f)), vb = hom_vertex(hb, vec3(0.0f));
  const bool a_in = ha.w >= near, b_in = hb.w >= near;
  if (!a_in && !b_in) return false;
  if (!a_in) va = near_intersect(vb, va, near);
  else if (!b_in) vb = near_intersect(va, vb, near);
  a = divide_vertex(va);
  b = divide_vertex(vb);
  if (!finite_xy(vec3(a.x, a.y, 0.0f)) || !finite_xy(vec3(b.x, b.y, 0.0f))) return false;
  return clip_segment_to_band(a, b, band);
}

// ---- 2D homogeneous rasterization (Olano and Greer 1997): the study's `homogeneous` variant ----
// Each vertex as (X, Y, W) = (x w, y w, w), its homogeneous window x, y and clip w (1 when
// orthographic). Edge i's function at a pixel centre p = (px, py, 1) is E_i = (h_j x h_k) . p (i, j, k
// cyclic): for vertices in front of the eye, the window edge function times W_j W_k (> 0), so
// no clip and no divide per vertex is needed. The
// triangle faces the camera when det = h_0 . (h_1 x h_2) > 0; a centre is inside when every E_i
// is > 0 (or 0 on a top or left edge), which rejects the points behind the eye too (there every
// E_i < 0); E_i / det is b_i / w there, so depth is (sum E_i z_i w_i) / det and the attributes'
// weights E_i / sum E.
struct HomogeneousEdges {
  vec3 e[3];  // edge i's coefficients: E_i(p) = e.x px + e.y py + e.z
  float det;
};

RO_FN HomogeneousEdges homogeneous_edges(vec3 h0, vec3 h1, vec3 h2) {
  HomogeneousEdges r;
  r.e[0] = cross3(h1, h2);
  r.e[1] = cross3(h2, h0);
  r.e[2] = cross3(h0, h1);
  r.det = dot3(h0, r.e[0]);
  return r;
}

RO_FN float homogeneous_edge_at(vec3 e, float px, float py) {
  PRECISE float v = (e.x * px + e.y * py) + e.z;
  return v;
}

// The top-left rule on an edge's gradient: a left edge grows to the right (e.x > 0), a top edge is
// level and grows downwards (e.y < 0), as edge_function's coefficients are for the contract.
RO_FN bool homogeneous_top_left(vec3 e) { return e.x > 0.0f || (e.x == 0.0f && e.y < 0.0f); }

RO_FN bool homogeneous_inside(float v, vec3 e) { return v > 0.0f || (v == 0.0f && homogeneous_top_left(e)); }

// The pixel box: the divided vertices' centres where every w > 0, else the whole target (without
// the divide a triangle reaching behind the eye has no bounds). (min_x, min_y, max_x, max_y).
RO_FN ivec4 homogeneous_box(vec3 h0, vec3 h1, vec3 h2, int width, int height) {
  if (!(h0.z > 0.0f && h1.z > 0.0f && h2.z > 0.0f)) return ivec4(0, 0, width - 1, height - 1);
  const float x0 = h0.x / h0.z, x1 = h1.x / h1.z, x2 = h2.x / h2.z;
  const float y0 = h0.y / h0.z, y1 = h1.y / h1.z, y2 = h2.y / h2.z;
  return ivec4(float_box_first(min(min(x0, x1), x2)), float_box_first(min(min(y0, y1), y2)),
               float_box_last(max(max(x0, x1), x2), width), float_box_last(max(max(y0, y1), y2), height));
}

// At a covered centre with edge values e: the attributes' weights e / sum e, and the depth
// (sum e_i z_i) / det from the vertices' z w.
RO_FN vec3 homogeneous_weights(vec3 e) {
  PRECISE float sum = (e.x + e.y) + e.z;
  return vec3(e.x / sum, e.y / sum, e.z / sum);
}
RO_FN float homogeneous_depth(vec3 e, vec3 zw, float det) {
  PRECISE float num = (e.x * zw.x + e.y * zw.y) + e.z * zw.z;
  return num / det;
}

// Point-sampled texel index S = floor(size * s). s outside [0,1] is clamped to [0,1] (clamp to
// edge; spot's UVs leave [0,1] slightly), and s == 1.0 maps to the last texel, not one past it.
RO_FN int texel_index(float s, int size) {
  float c = clamp(s, 0.0f, 1.0f);
  int i = int(floor(float(size) * c));
  return min(i, size - 1);
}

// Colour channel in [0,1] -> 8-bit, rounding half up; out-of-range values saturate.
RO_FN uint quantize_channel(float c) {
  PRECISE float v = clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f;
  return uint(v);
}

// RGBA8 packed little-endian (R in the low byte), alpha opaque.
RO_FN uint pack_rgb(vec3 c) {
  return quantize_channel(c.x) | (quantize_channel(c.y) << 8) | (quantize_channel(c.z) << 16) |
         (uint(255) << 24);
}

// Integer-only Bresenham line for the wireframe, as a walk: line_begin, then `steps` times
// read (x, y) and line_advance. The line is always walked from the end with the smaller major
// coordinate, so a line and its reverse give the same pixels (a shared triangle edge is drawn
// identically by both triangles).
struct LineWalk {
  int x, y;        // the current pixel
  int steps;       // pixels on the line, both ends included
  bool x_major;
  int major, minor, minor_step;
  // err / (2*major) is how far the ideal line passes beyond the midpoint between the two
  // candidate pixels of the next step; the minor coordinate steps when it is positive.
  int err;
};

RO_FN LineWalk line_begin(int x0, int y0, int x1, int y1) {
  LineWalk l;
  l.x_major = abs(x1 - x0) >= abs(y1 - y0);
  if (l.x_major ? x0 > x1 : y0 > y1) {
    const int sx = x0, sy = y0;
    x0 = x1, y0 = y1, x1 = sx, y1 = sy;
  }
  l.major = l.x_major ? x1 - x0 : y1 - y0;  // >= 0
  l.minor = abs(l.x_major ? y1 - y0 : x1 - x0);
  l.minor_step = (l.x_major ? y1 >= y0 : x1 >= x0) ? 1 : -1;
  l.err = 2 * l.minor - l.major;
  l.x = x0;
  l.y = y0;
  l.steps = l.major + 1;
  return l;
}

RO_FN void line_advance(RO_INOUT(LineWalk) l) {
  if (l.err > 0) {
    if (l.x_major) l.y += l.minor_step;
    else l.x += l.minor_step;
    l.err -= 2 * l.major;
  }
  l.err += 2 * l.minor;
  if (l.x_major) l.x += 1;
  else l.y += 1;
}

// Restricts a walk to the steps whose major coordinate lies in [0, size), size being the
// framebuffer's extent along the major axis: pixels outside it are never plotted, so the pixels
// on screen are the full walk's, in at most `size` steps (a guard-band line is 2^22 pixels long).
// The state after k steps is closed-form: the minor coordinate has stepped
//   d_k = floor((2*minor*k + major - 1) / (2*major))
// times (a tie steps late, as `err > 0` does), and err_k = 2*minor*(k+1) - major - 2*major*d_k.
// test_bresenham checks the result against the full walk.
RO_FN void line_clip_major(RO_INOUT(LineWalk) l, int width, int height) {
  const int size = l.x_major ? width : height;
  const int start = l.x_major ? l.x : l.y;
  const int first = max(0, -start);
  const int last = min(l.steps - 1, size - 1 - start);
  if (first > last) {
    l.steps = 0;
    return;
  }
  if (first > 0) {  // then major >= first > 0
    const int64_t k = int64_t(first), minor = int64_t(l.minor), major = int64_t(l.major);
    const int64_t d = (int64_t(2) * minor * k + major - int64_t(1)) / (int64_t(2) * major);
    l.err = int(int64_t(2) * minor * (k + int64_t(1)) - major - int64_t(2) * major * d);
    if (l.x_major) {
      l.x += first;
      l.y += int(d) * l.minor_step;
    } else {
      l.y += first;
      l.x += int(d) * l.minor_step;
    }
  }
  l.steps = last - first + 1;
}

// Gouraud: Lambert at one vertex, position p and normal n in the model frame. The lighting frame
// is the model frame (identity matrices) or the world frame (DESIGN.md, pipeline).
RO_FN vec3 vertex_lambert(mat4 to_light_frame, mat4 normal_to_light_frame, vec3 light_pos,
                          vec3 diffuse, vec3 intensity, vec3 p, vec3 n) {
  vec3 q = transform_point(to_light_frame, p);
  vec3 m = safe_normalize(transform_direction(normal_to_light_frame, n));
  return lambert_at(diffuse, intensity, light_pos, q, m);
}

// Faceted: Lambert once at the centroid, with the face normal of the (counter-clockwise) triangle.
// The same from the corners already in the lighting frame (the gpu's vertex stage transforms
// each vertex once where the mode has no Gouraud colour: transform_point is per vertex).
RO_FN vec3 faceted_lambert_of_light_frame(vec3 light_pos, vec3 diffuse, vec3 intensity, vec3 q0, vec3 q1, vec3 q2) {
  vec3 n = safe_normalize(cross3(q1 - q0, q2 - q0));
  return lambert_at(diffuse, intensity, light_pos, centroid3(q0, q1, q2), n);
}
RO_FN vec3 faceted_lambert(mat4 to_light_frame, vec3 light_pos, vec3 diffuse, vec3 intensity,
                           vec3 p0, vec3 p1, vec3 p2) {
  return faceted_lambert_of_light_frame(light_pos, diffuse, intensity, transform_point(to_light_frame, p0),
                                        transform_point(to_light_frame, p1), transform_point(to_light_frame, p2));
}

RO_FN vec3 modulate(vec3 a, vec3 b) {
  PRECISE vec3 r = vec3(a.x * b.x, a.y * b.y, a.z * b.z);
  return r;
}

// An 8-bit texel channel as a float in [0,1].
RO_FN float texel_channel(uint c) { return float(c) / 255.0f; }

#ifdef __cplusplus
}  // namespace ro
#endif
#endif  // RASTER_SHARED_H
