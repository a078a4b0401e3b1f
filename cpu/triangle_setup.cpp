#include "triangle_setup.h"

#include <algorithm>

namespace ro {
namespace {

// Biases and bounding box (on the grid's bits) of a triangle whose snapped vertices and positive
// area are set.
void finish_setup(int width, int height, int bits, TriangleSetup& t) {
  for (int i = 0; i < 3; ++i) t.bias[i] = edge_bias(t.edge_start(i), t.edge_end(i));
  t.bits = bits;
  t.min_x = box_first_bits(t.v[0].x, t.v[1].x, t.v[2].x, bits);
  t.min_y = box_first_bits(t.v[0].y, t.v[1].y, t.v[2].y, bits);
  t.max_x = box_last_bits(t.v[0].x, t.v[1].x, t.v[2].x, width, bits);
  t.max_y = box_last_bits(t.v[0].y, t.v[1].y, t.v[2].y, height, bits);
}

}  // namespace

Cull setup_triangle(glm::vec3 w0, glm::vec3 w1, glm::vec3 w2, int width, int height, TriangleSetup& t,
                    const FixedGrid& grid) {
  // non-finite: a window coordinate is NaN or infinite (an overflowing transform); nothing to draw
  if (!finite_xy(w0) || !finite_xy(w1) || !finite_xy(w2)) return Cull::non_finite;
  // clip: beyond the guard band the edge products could overflow int64
  if (!grid.inside(w0) || !grid.inside(w1) || !grid.inside(w2)) return Cull::clip;
  const glm::vec3 w[3] = {w0, w1, w2};
  for (int i = 0; i < 3; ++i) t.v[i] = grid.snap(glm::vec2(w[i]));
  t.area2 = edge_function(t.v[0], t.v[1], t.v[2]);
  if (t.area2 == 0) return Cull::degenerate;  // degenerate: zero area after snapping
  if (t.area2 < 0) return Cull::back_facing;  // back-facing: clockwise on screen
  finish_setup(width, height, grid.bits, t);
  return Cull::kept;
}

// The fan parts of a clipped polygon, culled on its area.
static Cull fan_parts(const ClippedTriangle& c, int width, int height, ClippedSetup& out, const FixedGrid& grid) {
  out.count = 0;
  if (c.n == 0) return Cull::outside;         // outside: wholly beyond the guard band
  if (c.area2 == 0) return Cull::degenerate;  // degenerate: zero area after snapping
  if (c.area2 < 0) return Cull::back_facing;  // back-facing: clockwise on screen
  for (int k = 0; k + 2 < c.n; ++k) {
    TriangleSetup& t = out.part[out.count];
    for (int corner = 0; corner < 3; ++corner) t.v[corner] = c.p[fan_vertex(k, corner)];
    t.area2 = edge_function(t.v[0], t.v[1], t.v[2]);
    // A fan triangle that snapping made empty or inverted is a sliver of under a subpixel: skipped.
    if (t.area2 <= 0) continue;
    finish_setup(width, height, grid.bits, t);
    out.fan_index[out.count] = k;
    for (int corner = 0; corner < 3; ++corner) out.source_weights[out.count][corner] = c.b[fan_vertex(k, corner)];
    ++out.count;
  }
  return Cull::kept;
}

Cull setup_clipped(glm::vec3 w0, glm::vec3 w1, glm::vec3 w2, int width, int height, ClippedSetup& out,
                   const FixedGrid& grid) {
  return fan_parts(clip_to_band(w0, w1, w2, grid.band, grid.bits), width, height, out, grid);
}

Cull setup_perspective(glm::vec4 h0, glm::vec4 h1, glm::vec4 h2, float near, int width, int height, ClippedSetup& out,
                       bool& near_clipped, bool& band_clipped, const FixedGrid& grid) {
  out.count = 0;
  near_clipped = band_clipped = false;
  const PerspectiveClip p = clip_perspective(h0, h1, h2, near, grid.band, grid.bits);
  if (!p.finite) return Cull::non_finite;  // NaN or infinite coordinates, or a divide that overflows
  near_clipped = p.near_clipped, band_clipped = p.band_clipped;
  return fan_parts(p.c, width, height, out, grid);
}

bool narrow_to_centres(TriangleSetup& t) {
  const int64_t one = int64_t(1) << t.bits, half = one >> 1;
  // Pixel i's centre i one + half is >= lo from i = ceil((lo - half) / one), <= hi up to floor((hi - half) / one)
  // (arithmetic shifts: floor for negative values too).
  auto first = [&](int64_t lo) { return (lo - half + one - 1) >> t.bits; };
  auto last = [&](int64_t hi) { return (hi - half) >> t.bits; };
  const int64_t x0 = std::max<int64_t>(t.min_x, first(std::min({t.v[0].x, t.v[1].x, t.v[2].x})));
  const int64_t x1 = std::min<int64_t>(t.max_x, last(std::max({t.v[0].x, t.v[1].x, t.v[2].x})));
  const int64_t y0 = std::max<int64_t>(t.min_y, first(std::min({t.v[0].y, t.v[1].y, t.v[2].y})));
  const int64_t y1 = std::min<int64_t>(t.max_y, last(std::max({t.v[0].y, t.v[1].y, t.v[2].y})));
  if (x0 > x1 || y0 > y1) return false;
  t.min_x = int(x0), t.max_x = int(x1), t.min_y = int(y0), t.max_y = int(y1);
  return true;
}

int64_t edge_at(const TriangleSetup& t, int i, int x, int y) {
  return edge_function(t.edge_start(i), t.edge_end(i), i64vec2(t.pixel_centre(x), t.pixel_centre(y)));
}

}  // namespace ro
