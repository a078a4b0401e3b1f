// The scene in the compute backend's input layout: vertices and triangles of every object
// concatenated in draw order (global triangle index = position in this order, as on the cpu),
// each texture packed once; and each frame's per-object transforms and light (GpuObject).
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "frame_result.h"
#include "gpu_layout.h"
#include "scene.h"

namespace ro::gpu {

// Where an object's vertices, triangles and texels sit in the concatenated arrays.
struct Placement {
  std::uint32_t first_vertex, vertex_count, first_triangle, triangle_count;
  std::uint32_t texel_offset = 0, texture_width = 0, texture_height = 0;  // width 0: no texture
};

// It depends only on the meshes and textures, so it is built and uploaded when they change, not
// every frame; `meshes` and `textures` keep them alive, so comparing pointers is safe.
struct SceneGeometry {
  std::vector<std::shared_ptr<const Mesh>> meshes;
  std::vector<std::shared_ptr<const Texture>> textures;  // null where the object draws untextured
  std::vector<Placement> placements;
  std::vector<float> positions, normals, uvs;
  std::vector<std::uint32_t> indices, texels;

  bool holds(const LoadedScene& loaded) const;
  std::uint32_t vertex_count() const { return std::uint32_t(positions.size() / 3); }
  std::uint32_t triangle_count() const { return std::uint32_t(indices.size() / 3); }
};

// Throws DeviceError where the scene exceeds the backend's 32-bit indices.
SceneGeometry flatten_geometry(const LoadedScene& loaded);

// Each object's transforms and light at this angle; adds the objects to `r`'s counts and ranges.
std::vector<GpuObject> frame_objects(const LoadedScene& loaded, const SceneGeometry& g, float angle_deg, RenderResult& r);

}  // namespace ro::gpu
