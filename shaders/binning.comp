#version 450
#extension GL_GOOGLE_include_directive : require
// Binning: one (triangle, tile) work item per TILE_SIZE^2 screen tile that a kept triangle's
// pixel bounding box touches (each part's box, for a clipped triangle), appended to a bounded
// buffer (common.glsl's bin). Triangles within one tile were binned by setup already.
#include "common.glsl"

void main() {
  const uint t = linear_id();
  if (t >= params.triangle_count) return;
  const uint flags = triangles[t].flags;
  if ((flags & TRIANGLE_KEPT) == 0u || (flags & TRIANGLE_BINNED) != 0u) return;
  if (!CLIPPING || (flags & TRIANGLE_CLIPPED) == 0u) {
    bin(t, triangles[t].min_x, triangles[t].max_x, triangles[t].min_y, triangles[t].max_y);
    return;
  }
  const uint first = triangles[t].clip_first, parts = flags >> TRIANGLE_PARTS_SHIFT;
  if (uint64_t(first) + uint64_t(parts) > uint64_t(params.clip_capacity)) return;  // setup ran out: re-run
  for (uint p = first; p < first + parts; ++p)
    bin(WORK_CLIP_PART | p, clip_parts[p].min_x, clip_parts[p].max_x, clip_parts[p].min_y, clip_parts[p].max_y);
}
