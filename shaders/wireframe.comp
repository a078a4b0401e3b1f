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

// cpu/wireframe.h's bresenham: raster_shared.h's LineWalk, from the end with the smaller major
// coordinate, so a shared edge gives the same pixels from both triangles.
void bresenham(int x0, int y0, int x1, int y1, uint t) {
  LineWalk l = line_begin(x0, y0, x1, y1);
  for (int k = 0; k < l.steps; ++k) {
    plot(l.x, l.y, t);
    line_advance(l);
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
