#version 450
#extension GL_GOOGLE_include_directive : require
// Binning: one (triangle, tile) work item per TILE_SIZE^2 screen tile that a kept triangle's
// pixel bounding box touches (each part's box, for a clipped triangle), appended to a bounded
// buffer. The counter counts every item wanted, also those beyond the capacity; the host then
// grows the buffer and runs again.
#include "common.glsl"
#include "binning.glsl"

void main() {
  const uint t = linear_id();
  if (t >= params.triangle_count) return;
  const uvec4 word = triangle_flags_word(t);
  if ((word.x & TRIANGLE_KEPT) == 0u) return;
  bin_triangle(t, word.x, word.y, triangle_box(t), 1u);  // (split tiles bin in setup)
}
