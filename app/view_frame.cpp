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

ViewFrame draw_view_frame(Backends& backends, const LoadedScene& scene, const ViewerState& s) {
  ViewFrame out;
  if (!s.diff) {
    RenderResult r = backends.render(s.backend, scene, s.mode, 0.0f);  // angles are in the scene
    out.facts = facts_of(r);
    out.width = r.framebuffer.width, out.height = r.framebuffer.height;
    out.rgba = std::move(r.framebuffer.colour);
    return out;
  }
  const RenderResult cpu = backends.render("cpu", scene, s.mode, 0.0f);
  const RenderResult gpu = backends.render("gpu", scene, s.mode, 0.0f);
  const PairDiff diff = compare_frames(frame_from_render(cpu), frame_from_render(gpu));
  // The heatmap is taller than the frame (its legend strip); the presenter letterboxes it.
  Image heatmap = heatmap_image(diff);
  out.facts = facts_of(s.backend == "gpu" ? gpu : cpu);
  out.facts.diff_pixels = diff.differing();
  out.width = heatmap.width, out.height = heatmap.height;
  out.rgba = std::move(heatmap.rgba);
  return out;
}

}  // namespace ro
