// Edge-function rasterization with incremental stepping over the bounding box: each edge value
// is evaluated once at the box's first pixel centre and then stepped by integer constants.
// In int64 the stepping is exact, so it equals direct evaluation bit for bit.
#pragma once
#include <algorithm>

#include "triangle_setup.h"

namespace ro {

// Calls fragment(x, y, e0, e1, e2) for every covered pixel of rows [y_first, y_last] (clamped to
// the box), in row order (bottom row first). A thread drawing one band of rows starts mid-box:
// the first row's values are evaluated directly there, so they equal the stepped ones exactly.
template <class Fragment>
void rasterize_rows(const TriangleSetup& t, int y_first, int y_last, Fragment&& fragment) {
  const int min_y = std::max(t.min_y, y_first), max_y = std::min(t.max_y, y_last);
  if (t.offscreen() || min_y > max_y) return;
  const i64vec2 first(t.pixel_centre(t.min_x), t.pixel_centre(min_y));
  int64_t row[3], step_x[3], step_y[3];
  for (int i = 0; i < 3; ++i) {
    row[i] = edge_function(t.edge_start(i), t.edge_end(i), first);
    step_x[i] = t.step_x(i);
    step_y[i] = t.step_y(i);
  }
  for (int y = min_y; y <= max_y; ++y) {
    int64_t e0 = row[0], e1 = row[1], e2 = row[2];
    for (int x = t.min_x; x <= t.max_x; ++x) {
      if (e0 >= t.bias[0] && e1 >= t.bias[1] && e2 >= t.bias[2]) fragment(x, y, e0, e1, e2);
      e0 += step_x[0], e1 += step_x[1], e2 += step_x[2];
    }
    row[0] += step_y[0], row[1] += step_y[1], row[2] += step_y[2];
  }
}

// Every covered pixel of the box.
template <class Fragment>
void rasterize(const TriangleSetup& t, Fragment&& fragment) {
  rasterize_rows(t, t.min_y, t.max_y, fragment);
}

}  // namespace ro
