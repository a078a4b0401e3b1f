#include "variant_coverage.h"

#include <algorithm>
#include <cmath>

#include "exact_orient.h"
#include "raster_shared.h"
#include "variant_renderer.h"

namespace ro {
namespace {

// int64, or 32-bit products that wrap (fixed4-i32): as variant_renderer.cpp's Fixed64/Fixed32.
int64_t fixed_edge(i64vec2 a, i64vec2 b, i64vec2 p, bool wrap) {
  if (!wrap) return edge_function(a, b, p);
  const std::uint32_t l = std::uint32_t(b.x - a.x) * std::uint32_t(p.y - a.y);
  const std::uint32_t r = std::uint32_t(b.y - a.y) * std::uint32_t(p.x - a.x);
  return std::int32_t(l - r);
}

bool fixed_part_covers(const i64vec2 v[3], int bits, bool wrap, int width, int height, int px, int py) {
  if (fixed_edge(v[0], v[1], v[2], wrap) <= 0) return false;
  const int64_t lo_x = std::max<int64_t>(std::min({v[0].x, v[1].x, v[2].x}) >> bits, 0);
  const int64_t lo_y = std::max<int64_t>(std::min({v[0].y, v[1].y, v[2].y}) >> bits, 0);
  const int64_t hi_x = std::min<int64_t>(std::max({v[0].x, v[1].x, v[2].x}) >> bits, width - 1);
  const int64_t hi_y = std::min<int64_t>(std::max({v[0].y, v[1].y, v[2].y}) >> bits, height - 1);
  if (px < lo_x || px > hi_x || py < lo_y || py > hi_y) return false;  // never visited
  const int64_t half = int64_t(1) << (bits - 1);
  const i64vec2 c((int64_t(px) << bits) + half, (int64_t(py) << bits) + half);
  for (int k = 0; k < 3; ++k) {
    const i64vec2 a = v[(k + 1) % 3], b = v[(k + 2) % 3];
    // Stepping in wrapping arithmetic equals direct evaluation modulo 2^32, so direct is exact here.
    if (fixed_edge(a, b, c, wrap) < edge_bias(a, b)) return false;
  }
  return true;
}

bool fixed_covers(const NumericVariant& v, const glm::vec3 w[3], int width, int height, int px, int py) {
  const int bits = v.subpixel_bits;
  const float band = v.guard_band_pixels();
  const bool wrap = v.kind == NumericKind::fixed_i32;
  bool inside = true;
  for (int k = 0; k < 3; ++k) inside = inside && std::fabs(w[k].x) <= band && std::fabs(w[k].y) <= band;
  if (inside) {
    const i64vec2 s[3] = {{snap_bits(w[0].x, bits), snap_bits(w[0].y, bits)},
                          {snap_bits(w[1].x, bits), snap_bits(w[1].y, bits)},
                          {snap_bits(w[2].x, bits), snap_bits(w[2].y, bits)}};
    return fixed_part_covers(s, bits, wrap, width, height, px, py);
  }
  const ClippedTriangle c = clip_to_band(w[0], w[1], w[2], band, bits);
  int64_t area2 = 0;
  for (int k = 0; k + 2 < c.n; ++k) area2 += fixed_edge(c.p[0], c.p[k + 1], c.p[k + 2], wrap);
  if (wrap) area2 = std::int32_t(std::uint32_t(area2));
  if (c.n == 0 || area2 <= 0) return false;
  for (int k = 0; k + 2 < c.n; ++k) {
    const i64vec2 part[3] = {c.p[0], c.p[k + 1], c.p[k + 2]};
    if (fixed_part_covers(part, bits, wrap, width, height, px, py)) return true;
  }
  return false;
}

template <class T>
bool float_covers(const glm::vec3 w[3], bool incremental, int width, int height, int px, int py) {
  T x[3], y[3];
  for (int k = 0; k < 3; ++k) x[k] = T(w[k].x), y[k] = T(w[k].y);
  auto edge = [&](int k, T qx, T qy) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    const T l = (x[b] - x[a]) * (qy - y[a]);
    const T r = (y[b] - y[a]) * (qx - x[a]);
    return T(l - r);
  };
  if (!(edge(2, x[2], y[2]) > T(0))) return false;
  // The renderer's box (variant_renderer.cpp draw_float), and its stepping order from its corner.
  int x0, x1, y0, y1;
  float_variant_box(x, y, width, height, x0, x1, y0, y1);
  if (px < x0 || px > x1 || py < y0 || py > y1) return false;
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    T e;
    if (!incremental) {
      e = edge(k, T(px) + T(0.5), T(py) + T(0.5));
    } else {
      T row = edge(k, T(x0) + T(0.5), T(y0) + T(0.5));
      for (int r = y0; r < py; ++r) row += x[b] - x[a];
      e = row;
      for (int c = x0; c < px; ++c) e += -(y[b] - y[a]);
    }
    const bool top_left = y[b] < y[a] || (y[b] == y[a] && x[b] < x[a]);
    if (!(e > T(0) || (e == T(0) && top_left))) return false;
  }
  return true;
}

bool exact_covers(const glm::vec3 w[3], int px, int py) {
  auto edge = [&](int k, double qx, double qy) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    return exact_orient(w[a].x, w[a].y, w[b].x, w[b].y, qx, qy).sign;
  };
  if (edge(2, w[2].x, w[2].y) <= 0) return false;
  for (int k = 0; k < 3; ++k) {
    const glm::vec3 a = w[(k + 1) % 3], b = w[(k + 2) % 3];
    const int e = edge(k, px + 0.5, py + 0.5);
    const bool top_left = b.y < a.y || (b.y == a.y && b.x < a.x);
    if (!(e > 0 || (e == 0 && top_left))) return false;
  }
  return true;
}

// The homogeneous variant on an orthographic frame (w = 1), as variant_renderer.cpp's draw_homogeneous.
bool homogeneous_covers(const glm::vec3 w[3], int px, int py) {
  const HomogeneousEdges E = homogeneous_edges(glm::vec3(w[0].x, w[0].y, 1.0f), glm::vec3(w[1].x, w[1].y, 1.0f),
                                               glm::vec3(w[2].x, w[2].y, 1.0f));
  if (!(E.det > 0.0f)) return false;
  const float cx = float(px) + 0.5f, cy = float(py) + 0.5f;
  for (int k = 0; k < 3; ++k)
    if (!homogeneous_inside(homogeneous_edge_at(E.e[k], cx, cy), E.e[k])) return false;
  return true;
}

}  // namespace

bool variant_covers(const NumericVariant& v, const glm::vec3 w[3], int width, int height, int px, int py) {
  if (px < 0 || py < 0 || px >= width || py >= height) return false;
  switch (v.kind) {
    case NumericKind::fixed:
    case NumericKind::fixed_i32: return fixed_covers(v, w, width, height, px, py);
    case NumericKind::float32: return float_covers<float>(w, false, width, height, px, py);
    case NumericKind::float32_incremental: return float_covers<float>(w, true, width, height, px, py);
    case NumericKind::float64: return float_covers<double>(w, false, width, height, px, py);
    case NumericKind::exact: return exact_covers(w, px, py);
    case NumericKind::homogeneous: return homogeneous_covers(w, px, py);
  }
  return false;
}

}  // namespace ro
