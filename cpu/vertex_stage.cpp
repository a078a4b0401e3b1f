#include "vertex_stage.h"

#include "raster_shared.h"

namespace ro {

std::vector<WindowVertex> run_vertex_stage(const Mesh& mesh, const ObjectTransforms& t,
                                           const glm::vec3& diffuse, const Light& light, bool lighting, bool uvs) {
  std::vector<WindowVertex> out(mesh.positions.size());
  run_vertex_stage(mesh, t, diffuse, light, lighting, uvs, 0, out.size(), out.data());
  return out;
}

void run_vertex_stage(const Mesh& mesh, const ObjectTransforms& t, const glm::vec3& diffuse, const Light& light,
                      bool lighting, bool uvs, size_t first, size_t last, WindowVertex* out) {
  for (size_t i = first; i < last; ++i) {
    out[i].window = transform_point(t.model_to_window, mesh.positions[i]);
    if (lighting)
      out[i].colour = vertex_lambert(t.to_light_frame, t.normal_to_light_frame, t.light_position, diffuse,
                                     light.intensity, mesh.positions[i], mesh.normals[i]);
    if (uvs) out[i].uv = mesh.uvs[i];
  }
}

}  // namespace ro
