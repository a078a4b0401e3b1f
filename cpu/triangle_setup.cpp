#include "triangle_setup.h"

#include <algorithm>
#include <cmath>

namespace ro {
namespace {

bool inside_guard_band(glm::vec3 w) {
  return std::fabs(w.x) <= GUARD_BAND_PIXELS && std::fabs(w.y) <= GUARD_BAND_PIXELS;  // false for NaN
}

}  // namespace

Cull setup_triangle(glm::vec3 w0, glm::vec3 w1, glm::vec3 w2, int width, int height, TriangleSetup& t) {
  // outside: beyond the guard band the edge products could overflow int64
  if (!inside_guard_band(w0) || !inside_guard_band(w1) || !inside_guard_band(w2)) return Cull::guard_band;
  const glm::vec3 w[3] = {w0, w1, w2};
  for (int i = 0; i < 3; ++i) t.v[i] = i64vec2(snap(w[i].x), snap(w[i].y));
  t.area2 = edge_function(t.v[0], t.v[1], t.v[2]);
  if (t.area2 == 0) return Cull::degenerate;  // degenerate: zero area after snapping
  if (t.area2 < 0) return Cull::back_facing;  // back-facing: clockwise on screen
  for (int i = 0; i < 3; ++i) t.bias[i] = edge_bias(t.edge_start(i), t.edge_end(i));
  // Pixel i's centre is (i + 1/2) * ONE, so pixels below X >> S have centres left of X: the
  // box from (min X) >> S to (max X) >> S holds every centre the triangle can cover.
  const int64_t lo_x = std::min({t.v[0].x, t.v[1].x, t.v[2].x}) >> SUBPIXEL_BITS;
  const int64_t hi_x = std::max({t.v[0].x, t.v[1].x, t.v[2].x}) >> SUBPIXEL_BITS;
  const int64_t lo_y = std::min({t.v[0].y, t.v[1].y, t.v[2].y}) >> SUBPIXEL_BITS;
  const int64_t hi_y = std::max({t.v[0].y, t.v[1].y, t.v[2].y}) >> SUBPIXEL_BITS;
  t.min_x = int(std::max<int64_t>(lo_x, 0));
  t.min_y = int(std::max<int64_t>(lo_y, 0));
  t.max_x = int(std::min<int64_t>(hi_x, width - 1));
  t.max_y = int(std::min<int64_t>(hi_y, height - 1));
  return Cull::kept;
}

int64_t edge_at(const TriangleSetup& t, int i, int x, int y) {
  return edge_function(t.edge_start(i), t.edge_end(i), i64vec2(pixel_centre(x), pixel_centre(y)));
}

}  // namespace ro
