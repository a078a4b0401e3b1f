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
RO_CONST int SUBPIXEL_BITS = 8;
RO_CONST int64_t SUBPIXEL_ONE = int64_t(1) << SUBPIXEL_BITS;
RO_CONST int64_t SUBPIXEL_HALF = int64_t(1) << (SUBPIXEL_BITS - 1);

// Guard band. Snapped coordinates must satisfy |X|,|Y| <= GUARD_BAND_FIXED. With the largest
// framebuffer (MAX_FRAMEBUFFER_SIDE) the sample positions are below 2^22 fixed units, so every
// difference is below 2^30 + 2^22, every product of two below 2^60 and every edge function (a
// difference of two products) and twice-area below 2^61 < 2^63: no int64 overflow is possible.
// Triangles beyond the guard band are rejected and counted, never wrapped.
RO_CONST int64_t GUARD_BAND_FIXED = int64_t(1) << 29;
RO_CONST float GUARD_BAND_PIXELS = 2097152.0;  // GUARD_BAND_FIXED / 2^SUBPIXEL_BITS
RO_CONST int MAX_FRAMEBUFFER_SIDE = 16384;

// Within the guard band (false for NaN): window x and y no further than GUARD_BAND_PIXELS.
RO_FN bool inside_guard_band(vec3 w) {
  return abs(w.x) <= GUARD_BAND_PIXELS && abs(w.y) <= GUARD_BAND_PIXELS;
}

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

// Window coordinate -> fixed point with SUBPIXEL_BITS fraction bits, ties to even.
// The multiplication by a power of two is exact.
RO_FN int64_t snap(float window_coord) {
  return int64_t(round_even(window_coord * float(SUBPIXEL_ONE)));
}

// Fixed-point position of pixel i's centre, i + 0.5.
RO_FN int64_t pixel_centre(int i) { return (int64_t(i) << SUBPIXEL_BITS) + SUBPIXEL_HALF; }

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
RO_FN int box_first(int64_t a, int64_t b, int64_t c) {
  return int(max(min(min(a, b), c) >> SUBPIXEL_BITS, int64_t(0)));
}
RO_FN int box_last(int64_t a, int64_t b, int64_t c, int size) {
  return int(min(max(max(a, b), c) >> SUBPIXEL_BITS, int64_t(size) - int64_t(1)));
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

// Gouraud: Lambert at one vertex, position p and normal n in the model frame. The lighting frame
// is the model frame (identity matrices) or the world frame (DESIGN.md, pipeline).
RO_FN vec3 vertex_lambert(mat4 to_light_frame, mat4 normal_to_light_frame, vec3 light_pos,
                          vec3 diffuse, vec3 intensity, vec3 p, vec3 n) {
  vec3 q = transform_point(to_light_frame, p);
  vec3 m = safe_normalize(transform_direction(normal_to_light_frame, n));
  return lambert_at(diffuse, intensity, light_pos, q, m);
}

// Faceted: Lambert once at the centroid, with the face normal of the (counter-clockwise) triangle.
RO_FN vec3 faceted_lambert(mat4 to_light_frame, vec3 light_pos, vec3 diffuse, vec3 intensity,
                           vec3 p0, vec3 p1, vec3 p2) {
  vec3 q0 = transform_point(to_light_frame, p0);
  vec3 q1 = transform_point(to_light_frame, p1);
  vec3 q2 = transform_point(to_light_frame, p2);
  vec3 n = safe_normalize(cross3(q1 - q0, q2 - q0));
  return lambert_at(diffuse, intensity, light_pos, centroid3(q0, q1, q2), n);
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
