// The frame after the vertex stage, as the verdicts read it: every triangle's window position,
// depth and attributes before snapping, and the wireframe's outline segments. Built from the
// scene by the caller (cpu/verdict_input.h), so compare/ imports no backend (DESIGN.md).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "mode.h"
#include "texture.h"

namespace ro {

// A triangle as drawn: the source triangle itself (orthographic), or one part of its fan after
// the near-plane clip and the divide (perspective). Attributes are the source triangle's;
// `q[k]` are the source weights at vertex k (b / w after the divide, renormalised at a sample).
struct GeometryTriangle {
  std::int64_t winner = -1;      // (object id << 32) | triangle index: the id buffers' value
  glm::dvec2 p[3];               // window x, y (y up, pixels), float32 values
  glm::dvec3 q[3];               // source weights at each vertex (identity when not clipped)
  glm::dvec3 z;                  // per source vertex: window z (orthographic) or z w (perspective)
  glm::vec3 colour[3];           // per source vertex: Gouraud colour
  glm::vec2 uv[3];               // per source vertex
  glm::vec3 faceted{0.0f};       // per triangle
  const Texture* texture = nullptr;  // null: white texels
  bool perspective = false;      // weights renormalised at a sample (perspective-correct)
  bool cut = false;              // some vertex was made by the near-plane clip
  // Wholly behind the near plane (the contract draws nothing) but within float32 rounding of
  // it: the divided, unclipped triangle, and how far behind its farthest vertex is (relative:
  // (near - w) / near); the rules allow a test to draw it (docs/verdicts.md, "perspective").
  bool beyond_near = false;
  double near_margin = 0.0;
};

// A wireframe outline of `winner`'s triangle: its ends before snapping (clipped where the
// triangle was). The contract draws it between the centres of the pixels holding the snapped ends.
struct GeometrySegment {
  std::int64_t winner = -1;
  glm::dvec2 a, b;  // window x, y, pixels
  std::uint32_t colour = 0;  // RGBA8 as the framebuffer holds it
  // The contract culled the triangle as back-facing or degenerate: it is outlined only where
  // another snapping can make it front-facing (and a kept one may be culled under another). Its
  // twice-signed area and the sum of its edges' |dx| + |dy| (pixels), unsnapped, decide that.
  bool culled = false;
  double area2 = 0.0, edge_sum = 0.0;
  bool cut = false;  // an end was made by a clip (near plane or guard band): it carries the clip's rounding
};

struct FrameGeometry {
  int width = 0, height = 0;
  Mode mode = Mode::depth;
  std::uint32_t background = 0xff000000u;   // RGBA8 of the clear colour
  std::vector<GeometryTriangle> triangles;  // every finite, front-facing-or-not source triangle
  std::vector<GeometrySegment> segments;    // wireframe only
};

}  // namespace ro
