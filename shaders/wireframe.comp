#version 450
#extension GL_GOOGLE_include_directive : require
// Wireframe (cpu/wireframe.h, cpu/renderer.cpp draw_outline): one thread per edge of a kept
// triangle walks the same integer Bresenham line. Where outlines cross, the id buffer keeps the
// smallest global index (atomicMin); the colour is the CPU's last writer, the largest index
// (atomicMax into wire_last), resolved to its object's colour in shading.comp. No depth test.
#include "common.glsl"

void plot(int x, int y, uint t) {
  if (x < 0 || y < 0 || x >= int(params.width) || y >= int(params.height)) return;
  const uint p = uint(y) * params.width + uint(x);
  atomicMin(id_out[p], t);
  atomicMax(wire_last[p], t);
}

// cpu/wireframe.h's bresenham, statement for statement: walked from the end with the smaller
// major coordinate, so a shared edge gives the same pixels from both triangles.
void bresenham(int x0, int y0, int x1, int y1, uint t) {
  const bool x_major = abs(x1 - x0) >= abs(y1 - y0);
  if (x_major ? x0 > x1 : y0 > y1) {
    const int sx = x0, sy = y0;
    x0 = x1, y0 = y1, x1 = sx, y1 = sy;
  }
  const int major = x_major ? x1 - x0 : y1 - y0;  // >= 0
  const int minor = abs(x_major ? y1 - y0 : x1 - x0);
  const int minor_step = (x_major ? y1 >= y0 : x1 >= x0) ? 1 : -1;
  int err = 2 * minor - major;
  int x = x0, y = y0;
  for (int k = 0; k <= major; ++k) {
    plot(x, y, t);
    if (err > 0) {
      if (x_major) y += minor_step; else x += minor_step;
      err -= 2 * major;
    }
    err += 2 * minor;
    if (x_major) x += 1; else y += 1;
  }
}

void main() {
  const uint i = linear_id();
  if (i >= 3u * params.triangle_count) return;
  const uint t = i / 3u;
  const int e = int(i % 3u);
  if ((triangles[t].flags & TRIANGLE_KEPT) == 0u) return;
  const int s = (e + 1) % 3, f = (e + 2) % 3;  // edge e runs from vertex e+1 to vertex e+2
  bresenham(int(triangles[t].x[s] >> SUBPIXEL_BITS), int(triangles[t].y[s] >> SUBPIXEL_BITS),
            int(triangles[t].x[f] >> SUBPIXEL_BITS), int(triangles[t].y[f] >> SUBPIXEL_BITS), t);
}
