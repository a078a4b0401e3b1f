#include "scene_geometry.h"

#include <map>
#include <string>

#include "packed_texels.h"
#include "transforms.h"
#include "vk_check.h"

namespace ro::gpu {
namespace {

std::shared_ptr<const Texture> drawn_texture(const LoadedObject& object) {
  return object.mesh->has_uvs ? object.texture : nullptr;  // as cpu/renderer.cpp
}

void copy4(float out[4], glm::vec3 v) { out[0] = v.x, out[1] = v.y, out[2] = v.z, out[3] = 0.0f; }

}  // namespace

bool SceneGeometry::holds(const LoadedScene& loaded) const {
  if (loaded.objects.size() != meshes.size()) return false;
  for (std::size_t i = 0; i < meshes.size(); ++i)
    if (loaded.objects[i].mesh != meshes[i] || drawn_texture(loaded.objects[i]) != textures[i]) return false;
  return true;
}

SceneGeometry flatten_geometry(const LoadedScene& loaded) {
  SceneGeometry g;
  std::map<const Texture*, std::uint32_t> texel_offsets;
  std::uint32_t first_vertex = 0, first_triangle = 0;
  for (const LoadedObject& object : loaded.objects) {
    const Mesh& mesh = *object.mesh;
    if (std::uint64_t(first_vertex) + mesh.positions.size() > UINT32_MAX / 3 ||
        std::uint64_t(first_triangle) + mesh.triangles.size() > MAX_GPU_TRIANGLES)
      throw DeviceError("scene too large for the gpu backend (at most " + std::to_string(MAX_GPU_TRIANGLES) + " triangles)");
    Placement p{first_vertex, std::uint32_t(mesh.positions.size()), first_triangle, std::uint32_t(mesh.triangles.size())};
    const std::shared_ptr<const Texture> texture = drawn_texture(object);
    if (texture) {
      auto [it, fresh] = texel_offsets.emplace(texture.get(), std::uint32_t(g.texels.size()));
      if (fresh) {
        if (g.texels.size() + std::size_t(texture->width) * std::size_t(texture->height) > UINT32_MAX)
          throw DeviceError("textures too large for the gpu backend");
        append_packed_texels(*texture, g.texels);
      }
      p.texel_offset = it->second;
      p.texture_width = std::uint32_t(texture->width);
      p.texture_height = std::uint32_t(texture->height);
    }
    g.meshes.push_back(object.mesh);
    g.textures.push_back(texture);
    g.placements.push_back(p);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      for (int k = 0; k < 3; ++k) g.positions.push_back(mesh.positions[i][k]);
      for (int k = 0; k < 3; ++k) g.normals.push_back(mesh.normals[i][k]);
      for (int k = 0; k < 2; ++k) g.uvs.push_back(mesh.uvs[i][k]);
    }
    for (const glm::uvec3& tri : mesh.triangles)
      for (int k = 0; k < 3; ++k) g.indices.push_back(first_vertex + tri[k]);
    first_vertex += p.vertex_count;
    first_triangle += p.triangle_count;
  }
  return g;
}

std::vector<GpuObject> frame_objects(const LoadedScene& loaded, const SceneGeometry& g, float angle_deg, RenderResult& r) {
  const Scene& scene = loaded.scene;
  const FrameTransforms frame = frame_transforms(scene);
  std::vector<GpuObject> objects;
  for (std::size_t i = 0; i < loaded.objects.size(); ++i) {
    const LoadedObject& object = loaded.objects[i];
    const Placement& p = g.placements[i];
    add_object(object, p.first_triangle, r);
    const ObjectTransforms t = object_transforms(object.desc, angle_deg, frame, scene.light);
    GpuObject o{};
    o.model_to_window = t.model_to_window;
    o.to_light_frame = t.to_light_frame;
    o.normal_to_light_frame = t.normal_to_light_frame;
    copy4(o.light_position, t.light_position);
    copy4(o.diffuse, object.desc.diffuse);
    copy4(o.intensity, scene.light.intensity);
    o.first_vertex = p.first_vertex;
    o.vertex_count = p.vertex_count;
    o.first_triangle = p.first_triangle;
    o.triangle_count = p.triangle_count;
    o.wire_colour = pack_rgb(object.desc.diffuse);
    o.texel_offset = p.texel_offset;
    o.texture_width = p.texture_width;
    o.texture_height = p.texture_height;
    objects.push_back(o);
  }
  return objects;
}

}  // namespace ro::gpu
