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
};

// A wireframe outline: the line between two end pixels' centres, drawn for `winner`'s triangle.
struct GeometrySegment {
  std::int64_t winner = -1;
  glm::dvec2 a, b;  // end pixel centres
  std::uint32_t colour = 0;  // RGBA8 as the framebuffer holds it
};

struct FrameGeometry {
  int width = 0, height = 0;
  Mode mode = Mode::depth;
  std::vector<GeometryTriangle> triangles;  // every finite, front-facing-or-not source triangle
  std::vector<GeometrySegment> segments;    // wireframe only
};

}  // namespace ro
