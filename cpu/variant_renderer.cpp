#include "variant_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "exact_orient.h"
#include "shading.h"
#include "vertex_stage.h"
#include "wireframe.h"

namespace ro {
namespace {

// ---- what every variant shares: the frame, a fragment's depth test and shading ---------------

struct Frame {
  Mode mode;
  Framebuffer& fb;
  RenderStats& stats;
  std::vector<double>* depth64;  // exact: the depth test in double
};

struct Triangle {
  TriangleAttributes a;
  std::uint32_t id;
  std::uint32_t wire_colour;
  glm::vec3 w[3];  // window coordinates
};

// As renderer.cpp's fill_triangle: per-fragment near/far clip, strictly-less depth test, shade.
// `z`: the depth, where the caller interpolates it otherwise (the homogeneous variant).
void fragment(const Frame& f, const Triangle& t, int x, int y, glm::vec3 w, std::optional<float> z_given = {}) {
  const float z = z_given ? *z_given : interpolate(t.a.v[0]->window.z, t.a.v[1]->window.z, t.a.v[2]->window.z, w);
  if (!(z >= 0.0f && z <= 1.0f)) return;
  const size_t i = f.fb.index(x, y);
  if (!(z < f.fb.depth[i])) return;
  f.fb.depth[i] = z;
  f.fb.id[i] = t.id;
  f.fb.texel[i] = ID_NONE;
  f.fb.colour[i] = pack_rgb(shade(f.mode, t.a, w, z, f.fb.texel[i]));
}

// The exact variant's fragment: weights, depth and attributes in double, quantised at the end.
// `z`: the depth, where the caller interpolates it otherwise (perspective: from the b / w weights).
void fragment_double(const Frame& f, const Triangle& t, int x, int y, glm::dvec3 w, std::optional<double> z_given = {}) {
  auto mix = [&](auto get) { return get(0) * w.x + get(1) * w.y + get(2) * w.z; };
  const double z = z_given ? *z_given : mix([&](int k) { return double(t.a.v[k]->window.z); });
  if (!(z >= 0.0 && z <= 1.0)) return;
  const size_t i = f.fb.index(x, y);
  if (!(z < (*f.depth64)[i])) return;
  (*f.depth64)[i] = z;
  f.fb.depth[i] = float(z);
  f.fb.id[i] = t.id;
  f.fb.texel[i] = ID_NONE;
  const glm::dvec3 gouraud = mix([&](int k) { return glm::dvec3(t.a.v[k]->colour); });
  auto texel = [&]() -> glm::dvec3 {
    if (!t.a.texture) return glm::dvec3(1.0);
    const glm::dvec2 uv = mix([&](int k) { return glm::dvec2(t.a.v[k]->uv); });
    auto index = [](double s, int size) { return std::min(int(std::floor(size * std::clamp(s, 0.0, 1.0))), size - 1); };
    f.fb.texel[i] = std::uint32_t(index(uv.y, t.a.texture->height)) * std::uint32_t(t.a.texture->width) +
                    std::uint32_t(index(uv.x, t.a.texture->width));
    return glm::dvec3(texel_colour(*t.a.texture, f.fb.texel[i]));
  };
  glm::dvec3 c(1.0);
  switch (f.mode) {
    case Mode::depth: c = glm::dvec3(z); break;
    case Mode::faceted: c = glm::dvec3(t.a.faceted); break;
    case Mode::smooth: c = gouraud; break;
    case Mode::texture: c = texel(); break;
    case Mode::texture_faceted: c = texel() * glm::dvec3(t.a.faceted); break;
    case Mode::texture_smooth:
    case Mode::multi_object: c = texel() * gouraud; break;
    case Mode::wireframe: break;
  }
  f.fb.colour[i] = pack_rgb(glm::vec3(c));
}

void plot_line(const Frame& f, const Triangle& t, int x0, int y0, int x1, int y1) {
  bresenham_on_target(x0, y0, x1, y1, f.fb.width, f.fb.height, [&](int x, int y) {
    if (x < 0 || y < 0 || x >= f.fb.width || y >= f.fb.height) return;
    const size_t i = f.fb.index(x, y);
    f.fb.colour[i] = t.wire_colour;
    f.fb.id[i] = std::min(f.fb.id[i], t.id);
  });
}

// Pixel range [first, last] holding every centre of a span [lo, hi] of window coordinates,
// clamped to [0, size-1] before converting (the span may be far beyond any int).
int first_pixel(double lo) { return int(std::max(0.0, std::floor(lo))); }
int last_pixel(double hi, int size) { return int(std::min(double(size - 1), std::floor(hi))); }

// ---- fixed point: N subpixel bits, int64 (exact) or wrapping 32-bit edge functions ----------

struct Fixed64 {
  using E = int64_t;
  static E edge(i64vec2 a, i64vec2 b, i64vec2 p) { return edge_function(a, b, p); }
  static E mul(int64_t a, int64_t b) { return a * b; }
};
// The classic fast path: 32-bit products that wrap. Wrap-around is defined (unsigned
// arithmetic, then read as two's complement), never undefined behaviour.
struct Fixed32 {
  using E = std::int32_t;
  static E wrap(std::uint32_t u) { return E(u); }
  static E edge(i64vec2 a, i64vec2 b, i64vec2 p) {
    const std::uint32_t l = std::uint32_t(b.x - a.x) * std::uint32_t(p.y - a.y);
    const std::uint32_t r = std::uint32_t(b.y - a.y) * std::uint32_t(p.x - a.x);
    return wrap(l - r);
  }
  static E mul(int64_t a, int64_t b) { return wrap(std::uint32_t(a) * std::uint32_t(b)); }
};

// Draws one snapped triangle (or a clipped part, with `source` weights) with incremental
// stepping, as cpu/rasterizer.h does at 8 bits.
template <class A>
void fill_fixed(const Frame& f, const Triangle& t, const i64vec2 v[3], int bits, const glm::vec3* source) {
  using E = typename A::E;
  const E area2 = A::edge(v[0], v[1], v[2]);
  if (area2 <= 0) return;  // a part inverted by snapping (or by wrap-around)
  const int64_t one = int64_t(1) << bits, half = one >> 1;
  const int x0 = int(std::max<int64_t>(std::min({v[0].x, v[1].x, v[2].x}) >> bits, 0));
  const int y0 = int(std::max<int64_t>(std::min({v[0].y, v[1].y, v[2].y}) >> bits, 0));
  const int x1 = int(std::min<int64_t>(std::max({v[0].x, v[1].x, v[2].x}) >> bits, f.fb.width - 1));
  const int y1 = int(std::min<int64_t>(std::max({v[0].y, v[1].y, v[2].y}) >> bits, f.fb.height - 1));
  if (x0 > x1 || y0 > y1) return;
  const i64vec2 first((int64_t(x0) << bits) + half, (int64_t(y0) << bits) + half);
  E row[3], step_x[3], step_y[3], bias[3];
  for (int k = 0; k < 3; ++k) {
    const i64vec2 a = v[(k + 1) % 3], b = v[(k + 2) % 3];
    row[k] = A::edge(a, b, first);
    step_x[k] = A::mul(-(b.y - a.y), one);
    step_y[k] = A::mul(b.x - a.x, one);
    bias[k] = E(edge_bias(a, b));
  }
  // int64 adds exactly (the range proof); int32 wraps, through unsigned arithmetic (defined).
  auto add = [](E a, E b) {
    if constexpr (sizeof(E) == 8) return E(a + b);
    else return E(std::uint32_t(a) + std::uint32_t(b));
  };
  const float area = float(area2);
  for (int y = y0; y <= y1; ++y) {
    E e0 = row[0], e1 = row[1], e2 = row[2];
    for (int x = x0; x <= x1; ++x) {
      if (e0 >= bias[0] && e1 >= bias[1] && e2 >= bias[2]) {
        glm::vec3 w(float(e0) / area, float(e1) / area, float(e2) / area);
        if (source) w = source_barycentric(source[0], source[1], source[2], w);
        fragment(f, t, x, y, w);
      }
      e0 = add(e0, step_x[0]), e1 = add(e1, step_x[1]), e2 = add(e2, step_x[2]);
    }
    row[0] = add(row[0], step_y[0]), row[1] = add(row[1], step_y[1]), row[2] = add(row[2], step_y[2]);
  }
}

// h: perspective (docs/perspective.md), each vertex's homogeneous window coordinates: the
// triangle clipped to the near plane, divided and clipped to the band as the contract's setup
// does (raster_shared.h's clip_perspective), drawn as fan parts whose weights are b / w.
template <class A>
void draw_fixed(const Frame& f, const Triangle& t, int bits, float band, const glm::vec4* h = nullptr, float near = 0.0f) {
  const glm::vec3* w = t.w;
  const bool inside = !h && std::fabs(w[0].x) <= band && std::fabs(w[0].y) <= band && std::fabs(w[1].x) <= band &&
                      std::fabs(w[1].y) <= band && std::fabs(w[2].x) <= band && std::fabs(w[2].y) <= band;
  ClippedTriangle c;
  if (h) {
    const PerspectiveClip p = clip_perspective(h[0], h[1], h[2], near, band, bits);
    if (!p.finite) return void(++f.stats.rejected_non_finite);
    f.stats.clipped_near += p.near_clipped ? 1 : 0;
    f.stats.clipped_guard_band += p.band_clipped ? 1 : 0;
    c = p.c;
    if (c.n == 0) return void(++f.stats.culled_outside);  // behind the near plane, or beyond the band
    if constexpr (sizeof(typename A::E) == 4) c.area2 = 0;
    if constexpr (sizeof(typename A::E) == 4)
      for (int k = 0; k + 2 < c.n; ++k) c.area2 += A::edge(c.p[0], c.p[k + 1], c.p[k + 2]);
  } else if (inside) {
    c.n = 3;
    for (int k = 0; k < 3; ++k) c.p[k] = i64vec2(snap_bits(w[k].x, bits), snap_bits(w[k].y, bits));
    c.area2 = A::edge(c.p[0], c.p[1], c.p[2]);
  } else {
    ++f.stats.clipped_guard_band;
    c = clip_to_band(w[0], w[1], w[2], band, bits);
    if (c.n == 0) return void(++f.stats.culled_outside);  // outside: wholly beyond the band
    if constexpr (sizeof(typename A::E) == 4) c.area2 = 0;
    if constexpr (sizeof(typename A::E) == 4)
      for (int k = 0; k + 2 < c.n; ++k) c.area2 += A::edge(c.p[0], c.p[k + 1], c.p[k + 2]);
  }
  const typename A::E area2 = typename A::E(c.area2);
  if (area2 == 0) return void(++f.stats.culled_degenerate);
  if (area2 < 0) return void(++f.stats.culled_back_facing);
  if (f.mode == Mode::wireframe) {
    for (int e = 0; e < 3; ++e) {
      ClipVertex a = clip_vertex(w[(e + 1) % 3], glm::vec3(0.0f)), b = clip_vertex(w[(e + 2) % 3], glm::vec3(0.0f));
      if (h ? !clip_segment_perspective(h[(e + 1) % 3], h[(e + 2) % 3], near, band, a, b) : !clip_segment_to_band(a, b, band))
        continue;
      plot_line(f, t, int(snap_bits(a.x, bits) >> bits), int(snap_bits(a.y, bits) >> bits),
                int(snap_bits(b.x, bits) >> bits), int(snap_bits(b.y, bits) >> bits));
    }
    return;
  }
  if (inside) return fill_fixed<A>(f, t, c.p, bits, nullptr);
  for (int k = 0; k + 2 < c.n; ++k) {
    const i64vec2 v[3] = {c.p[0], c.p[k + 1], c.p[k + 2]};
    const glm::vec3 source[3] = {c.b[0], c.b[k + 1], c.b[k + 2]};
    fill_fixed<A>(f, t, v, bits, source);
  }
}

// ---- floating point: edge functions on the unsnapped window coordinates ---------------------

}  // namespace

// Pixel centres (i + 0.5) inside [min, max] of the coordinates: for float32 the shared
// float_box_first/last (the gpu's), for float64 the same in double.
template <class T>
void float_variant_box(const T x[3], const T y[3], int width, int height, int& x0, int& x1, int& y0, int& y1) {
  if constexpr (sizeof(T) == 4) {
    x0 = float_box_first(std::min({x[0], x[1], x[2]})), x1 = float_box_last(std::max({x[0], x[1], x[2]}), width);
    y0 = float_box_first(std::min({y[0], y[1], y[2]})), y1 = float_box_last(std::max({y[0], y[1], y[2]}), height);
  } else {
    x0 = first_pixel(std::min({x[0], x[1], x[2]}) - 0.5), x1 = last_pixel(std::max({x[0], x[1], x[2]}) + 0.5, width);
    y0 = first_pixel(std::min({y[0], y[1], y[2]}) - 0.5), y1 = last_pixel(std::max({y[0], y[1], y[2]}) + 0.5, height);
  }
}
template void float_variant_box<float>(const float*, const float*, int, int, int&, int&, int&, int&);
template void float_variant_box<double>(const double*, const double*, int, int, int&, int&, int&, int&);

namespace {

// Top-left rule on unsnapped coordinates, as raster_shared.h's is_top_left.
template <class T>
bool top_left(T ax, T ay, T bx, T by) { return by < ay || (by == ay && bx < ax); }

// The float variants' edge function k (from vertex k+1 to k+2) at (px, py).
template <class T>
T float_edge(const T x[3], const T y[3], int k, T px, T py) {
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  const T l = (x[b] - x[a]) * (py - y[a]);
  const T r = (y[b] - y[a]) * (px - x[a]);
  return T(l - r);
}

template <class T, bool Incremental>
void fill_float(const Frame& f, const Triangle& t, const T x[3], const T y[3], T area2, const glm::vec3* source);

template <class T, bool Incremental>
void draw_float(const Frame& f, const Triangle& t) {
  T x[3], y[3];
  for (int k = 0; k < 3; ++k) x[k] = T(t.w[k].x), y[k] = T(t.w[k].y);
  const T area2 = float_edge(x, y, 2, x[2], y[2]);  // edge 2 runs v0 -> v1; at v2 it is twice the area
  if (area2 == T(0)) return void(++f.stats.culled_degenerate);
  if (!(area2 > T(0))) return void(++f.stats.culled_back_facing);
  if (f.mode == Mode::wireframe) {
    for (int e = 0; e < 3; ++e) {
      ClipVertex a = clip_vertex(t.w[(e + 1) % 3], glm::vec3(0.0f)), b = clip_vertex(t.w[(e + 2) % 3], glm::vec3(0.0f));
      if (!clip_segment_to_band(a, b, GUARD_BAND_PIXELS)) continue;  // only to keep the ends in int range
      plot_line(f, t, int(std::floor(a.x)), int(std::floor(a.y)), int(std::floor(b.x)), int(std::floor(b.y)));
    }
    return;
  }
  fill_float<T, Incremental>(f, t, x, y, area2, nullptr);
}

// A perspective outline as the unsnapped kinds draw it: each edge clipped to the near plane,
// divided, clipped to the band (raster_shared.h's clip_segment_perspective), its ends floored.
void plot_clipped_outline(const Frame& f, const Triangle& t, const glm::vec4 h[3], float near) {
  for (int e = 0; e < 3; ++e) {
    ClipVertex a, b;
    if (!clip_segment_perspective(h[(e + 1) % 3], h[(e + 2) % 3], near, GUARD_BAND_PIXELS, a, b)) continue;
    plot_line(f, t, int(std::floor(a.x)), int(std::floor(a.y)), int(std::floor(b.x)), int(std::floor(b.y)));
  }
}

// Perspective: the near clip and the divide as the contract's (near_clip_divided), then the
// variant's float edges on each fan triangle of the divided, unsnapped polygon; facing from the
// polygon's area (the sum of its fan's), a fan triangle of no positive area skipped; its weights
// map to b / w of the source triangle.
template <class T, bool Incremental>
void draw_float_perspective(const Frame& f, const Triangle& t, const glm::vec4 h[3], float near) {
  bool near_clipped = false, finite = true;
  const ClipPolygon poly = near_clip_divided(h[0], h[1], h[2], near, near_clipped, finite);
  if (!finite) return void(++f.stats.rejected_non_finite);
  f.stats.clipped_near += near_clipped ? 1 : 0;
  if (poly.n == 0) return void(++f.stats.culled_outside);
  // Fan triangle k's coordinates and twice-area in the variant's type.
  auto fan = [&](int k, T x[3], T y[3]) {
    const int c[3] = {0, k, k + 1};
    for (int i = 0; i < 3; ++i) x[i] = T(poly.v[c[i]].x), y[i] = T(poly.v[c[i]].y);
    return float_edge(x, y, 2, x[2], y[2]);
  };
  T area = T(0), x[3], y[3];
  for (int k = 1; k + 1 < poly.n; ++k) area += fan(k, x, y);
  if (area == T(0)) return void(++f.stats.culled_degenerate);
  if (!(area > T(0))) return void(++f.stats.culled_back_facing);
  if (f.mode == Mode::wireframe) return plot_clipped_outline(f, t, h, near);
  for (int k = 1; k + 1 < poly.n; ++k) {
    const T area2 = fan(k, x, y);
    if (!(area2 > T(0))) continue;
    const glm::vec3 source[3] = {poly.v[0].b, poly.v[k].b, poly.v[k + 1].b};
    fill_float<T, Incremental>(f, t, x, y, area2, source);
  }
}

template <class T, bool Incremental>
void fill_float(const Frame& f, const Triangle& t, const T x[3], const T y[3], T area2, const glm::vec3* source) {
  auto edge = [&](int k, T px, T py) { return float_edge(x, y, k, px, py); };
  int x0, x1, y0, y1;
  float_variant_box(x, y, f.fb.width, f.fb.height, x0, x1, y0, y1);
  if (x0 > x1 || y0 > y1) return;
  bool tl[3];
  T step_x[3], step_y[3], row[3];
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    tl[k] = top_left(x[a], y[a], x[b], y[b]);
    step_x[k] = -(y[b] - y[a]);
    step_y[k] = x[b] - x[a];
    row[k] = edge(k, T(x0) + T(0.5), T(y0) + T(0.5));
  }
  // Inside an edge: e > 0, or e == 0 on a top or left edge.
  auto in = [&](T e, int k) { return e > T(0) || (e == T(0) && tl[k]); };
  for (int py = y0; py <= y1; ++py) {
    T e0 = row[0], e1 = row[1], e2 = row[2];
    const T cy = T(py) + T(0.5);
    for (int px = x0; px <= x1; ++px) {
      if constexpr (!Incremental) {
        const T cx = T(px) + T(0.5);
        e0 = edge(0, cx, cy), e1 = edge(1, cx, cy), e2 = edge(2, cx, cy);
      }
      if (in(e0, 0) && in(e1, 1) && in(e2, 2)) {
        glm::vec3 w(float(e0 / area2), float(e1 / area2), float(e2 / area2));
        if (source) w = source_barycentric(source[0], source[1], source[2], w);
        fragment(f, t, px, py, w);
      }
      if constexpr (Incremental) e0 += step_x[0], e1 += step_x[1], e2 += step_x[2];
    }
    if constexpr (Incremental) row[0] += step_y[0], row[1] += step_y[1], row[2] += step_y[2];
  }
}

// ---- exact: exact signs on the unsnapped float32 coordinates, weights in double ------------

void draw_exact(const Frame& f, const Triangle& t) {
  double x[3], y[3];
  for (int k = 0; k < 3; ++k) x[k] = t.w[k].x, y[k] = t.w[k].y;
  auto edge = [&](int k, double px, double py) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    return exact_orient(x[a], y[a], x[b], y[b], px, py);
  };
  const OrientResult area = edge(2, x[2], y[2]);
  if (area.sign == 0) return void(++f.stats.culled_degenerate);
  if (area.sign < 0) return void(++f.stats.culled_back_facing);
  if (f.mode == Mode::wireframe) {
    for (int e = 0; e < 3; ++e) {
      ClipVertex a = clip_vertex(t.w[(e + 1) % 3], glm::vec3(0.0f)), b = clip_vertex(t.w[(e + 2) % 3], glm::vec3(0.0f));
      if (!clip_segment_to_band(a, b, GUARD_BAND_PIXELS)) continue;
      plot_line(f, t, int(std::floor(a.x)), int(std::floor(a.y)), int(std::floor(b.x)), int(std::floor(b.y)));
    }
    return;
  }
  const int x0 = first_pixel(std::min({x[0], x[1], x[2]}) - 0.5), x1 = last_pixel(std::max({x[0], x[1], x[2]}) + 0.5, f.fb.width);
  const int y0 = first_pixel(std::min({y[0], y[1], y[2]}) - 0.5), y1 = last_pixel(std::max({y[0], y[1], y[2]}) + 0.5, f.fb.height);
  bool tl[3];
  for (int k = 0; k < 3; ++k) tl[k] = top_left(x[(k + 1) % 3], y[(k + 1) % 3], x[(k + 2) % 3], y[(k + 2) % 3]);
  for (int py = y0; py <= y1; ++py)
    for (int px = x0; px <= x1; ++px) {
      OrientResult e[3];
      bool in = true;
      for (int k = 0; k < 3 && in; ++k) {
        e[k] = edge(k, px + 0.5, py + 0.5);
        in = e[k].sign > 0 || (e[k].sign == 0 && tl[k]);
      }
      if (!in) continue;
      const double sum = e[0].approx + e[1].approx + e[2].approx;  // twice the area, in double
      fragment_double(f, t, px, py, glm::dvec3(e[0].approx, e[1].approx, e[2].approx) / sum);
    }
}

// ---- homogeneous: 2D homogeneous rasterization (Olano and Greer 1997; raster_shared.h) ------
// h: each vertex's (x w, y w, w); z: its z w. Float32 edge functions evaluated directly at each
// centre, no clip and no divide per vertex; the pixel box from the divided vertices where all are
// in front of the eye, else the whole target.
void draw_homogeneous(const Frame& f, const Triangle& t, const glm::vec4 h4[3], float near) {
  const glm::vec3 h[3] = {glm::vec3(h4[0].x, h4[0].y, h4[0].w), glm::vec3(h4[1].x, h4[1].y, h4[1].w),
                          glm::vec3(h4[2].x, h4[2].y, h4[2].w)};
  const glm::vec3 zw(h4[0].z, h4[1].z, h4[2].z);
  if (!finite_xy(h[0]) || !finite_xy(h[1]) || !finite_xy(h[2]) || !std::isfinite(h[0].z + h[1].z + h[2].z))
    return void(++f.stats.rejected_non_finite);
  const HomogeneousEdges E = homogeneous_edges(h[0], h[1], h[2]);
  if (E.det == 0.0f) return void(++f.stats.culled_degenerate);
  if (!(E.det > 0.0f)) return void(++f.stats.culled_back_facing);  // (or NaN)
  if (f.mode == Mode::wireframe) return plot_clipped_outline(f, t, h4, near);
  const glm::ivec4 box = homogeneous_box(h[0], h[1], h[2], f.fb.width, f.fb.height);
  for (int py = box.y; py <= box.w; ++py)
    for (int px = box.x; px <= box.z; ++px) {
      const float cx = float(px) + 0.5f, cy = float(py) + 0.5f;
      const glm::vec3 e(homogeneous_edge_at(E.e[0], cx, cy), homogeneous_edge_at(E.e[1], cx, cy),
                        homogeneous_edge_at(E.e[2], cx, cy));
      if (!homogeneous_inside(e.x, E.e[0]) || !homogeneous_inside(e.y, E.e[1]) || !homogeneous_inside(e.z, E.e[2])) continue;
      fragment(f, t, px, py, homogeneous_weights(e), homogeneous_depth(e, zw, E.det));
    }
}

// Perspective (docs/perspective.md): the near clip and the divide in float32 as the contract
// writes them (raster_shared.h's near_clip_divided), then coverage decided exactly on the divided
// polygon's fan, weights in double: the fan's weights give b / w, renormalised for the attributes,
// and depth as their dot product with the vertices' z w. No guard band: exact signs need none.
void draw_exact_perspective(const Frame& f, const Triangle& t, const glm::vec4 h[3], float near) {
  bool near_clipped = false, finite = true;
  const ClipPolygon poly = near_clip_divided(h[0], h[1], h[2], near, near_clipped, finite);
  if (!finite) return void(++f.stats.rejected_non_finite);
  f.stats.clipped_near += near_clipped ? 1 : 0;
  if (poly.n == 0) return void(++f.stats.culled_outside);
  auto orient = [&](int a, int b, double px, double py) {
    return exact_orient(poly.v[a].x, poly.v[a].y, poly.v[b].x, poly.v[b].y, px, py);
  };
  double area = 0.0;  // the polygon's twice-area, the sum of its fan's (facing, as the fixed kinds decide it)
  bool any = false;
  for (int k = 1; k + 1 < poly.n; ++k) {
    const OrientResult o = exact_orient(poly.v[0].x, poly.v[0].y, poly.v[k].x, poly.v[k].y, poly.v[k + 1].x, poly.v[k + 1].y);
    area += o.approx, any = any || o.sign != 0;
  }
  if (!any) return void(++f.stats.culled_degenerate);
  if (!(area > 0.0)) return void(++f.stats.culled_back_facing);
  if (f.mode == Mode::wireframe) return plot_clipped_outline(f, t, h, near);
  for (int k = 1; k + 1 < poly.n; ++k) {
    const int c[3] = {0, k, k + 1};
    double x[3], y[3];
    for (int i = 0; i < 3; ++i) x[i] = poly.v[c[i]].x, y[i] = poly.v[c[i]].y;
    if (orient(c[0], c[1], x[2], y[2]).sign <= 0) continue;  // a sliver the float divide inverted
    bool tl[3];
    for (int i = 0; i < 3; ++i) tl[i] = top_left(x[(i + 1) % 3], y[(i + 1) % 3], x[(i + 2) % 3], y[(i + 2) % 3]);
    const int x0 = first_pixel(std::min({x[0], x[1], x[2]}) - 0.5), x1 = last_pixel(std::max({x[0], x[1], x[2]}) + 0.5, f.fb.width);
    const int y0 = first_pixel(std::min({y[0], y[1], y[2]}) - 0.5), y1 = last_pixel(std::max({y[0], y[1], y[2]}) + 0.5, f.fb.height);
    for (int py = y0; py <= y1; ++py)
      for (int px = x0; px <= x1; ++px) {
        OrientResult e[3];
        bool in = true;
        for (int i = 0; i < 3 && in; ++i) {
          e[i] = orient(c[(i + 1) % 3], c[(i + 2) % 3], px + 0.5, py + 0.5);
          in = e[i].sign > 0 || (e[i].sign == 0 && tl[i]);
        }
        if (!in) continue;
        const double sum = e[0].approx + e[1].approx + e[2].approx;
        glm::dvec3 q(0.0);  // b / w at the centre
        for (int i = 0; i < 3; ++i) q += glm::dvec3(poly.v[c[i]].b) * (e[i].approx / sum);
        const double z = q.x * double(h[0].z) + q.y * double(h[1].z) + q.z * double(h[2].z);
        fragment_double(f, t, px, py, q / (q.x + q.y + q.z), z);
      }
  }
}

// A triangle given as homogeneous window coordinates (x w, y w, z w, w): every kind on a
// perspective frame, and homogeneous on both (w = 1 on an orthographic one, `near` 0 there).
void draw_projected(const Frame& f, Triangle& t, const NumericVariant& v, const glm::vec4 h[3], float near) {
  // The clipping kinds interpolate b / w, which shade() renormalises; exact and homogeneous weigh themselves.
  t.a.perspective = v.kind != NumericKind::exact && v.kind != NumericKind::homogeneous;
  switch (v.kind) {
    case NumericKind::fixed: return draw_fixed<Fixed64>(f, t, v.subpixel_bits, v.guard_band_pixels(), h, near);
    case NumericKind::fixed_i32: return draw_fixed<Fixed32>(f, t, v.subpixel_bits, v.guard_band_pixels(), h, near);
    case NumericKind::float32: return draw_float_perspective<float, false>(f, t, h, near);
    case NumericKind::float32_incremental: return draw_float_perspective<float, true>(f, t, h, near);
    case NumericKind::float64: return draw_float_perspective<double, false>(f, t, h, near);
    case NumericKind::homogeneous: return draw_homogeneous(f, t, h, near);
    case NumericKind::exact: return draw_exact_perspective(f, t, h, near);
  }
}

void render(const LoadedScene& loaded, Mode mode, float angle_deg, const NumericVariant& variant, RenderResult& r) {
  const Scene& scene = loaded.scene;
  const auto start = std::chrono::steady_clock::now();
  begin_frame(mode, r);
  RenderStats& s = r.stats;
  s.backend = "cpu:" + variant.name;
  Framebuffer& fb = r.framebuffer;
  clear_framebuffer(scene, fb);
  std::vector<double> depth64;
  if (variant.kind == NumericKind::exact) depth64.assign(fb.depth.size(), 1.0);
  const Frame f{mode, fb, s, &depth64};

  const FrameTransforms frame = frame_transforms(scene);
  std::uint32_t global = 0;
  for (const LoadedObject& object : loaded.objects) {
    const Mesh& mesh = *object.mesh;
    add_object(object, global, r);
    const std::uint32_t wire_colour = pack_rgb(object.desc.diffuse);  // per object, not per triangle
    const ObjectTransforms ot = object_transforms(object.desc, angle_deg, frame, scene.light);
    const std::vector<WindowVertex> vertices = run_vertex_stage(mesh, ot, object.desc.diffuse, scene.light);
    const Texture* texture = mesh.has_uvs ? object.texture.get() : nullptr;
    std::vector<float> ws(mesh.positions.size(), 1.0f);  // each vertex's clip w: 1 when orthographic
    if (frame.perspective)
      for (size_t i = 0; i < ws.size(); ++i) ws[i] = clip_w(ot.model_to_window, mesh.positions[i]);
    for (const glm::uvec3& tri : mesh.triangles) {
      const WindowVertex &v0 = vertices[tri.x], &v1 = vertices[tri.y], &v2 = vertices[tri.z];
      Triangle t{{{&v0, &v1, &v2}, glm::vec3(0.0f), texture}, global++, wire_colour,
                 {v0.window, v1.window, v2.window}};
      if (mode == Mode::faceted || mode == Mode::texture_faceted)
        t.a.faceted = faceted_lambert(ot.to_light_frame, ot.light_position, object.desc.diffuse, scene.light.intensity,
                                      mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z]);
      if (frame.perspective || variant.kind == NumericKind::homogeneous) {
        const glm::vec4 h[3] = {glm::vec4(v0.window, ws[tri.x]), glm::vec4(v1.window, ws[tri.y]), glm::vec4(v2.window, ws[tri.z])};
        draw_projected(f, t, variant, h, frame.perspective ? frame.near : 0.0f);
        continue;
      }
      // non-finite: a window coordinate is NaN or infinite; nothing to draw
      if (!finite_xy(v0.window) || !finite_xy(v1.window) || !finite_xy(v2.window)) {
        ++s.rejected_non_finite;
        continue;
      }
      switch (variant.kind) {
        case NumericKind::fixed: draw_fixed<Fixed64>(f, t, variant.subpixel_bits, variant.guard_band_pixels()); break;
        case NumericKind::fixed_i32: draw_fixed<Fixed32>(f, t, variant.subpixel_bits, variant.guard_band_pixels()); break;
        case NumericKind::float32: draw_float<float, false>(f, t); break;
        case NumericKind::float32_incremental: draw_float<float, true>(f, t); break;
        case NumericKind::float64: draw_float<double, false>(f, t); break;
        case NumericKind::exact: draw_exact(f, t); break;
        case NumericKind::homogeneous: break;  // drawn by draw_projected
      }
    }
  }
  s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void render_cpu_numeric(const LoadedScene& scene, Mode mode, float angle_deg, const NumericVariant& variant,
                        RenderResult& out, const FrameRequest& request) {
  if (variant.is_contract()) return render_cpu(scene, mode, angle_deg, out, request);
  variant.check_frame(scene.scene);
  if (variant.kind == NumericKind::fixed) {  // the production renderer on the variant's grid
    render_cpu(scene, mode, angle_deg, out, request, variant.grid());
    out.stats.backend = "cpu:" + variant.name;
    return;
  }
  render(scene, mode, angle_deg, variant, out);
}

RenderResult render_cpu_numeric(const LoadedScene& scene, Mode mode, float angle_deg, const NumericVariant& variant) {
  RenderResult r;
  render_cpu_numeric(scene, mode, angle_deg, variant, r);
  return r;
}

void render_cpu_fixed_generic(const LoadedScene& scene, Mode mode, float angle_deg, int subpixel_bits, RenderResult& out) {
  NumericVariant v{"fixed" + std::to_string(subpixel_bits), NumericKind::fixed, subpixel_bits};
  render(scene, mode, angle_deg, v, out);
}

}  // namespace ro
