// The compute backend's stages on the host, one file each, named as cpu/ and shaders/ name them:
// each sizes the buffers it writes, records its fills and dispatches into the frame's command
// buffer, and reads back what it counted. GpuRenderer::render (gpu_renderer.cpp) runs them in
// this order; docs/gpu.md says what each shader does.
#pragma once
#include <cstdint>
#include <vector>

#include "command_recorder.h"
#include "compute_pipelines.h"
#include "device_buffers.h"
#include "frame_choices.h"
#include "frame_result.h"

namespace ro::gpu {

// One frame: the device's objects, the plan and the gpu's choices, and the push constants.
struct GpuFrame {
  const GpuContext& context;
  DeviceBuffers& buffers;
  ComputePipelines& pipelines;
  CommandRecorder& recorder;
  const FramePlan& plan;
  GpuFrameChoices& choices;
  Mode mode;
  Numeric numeric;
  GpuParams params{};
  std::vector<GpuObject> objects{};
  std::uint64_t pixels = 0, tile_count = 0;
  // Where the colour is the caller's host memory, the host fills its first half while the device
  // fills the rest (lavapipe runs a fill on its queue's one thread; the host would wait anyway).
  std::uint64_t host_filled = 0;
  std::uint32_t* host_colour = nullptr;  // the caller's framebuffer colour

  VkPipeline pipeline(Stage s) { return pipelines.pipeline(s, numeric, mode); }
  const std::uint64_t* counters() const { return buffers.view<std::uint64_t>(BINDING_COUNTERS); }
  VkBuffer buffer(std::uint32_t binding) const { return buffers.b[binding].buffer; }
  // Earlier transfers and shader writes visible to later shader reads and writes.
  void barrier() { recorder.barrier(VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT); }
  void host_barrier() { recorder.barrier(VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT); }
};

// Timestamps: 0 start, 1 after vertex, 2 after setup, 3 after binning or the tile list (first
// submission); 4 start, 5 after raster (or wireframe), 6 after resolve (second submission).
constexpr std::uint32_t TIMESTAMPS = 7;

// vertex_stage.cpp: model to window, lighting at each vertex.
void size_vertex_stage(GpuFrame& f);
void record_vertex_stage(GpuFrame& f);

// triangle_setup.cpp: cull, snap, edge functions, clipping to the guard band; bins (planned).
void size_triangle_setup(GpuFrame& f, std::uint32_t clip_capacity);
void clear_counters(GpuFrame& f);
void record_triangle_setup(GpuFrame& f);
// After the first submission: whether it must run again, with clipping (the pipelines without
// it drew none of the triangles that need it) or with a larger clip buffer (grown here).
bool setup_needs_rerun(GpuFrame& f, std::uint32_t& clip_capacity, std::uint64_t max_parts);
void count_setup(const GpuFrame& f, RenderStats& s);  // culled, clipped, rejected

// binning.cpp: (triangle, tile) work items, and the list of touched tiles.
void size_binning(GpuFrame& f, std::uint32_t work_capacity);
void clear_tiles(GpuFrame& f);
void record_binning(GpuFrame& f);
// Whether the work buffer was too small for what binning wrote (grown here, for a re-run).
bool binning_needs_rerun(GpuFrame& f, std::uint32_t& work_capacity, std::uint64_t max_items);

// rasterizer.cpp: each work item's fragments, as depth keys (or shaded, where the raster shades).
void size_raster(GpuFrame& f);
void clear_depth_keys(GpuFrame& f, bool full);
void record_raster(GpuFrame& f, std::uint32_t work_capacity);

// wireframe.cpp: the outlines, Bresenham, instead of binning and raster.
void size_wireframe(GpuFrame& f);
void clear_wireframe(GpuFrame& f);
void record_wireframe(GpuFrame& f);

// shading.cpp: the resolve, each pixel's winner shaded; the pixels it skips filled before.
void size_resolve(GpuFrame& f);
void prefill_unresolved(GpuFrame& f);
void record_resolve(GpuFrame& f);

// read_back.cpp: the caller's colour imported where the device works in host memory (released
// when the frame ends), the returned buffers copied out, the stage times.
class ColourImport {
 public:
  ColourImport(GpuFrame& f, Framebuffer& fb);
  ~ColourImport();
  ColourImport(const ColourImport&) = delete;
  ColourImport& operator=(const ColourImport&) = delete;

 private:
  DeviceBuffers& b_;
};
void read_back(GpuFrame& f, Framebuffer& fb);
std::vector<std::pair<std::string, double>> stage_times(GpuFrame& f);

}  // namespace ro::gpu
