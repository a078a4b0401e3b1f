#include "triangle_setup.h"

namespace ro {

Cull setup_triangle(glm::vec3 w0, glm::vec3 w1, glm::vec3 w2, int width, int height, TriangleSetup& t) {
  // outside: beyond the guard band the edge products could overflow int64
  if (!inside_guard_band(w0) || !inside_guard_band(w1) || !inside_guard_band(w2)) return Cull::guard_band;
  const glm::vec3 w[3] = {w0, w1, w2};
  for (int i = 0; i < 3; ++i) t.v[i] = i64vec2(snap(w[i].x), snap(w[i].y));
  t.area2 = edge_function(t.v[0], t.v[1], t.v[2]);
  if (t.area2 == 0) return Cull::degenerate;  // degenerate: zero area after snapping
  if (t.area2 < 0) return Cull::back_facing;  // back-facing: clockwise on screen
  for (int i = 0; i < 3; ++i) t.bias[i] = edge_bias(t.edge_start(i), t.edge_end(i));
  t.min_x = box_first(t.v[0].x, t.v[1].x, t.v[2].x);
  t.min_y = box_first(t.v[0].y, t.v[1].y, t.v[2].y);
  t.max_x = box_last(t.v[0].x, t.v[1].x, t.v[2].x, width);
  t.max_y = box_last(t.v[0].y, t.v[1].y, t.v[2].y, height);
  return Cull::kept;
}

int64_t edge_at(const TriangleSetup& t, int i, int x, int y) {
  return edge_function(t.edge_start(i), t.edge_end(i), i64vec2(pixel_centre(x), pixel_centre(y)));
}

}  // namespace ro
