// What every backend returns for a frame: the framebuffer, the counts, and which global
// triangle indices belong to which object; plus the bookkeeping every backend shares. Kept out
// of cpu/ so that gpu/ and compare/ do not depend on the reference rasterizer.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "frame_plan.h"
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
  size_t culled_outside = 0;       // wholly beyond the guard band, or behind the near plane, after clipping
  size_t clipped_guard_band = 0;   // crossed the guard band and were clipped to it
  size_t clipped_near = 0;         // perspective: crossed the near plane and were clipped to it
  size_t rejected_non_finite = 0;  // a NaN or infinite window coordinate (an overflowing transform)
  double ms = 0.0;          // the frame, from clear to last fragment
  std::vector<std::pair<std::string, double>> stage_ms;  // gpu: device time per stage (timestamps)
  std::vector<LeftOut> left_out;  // what the frame plan left out (empty with --full)
  size_t culled() const { return culled_back_facing + culled_degenerate + culled_outside; }
  // Every count two backends must agree on.
  bool same_counts(const RenderStats& o) const {
    return triangles == o.triangles && culled_back_facing == o.culled_back_facing &&
           culled_degenerate == o.culled_degenerate && culled_outside == o.culled_outside &&
           clipped_guard_band == o.clipped_guard_band && clipped_near == o.clipped_near &&
           rejected_non_finite == o.rejected_non_finite;
  }
  // "back-facing/degenerate/outside/clipped/non-finite", for messages.
  std::string counts() const {
    return std::to_string(culled_back_facing) + "/" + std::to_string(culled_degenerate) + "/" +
           std::to_string(culled_outside) + "/" + std::to_string(clipped_guard_band) + "/" +
           std::to_string(rejected_non_finite);
  }
};

struct RenderResult {
  Framebuffer framebuffer;
  RenderStats stats;
  std::vector<ObjectRange> objects;
};

// The bookkeeping every backend shares: a frame's stats and object ranges reset, then one call
// per object in draw order (its name, counts and range of global triangle indices).
void begin_frame(Mode mode, RenderResult& r);
void add_object(const LoadedObject& object, std::uint32_t first_triangle, RenderResult& r);
// The cpu renderers' framebuffer at the scene's size (buffers kept when it matches), cleared;
// with a plan, only the buffers it keeps (depth where it tests or returns depth).
void clear_framebuffer(const Scene& scene, Framebuffer& fb, const FramePlan& plan = FramePlan{});
// The same buffers at the scene's size, not cleared (the threaded cpu renderer clears by band).
// `test_in_framebuffer` false: the renderer keeps its depth test's buffer itself (by band), so
// the framebuffer holds depth only where it is returned.
void fit_framebuffer(const Scene& scene, Framebuffer& fb, const FramePlan& plan, bool test_in_framebuffer = true);

// What a caller asks of a frame: the outputs it reads, whether to run the whole pipeline, and
// the cpu reference's thread count (0: every core; the result is the same for any count).
struct FrameRequest {
  FrameOutputs outputs;
  bool full = false;
  int threads = 0;
};

}  // namespace ro
