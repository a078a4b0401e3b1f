// Triangle setup: snap to fixed point, cull, and prepare the edge functions and bounding box;
// a triangle crossing the guard band is clipped to it first (raster_shared.h).
#pragma once
#include <glm/glm.hpp>

#include "fixed_grid.h"

namespace ro {

// `clip`: a vertex is beyond the guard band (finite): call setup_clipped.
enum class Cull { kept, clip, non_finite, outside, degenerate, back_facing };

struct TriangleSetup {
  i64vec2 v[3];         // snapped window positions, `bits` fraction bits
  int64_t area2 = 0;    // twice the signed area in fixed units^2; > 0 for kept triangles
  int64_t bias[3]{};    // edge i (opposite vertex i) covers a sample when e_i >= bias[i]
  int min_x = 0, min_y = 0, max_x = -1, max_y = -1;  // pixel bounding box clamped to the target
  int bits = SUBPIXEL_BITS;  // the grid's subpixel bits (fixed_grid.h)
  bool offscreen() const { return min_x > max_x || min_y > max_y; }
  // Edge i runs from v[i+1] to v[i+2] (indices mod 3), so e_i is the weight of vertex i.
  i64vec2 edge_start(int i) const { return v[(i + 1) % 3]; }
  i64vec2 edge_end(int i) const { return v[(i + 2) % 3]; }
  // Pixel i's centre in fixed units; how edge i changes a pixel right (x) and a pixel up (y).
  int64_t pixel_centre(int i) const { return pixel_centre_bits(i, bits); }
  int64_t step_x(int i) const { return -(edge_end(i).y - edge_start(i).y) * (int64_t(1) << bits); }
  int64_t step_y(int i) const { return (edge_end(i).x - edge_start(i).x) * (int64_t(1) << bits); }
};

// A triangle clipped to the guard band: the fan triangles of its snapped polygon with positive
// area (in fan order), each with its index k in the fan and the source triangle's weights at its
// three vertices.
struct ClippedSetup {
  int count = 0;
  TriangleSetup part[CLIP_MAX_TRIANGLES];
  int fan_index[CLIP_MAX_TRIANGLES];
  glm::vec3 source_weights[CLIP_MAX_TRIANGLES][3];
};

// Culls in a fixed order (non-finite, beyond the guard band, degenerate, back-facing); `out` is
// complete only when the result is Cull::kept. Returns Cull::clip for a finite triangle with a
// vertex beyond the guard band. Snapped to `grid`: the contract's, or a numeric variant's.
Cull setup_triangle(glm::vec3 w0, glm::vec3 w1, glm::vec3 w2, int width, int height, TriangleSetup& out,
                    const FixedGrid& grid = {});

// For Cull::clip: clips to the grid's guard band; facing and degeneracy are decided on the
// snapped polygon's area, Cull::outside when nothing is left.
Cull setup_clipped(glm::vec3 w0, glm::vec3 w1, glm::vec3 w2, int width, int height, ClippedSetup& out,
                   const FixedGrid& grid = {});

// Perspective (docs/perspective.md): h0..h2 are homogeneous window coordinates (x w, y w, z w, w).
// Clipped to the near plane w >= near, divided and clipped to the grid's band (raster_shared.h's
// clip_perspective), every kept triangle as fan parts whose weights are b / w. `near_clipped` and
// `band_clipped` say which clips cut it (the caller counts them).
Cull setup_perspective(glm::vec4 h0, glm::vec4 h1, glm::vec4 h2, float near, int width, int height, ClippedSetup& out,
                       bool& near_clipped, bool& band_clipped, const FixedGrid& grid = {});

// Narrows a kept triangle's pixel box to the pixels whose centres lie within its snapped
// vertices' bounding box; false when none does (then it covers no centre: a sub-pixel triangle
// between centres). The pixels left out could never be covered, so the frame is the same bits.
bool narrow_to_centres(TriangleSetup& t);

// Direct evaluation of edge i at pixel (x, y)'s centre (the tests compare it with stepping).
int64_t edge_at(const TriangleSetup& t, int i, int x, int y);

}  // namespace ro
