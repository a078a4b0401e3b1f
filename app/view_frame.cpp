#include "view_frame.h"

#include "frame_data.h"
#include "images.h"

namespace ro {
namespace {

FrameFacts facts_of(const RenderResult& r) {
  FrameFacts f;
  f.model = r.stats.model;
  f.vertices = r.stats.vertices, f.triangles = r.stats.triangles, f.culled = r.stats.culled();
  f.ms = r.stats.ms;
  f.width = r.framebuffer.width, f.height = r.framebuffer.height;
  return f;
}

}  // namespace

void draw_view_frame(Backends& backends, const LoadedScene& scene, const ViewerState& s, ViewFrame& out) {
  out.rgba = nullptr;
  if (!s.diff) {
    RenderResult& r = s.backend == "gpu" ? out.gpu : s.backend == "vk-raster" ? out.vk : out.cpu;
    backends.render(s.backend, scene, s.mode, 0.0f, r, FrameOutputs::colour_only());  // angles are in the scene
    out.facts = facts_of(r);
    out.width = r.framebuffer.width, out.height = r.framebuffer.height;
    out.rgba = &r.framebuffer.colour;
    return;
  }
  // cpu against the gpu, or against vk-raster while that is the backend shown.
  const bool vk = s.backend == "vk-raster";
  RenderResult& other = vk ? out.vk : out.gpu;
  backends.render("cpu", scene, s.mode, 0.0f, out.cpu);
  backends.render(vk ? "vk-raster" : "gpu", scene, s.mode, 0.0f, other);
  const PairDiff diff = compare_frames(frame_from_render(out.cpu), frame_from_render(other));
  // The heatmap is taller than the frame (its legend strip); the presenter letterboxes it.
  out.heatmap = heatmap_image(diff);
  out.facts = facts_of(s.backend == "cpu" ? out.cpu : other);
  out.facts.diff_pixels = diff.differing();
  out.width = out.heatmap.width, out.height = out.heatmap.height;
  out.rgba = &out.heatmap.rgba;
}

}  // namespace ro
