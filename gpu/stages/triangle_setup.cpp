// Triangle setup (shaders/triangle_setup.comp): cull, snap, edge functions and the shade record;
// triangles beyond the guard band (or, in perspective, every triangle) clipped into fan parts;
// in planned frames also the binning (binning.glsl) from the box it has just computed.
#include <algorithm>
#include <string>

#include "stages.h"

namespace ro::gpu {

void size_triangle_setup(GpuFrame& f, std::uint32_t clip_capacity) {
  DeviceBuffers& b = f.buffers;
  b.ensure(BINDING_SETUP, std::uint64_t(f.params.triangle_count) * sizeof(GpuTriangle), "triangle setup");
  b.ensure(BINDING_SHADE, std::uint64_t(f.params.triangle_count) * SHADE_RECORD * 16, "shade records");
  b.ensure(BINDING_COUNTERS, COUNTER_COUNT * sizeof(std::uint64_t), "counters");
  b.ensure(BINDING_CLIP_PARTS, std::uint64_t(clip_capacity) * sizeof(GpuClipPart), "clipped triangles");
  f.params.clip_capacity = clip_capacity;
}

void clear_counters(GpuFrame& f) { vkCmdFillBuffer(f.recorder.cmd(), f.buffer(BINDING_COUNTERS), 0, VK_WHOLE_SIZE, 0); }

void record_triangle_setup(GpuFrame& f) {
  f.pipelines.dispatch(f.recorder, f.pipeline(SETUP), f.params, f.params.triangle_count);
}

bool setup_needs_rerun(GpuFrame& f, std::uint32_t& clip_capacity, std::uint64_t max_parts) {
  const std::uint64_t* counters = f.counters();
  if (!f.numeric.clipping && counters[COUNTER_CLIPPED] > 0) {
    f.numeric.clipping = true;
    return true;
  }
  const std::uint64_t parts = counters[COUNTER_CLIP_PARTS];
  if (parts <= clip_capacity) return false;
  // Binning skipped the clipped triangles: grow and re-run.
  if (parts > max_parts)
    throw DeviceError("guard-band clipping needs " + std::to_string(parts) +
                      " clipped triangles, more than the device's storage buffer range holds (" + std::to_string(max_parts) + ")");
  clip_capacity = std::uint32_t(std::min<std::uint64_t>(std::max<std::uint64_t>(parts, 2ull * clip_capacity), max_parts));
  return true;
}

void count_setup(const GpuFrame& f, RenderStats& s) {
  const std::uint64_t* counters = f.counters();
  s.culled_back_facing = counters[COUNTER_BACK_FACING];
  s.culled_degenerate = counters[COUNTER_DEGENERATE];
  s.culled_outside = counters[COUNTER_OUTSIDE];
  s.clipped_guard_band = counters[COUNTER_CLIPPED];
  s.clipped_near = counters[COUNTER_NEAR];
  s.rejected_non_finite = counters[COUNTER_NON_FINITE];
}

}  // namespace ro::gpu
