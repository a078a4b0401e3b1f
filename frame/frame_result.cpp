#include "frame_result.h"

namespace ro {

void begin_frame(Mode mode, RenderResult& r) {
  r.stats = RenderStats{};
  r.stats.mode = std::string(mode_name(mode));
  r.objects.clear();
}

void add_object(const LoadedObject& object, std::uint32_t first_triangle, RenderResult& r) {
  const Mesh& mesh = *object.mesh;
  RenderStats& s = r.stats;
  s.model += (s.model.empty() ? "" : "+") + mesh.name;
  s.vertices += mesh.file_positions;
  s.triangles += mesh.triangles.size();
  r.objects.push_back({object.id, first_triangle, std::uint32_t(mesh.triangles.size())});
}

void clear_framebuffer(const Scene& scene, Framebuffer& fb, const FramePlan& plan) {
  fit_framebuffer(scene, fb, plan);
  fb.clear(pack_rgb(scene.background));
}

void fit_framebuffer(const Scene& scene, Framebuffer& fb, const FramePlan& plan, bool test_in_framebuffer) {
  const bool depth = (plan.depth_test && test_in_framebuffer) || plan.write_depth;
  if (fb.width != scene.width || fb.height != scene.height || fb.has_depth() != depth ||
      fb.has_ids() != plan.write_ids || fb.has_texels() != plan.write_texels)
    fb.resize(scene.width, scene.height, depth, plan.write_ids, plan.write_texels);
}

}  // namespace ro
