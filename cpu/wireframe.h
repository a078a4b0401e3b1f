// Integer-only Bresenham lines for the wireframe mode.
#pragma once
#include <cstdlib>
#include <utility>

namespace ro {

// Calls plot(x, y) for every pixel of the line from (x0, y0) to (x1, y1), both ends included.
// The line is always walked from the end with the smaller major coordinate, so a line and its
// reverse give the same pixels (a shared triangle edge is drawn identically by both triangles).
template <class Plot>
void bresenham(int x0, int y0, int x1, int y1, Plot&& plot) {
  const bool x_major = std::abs(x1 - x0) >= std::abs(y1 - y0);
  if (x_major ? x0 > x1 : y0 > y1) std::swap(x0, x1), std::swap(y0, y1);
  const int major = x_major ? x1 - x0 : y1 - y0;  // >= 0
  const int minor = std::abs(x_major ? y1 - y0 : x1 - x0);
  const int minor_step = (x_major ? y1 >= y0 : x1 >= x0) ? 1 : -1;
  // err / (2*major) is how far the ideal line passes beyond the midpoint between the two
  // candidate pixels of the next step; the minor coordinate steps when it is positive.
  int err = 2 * minor - major;
  int x = x0, y = y0;
  for (int k = 0; k <= major; ++k) {
    plot(x, y);
    if (err > 0) {
      (x_major ? y : x) += minor_step;
      err -= 2 * major;
    }
    err += 2 * minor;
    (x_major ? x : y) += 1;
  }
}

}  // namespace ro
