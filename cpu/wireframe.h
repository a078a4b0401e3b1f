// Integer-only Bresenham lines for the wireframe mode.
#pragma once
#include "raster_shared.h"

namespace ro {

// Calls plot(x, y) for every pixel of the line from (x0, y0) to (x1, y1), both ends included,
// in the order of raster_shared.h's LineWalk (shared with shaders/wireframe.comp).
template <class Plot>
void bresenham(int x0, int y0, int x1, int y1, Plot&& plot) {
  LineWalk l = line_begin(x0, y0, x1, y1);
  for (int k = 0; k < l.steps; ++k, line_advance(l)) plot(l.x, l.y);
}

// The same line's pixels whose major coordinate lies on a width x height target (the others are
// never plotted), without walking the rest (line_clip_major).
template <class Plot>
void bresenham_on_target(int x0, int y0, int x1, int y1, int width, int height, Plot&& plot) {
  LineWalk l = line_begin(x0, y0, x1, y1);
  line_clip_major(l, width, height);
  for (int k = 0; k < l.steps; ++k, line_advance(l)) plot(l.x, l.y);
}

}  // namespace ro
