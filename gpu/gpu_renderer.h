// The Vulkan compute backend: the same pipeline as cpu/renderer.h, every stage on the device
// (vertex, triangle setup, binning, rasterization, resolve/shading; wireframe), returning the
// same RenderResult. See docs/gpu.md.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>

#include "frame_choices.h"
#include "mode.h"
#include "frame_result.h"
#include "scene.h"

namespace ro {

struct GpuOptions {
  int device = -1;                       // physical device index; < 0: RASTER_DEVICE, else the first suitable
  std::optional<bool> validation;        // unset: RASTER_VALIDATION=1 in the environment
  std::uint32_t initial_work_items = 1u << 16;  // (triangle, tile) items; grown and re-run on overflow
  std::uint32_t initial_clip_parts = 1u << 10;  // fan triangles of clipped triangles; grown likewise
  std::uint64_t max_work_items = 0;  // 0: what the device's storage buffer range holds; else at most this
                                     // (tests reach the paths of a device with a small range)
};

namespace gpu {
class GpuContext;
class ComputePipelines;
class CommandRecorder;
struct DeviceBuffers;
struct SceneGeometry;
struct GpuFrame;
}  // namespace gpu

// A device, its pipelines and buffers, reused frame after frame (buffers grow as needed). A
// frame runs the stages of gpu/stages/ in the pipeline's order (render() reads as that list).
// Throws gpu::DeviceError (a std::runtime_error) for device problems and validation messages.
class GpuRenderer {
 public:
  explicit GpuRenderer(const GpuOptions& options = {});
  ~GpuRenderer();
  GpuRenderer(const GpuRenderer&) = delete;
  GpuRenderer& operator=(const GpuRenderer&) = delete;

  // The frame plan (frame/frame_plan.h) decides what is left out, as on the cpu: nothing with
  // request.full or under a numeric variant other than the contract.
  RenderResult render(const LoadedScene& scene, Mode mode, float angle_deg, const FrameRequest& request = {});
  // The same into `out`, reusing its buffers when the size is unchanged (for animation).
  void render(const LoadedScene& scene, Mode mode, float angle_deg, RenderResult& out, const FrameRequest& request = {});

  // The numeric variant of later frames (docs/study.md): N subpixel bits with its guard band in
  // pixels; edge32: 32-bit edge functions that wrap (fixed4-i32), exact int64 otherwise;
  // float_edges: 1 float32 edge functions evaluated directly, 2 stepped (float32-incremental),
  // 3 float64 evaluated directly (DeviceError without shaderFloat64), 4 2D homogeneous (homogeneous), 0 fixed point. The contract, and the default, is 8 bits, GUARD_BAND_PIXELS, int64. Throws
  // std::invalid_argument when band * 2^bits exceeds 2^29 or bits is outside 1..16.
  void set_numeric(int subpixel_bits, float guard_band_pixels, bool edge32 = false, std::uint32_t float_edges = 0);

  std::string device_name() const;
  // Planned frames write the colour into the caller's framebuffer in place (no read-back copy):
  // the device works in host memory and imports it (VK_EXT_external_memory_host; lavapipe).
  bool writes_colour_in_place() const;
  bool has_float64() const;  // shaderFloat64: the float64 variant can run
  // Times the binning stage had to be re-run with a larger work buffer, in the last frame.
  unsigned last_work_regrows() const { return regrows_; }
  std::uint32_t work_capacity() const { return work_capacity_; }
  std::uint32_t clip_capacity() const { return clip_capacity_; }
  // Whether the last frame had triangles clipped to the guard band (and so used the pipelines
  // with clipping; the others have none of its code).
  bool last_frame_clipped() const { return clipping_; }
  // What the last frame ran and left out (gpu/frame_choices.h): its stats' left_out lists each set field.
  const gpu::GpuFrameChoices& last_frame_choices() const { return choices_; }

 private:
  std::uint64_t max_work_items() const;  // what the device's storage buffer range holds (or the options' cap)
  std::uint64_t max_clip_parts() const;
  void upload_geometry(const LoadedScene& loaded);
  // The two submissions: vertex, setup and binning (again with larger buffers or with clipping
  // where they were too small or clipping was needed); then raster or wireframe, and resolve.
  void run_geometry(gpu::GpuFrame& f, bool full);
  void run_fragments(gpu::GpuFrame& f);

  std::unique_ptr<gpu::GpuContext> context_;
  std::uint64_t work_items_cap_;  // GpuOptions::max_work_items
  std::unique_ptr<gpu::ComputePipelines> pipelines_;
  std::unique_ptr<gpu::DeviceBuffers> buffers_;
  std::unique_ptr<gpu::CommandRecorder> recorder_;
  std::unique_ptr<gpu::SceneGeometry> geometry_;  // the last scene's meshes and textures, uploaded
  std::uint32_t work_capacity_;
  std::uint32_t clip_capacity_;
  bool clipping_ = false;
  gpu::GpuFrameChoices choices_;
  int subpixel_bits_ = SUBPIXEL_BITS;
  float guard_band_ = GUARD_BAND_PIXELS;
  bool edge32_ = false;
  std::uint32_t float_edges_ = 0;
  unsigned regrows_ = 0;
};

// One frame with a fresh device (the `raster render --backend gpu` path).
RenderResult render_gpu(const LoadedScene& scene, Mode mode, float angle_deg, const GpuOptions& options = {});

}  // namespace ro
