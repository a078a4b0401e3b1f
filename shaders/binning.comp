#version 450
#extension GL_GOOGLE_include_directive : require
// Binning: one (triangle, tile) work item per TILE_SIZE^2 screen tile that a kept triangle's
// pixel bounding box touches, appended to a bounded buffer. The counter counts every item
// wanted, also those beyond the capacity; the host then grows the buffer and runs again.
#include "common.glsl"

void main() {
  const uint t = linear_id();
  if (t >= params.triangle_count) return;
  if ((triangles[t].flags & TRIANGLE_KEPT) == 0u) return;
  const int min_x = triangles[t].min_x, max_x = triangles[t].max_x;
  const int min_y = triangles[t].min_y, max_y = triangles[t].max_y;
  if (min_x > max_x || min_y > max_y) return;  // outside: no pixel centre on screen
  const int tx0 = min_x >> TILE_SHIFT, tx1 = max_x >> TILE_SHIFT;
  const int ty0 = min_y >> TILE_SHIFT, ty1 = max_y >> TILE_SHIFT;
  const uint nx = uint(tx1 - tx0 + 1);
  const uint n = nx * uint(ty1 - ty0 + 1);  // <= (16384 / 16)^2 = 2^20
  const uint64_t base = atomicAdd(counters[COUNTER_WORK_ITEMS], uint64_t(n));
  if (base >= uint64_t(params.work_capacity)) return;
  const uint room = uint(min(uint64_t(n), uint64_t(params.work_capacity) - base));
  for (uint k = 0u; k < room; ++k) {
    const uint item = uint(base) + k;
    const uint tx = uint(tx0) + k % nx, ty = uint(ty0) + k / nx;
    work[2u * item] = t;
    work[2u * item + 1u] = (ty << 16) | tx;
  }
}
