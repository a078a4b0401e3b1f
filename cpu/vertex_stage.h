// Vertex stage: model frame -> window coordinates, and the Gouraud colour of each vertex.
#pragma once
#include <vector>

#include "scene.h"
#include "transforms.h"

namespace ro {

struct WindowVertex {
  glm::vec3 window;  // x, y in pixels (y up), z in [0,1] inside the near/far planes
  glm::vec3 colour;  // Lambert at the vertex (vertex normal)
  glm::vec2 uv;
};

// `lighting` false: colours are left zero (no mode reads them); `uvs` false: likewise.
std::vector<WindowVertex> run_vertex_stage(const Mesh& mesh, const ObjectTransforms& transforms,
                                           const glm::vec3& diffuse, const Light& light, bool lighting = true,
                                           bool uvs = true);
// Vertices [first, last) only, into out[first, last) (the threads split a mesh this way).
void run_vertex_stage(const Mesh& mesh, const ObjectTransforms& transforms, const glm::vec3& diffuse,
                      const Light& light, bool lighting, bool uvs, size_t first, size_t last, WindowVertex* out);

}  // namespace ro
