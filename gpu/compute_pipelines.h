// The compute backend's shader modules, its one descriptor set and pipeline layout, and its
// pipelines, each specialised (docs/gpu.md) and made on first use; and the dispatches that bind
// them into a frame's command buffer.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <tuple>

#include "command_recorder.h"
#include "descriptor_layout.h"
#include "gpu_context.h"
#include "gpu_layout.h"
#include "mode.h"
#include "plan_bits.h"

namespace ro::gpu {

// The compute pipelines, in the order they run (wireframe replaces binning and raster; the tile
// list runs only with split tiles), one shader each (shaders/NAME.comp).
enum Stage { VERTEX, SETUP, BINNING, TILE_LIST, RASTER, WIREFRAME, RESOLVE, STAGE_COUNT };

// The numeric variant a frame's pipelines are specialised to (GpuRenderer::set_numeric), and
// whether it clips to the guard band (specialization constant 1: llvmpipe runs a branch under a
// mask even when no lane takes it, so frames without clipped triangles use pipelines that have no
// clipping code at all).
struct Numeric {
  bool clipping = false;
  int bits = 8;              // subpixel bits (constant 2; 8 is the contract)
  bool edge32 = false;       // 32-bit wrapping edge functions (constant 3, fixed4-i32)
  std::uint32_t float_edges = 0;  // float edge functions (constant 4, the float variants)
};

class ComputePipelines {
 public:
  explicit ComputePipelines(const GpuContext& c);
  ~ComputePipelines();
  ComputePipelines(const ComputePipelines&) = delete;
  ComputePipelines& operator=(const ComputePipelines&) = delete;

  const DescriptorLayout& descriptors() const { return *descriptors_; }
  // The plan bits (PLAN_*) of the pipelines later calls return.
  void set_plan(std::uint32_t plan_bits) { plan_ = plan_bits; }
  // The pipeline of a stage; the raster's and the resolve's are also specialised to the mode
  // (constant 0), the raster's only where it shades (PLAN_RESOLVE cleared).
  VkPipeline pipeline(Stage s, const Numeric& n, Mode mode = Mode::depth);

  // n invocations, laid out as gpu_shared.h's DISPATCH_ROW_GROUPS rows.
  void dispatch(CommandRecorder& r, VkPipeline p, const GpuParams& params, std::uint64_t n) const;
  // One invocation per pixel: a row of workgroups a pixel row.
  void dispatch_pixels(CommandRecorder& r, VkPipeline p, const GpuParams& params) const;
  // A dispatch whose command an earlier one wrote at `offset` of `commands`.
  void dispatch_indirect(CommandRecorder& r, VkPipeline p, const GpuParams& params, VkBuffer commands,
                         VkDeviceSize offset) const;

 private:
  void bind(CommandRecorder& r, VkPipeline p, const GpuParams& params) const;
  VkPipeline create(VkShaderModule module, const VkSpecializationInfo* spec) const;
  void release();

  const GpuContext& c_;
  std::unique_ptr<DescriptorLayout> descriptors_;
  std::array<VkShaderModule, STAGE_COUNT> modules_{};
  std::array<VkShaderModule, STAGE_COUNT> modules_f64_{};  // SETUP, RASTER, RESOLVE: FLOAT64_EDGES builds
  // (stage, mode, clipping, subpixel bits, 32-bit edges, float edges, plan bits) -> pipeline
  std::map<std::tuple<int, std::uint32_t, bool, int, bool, std::uint32_t, std::uint32_t>, VkPipeline> pipelines_;
  std::uint32_t plan_ = PLAN_ALL;
};

}  // namespace ro::gpu
