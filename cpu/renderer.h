// The CPU reference renderer: one frame of a loaded scene in one mode.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "framebuffer.h"
#include "mode.h"
#include "scene.h"

namespace ro {

// Global triangle indices run over the objects in draw order; this maps them back.
struct ObjectRange {
  int object_id;           // index in the scene file
  std::uint32_t first;     // global index of its triangle 0
  std::uint32_t count;
};

// The object whose range holds global triangle index g; null for ID_NONE.
inline const ObjectRange* object_of(const std::vector<ObjectRange>& objects, std::uint32_t g) {
  for (const ObjectRange& o : objects)
    if (g >= o.first && g - o.first < o.count) return &o;
  return nullptr;
}

struct RenderStats {
  std::string model;        // mesh names, joined by '+'
  std::string mode;
  std::string backend = "cpu";
  size_t vertices = 0;      // `v` lines of the meshes' files
  size_t triangles = 0;
  size_t culled_back_facing = 0;
  size_t culled_degenerate = 0;
  size_t rejected_guard_band = 0;
  double ms = 0.0;          // the frame, from clear to last fragment
  std::vector<std::pair<std::string, double>> stage_ms;  // gpu: device time per stage (timestamps)
  size_t culled() const { return culled_back_facing + culled_degenerate; }
};

struct RenderResult {
  Framebuffer framebuffer;
  RenderStats stats;
  std::vector<ObjectRange> objects;
};

// Renders at angle_deg (added to every object's own angle). Scene size gives the framebuffer.
RenderResult render_cpu(const LoadedScene& scene, Mode mode, float angle_deg);
// The same into `out`, reusing its buffers when the size matches (for animation and benchmarks).
void render_cpu(const LoadedScene& scene, Mode mode, float angle_deg, RenderResult& out);

}  // namespace ro
