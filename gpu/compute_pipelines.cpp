#include "compute_pipelines.h"

#include <string>

#include "device_buffers.h"
#include "shader_module.h"

namespace ro::gpu {
namespace {

constexpr std::array<const char*, STAGE_COUNT> SHADER_NAMES = {"vertex_stage", "triangle_setup", "binning", "tile_list",
                                                               "rasterizer", "wireframe", "shading"};

// The plan bits a stage reads: only they are part of its key, so a new plan recompiles no more
// than the stages it changes.
std::uint32_t plan_bits_read(Stage s) {
  switch (s) {
    case VERTEX: return PLAN_VERTEX_LIGHTING | PLAN_FACE_LIGHTING;
    case SETUP:
      return PLAN_FACE_LIGHTING | PLAN_VERTEX_LIGHTING | PLAN_TEXTURE | PLAN_BARYCENTRICS | PLAN_FUSED_BINNING |
             PLAN_TILED_RESOLVE | PLAN_WHOLE_BOXES | PLAN_LEAN_RECORDS | PLAN_SPLIT_TILES;
    case BINNING: return PLAN_TILED_RESOLVE | PLAN_WHOLE_BOXES | PLAN_LEAN_RECORDS | PLAN_SPLIT_TILES;
    case WIREFRAME: return PLAN_WIRE_RESOLVE | PLAN_LEAN_RECORDS;
    case RASTER:
      return PLAN_DEPTH_TEST | PLAN_NEAR_FAR | PLAN_BARYCENTRICS | PLAN_EDGES64 | PLAN_RESOLVE | PLAN_ROW_RUNS |
             PLAN_LEAN_RECORDS | PLAN_SPLIT_TILES | PLAN_TEXTURE | PLAN_QUAD_STORES | PLAN_KEYED_COPIES;
    case RESOLVE:
      return PLAN_WRITE_DEPTH | PLAN_WRITE_IDS | PLAN_WRITE_TEXELS | PLAN_BARYCENTRICS | PLAN_EDGES64 |
             PLAN_TILED_RESOLVE | PLAN_WIDE_RESOLVE | PLAN_LEAN_RECORDS;
    default: return 0;
  }
}

}  // namespace

ComputePipelines::ComputePipelines(const GpuContext& c) : c_(c) {
  try {
    descriptors_ = std::make_unique<DescriptorLayout>(c.device(), DeviceBuffers::descriptor_types(),
                                                      VK_SHADER_STAGE_COMPUTE_BIT, std::uint32_t(sizeof(GpuParams)));
    for (int s = 0; s < STAGE_COUNT; ++s) modules_[s] = create_shader_module(c.device(), SHADER_NAMES[s]);
    // The float64 variant's stages, only where the device can run them.
    if (c.has_float64())
      for (Stage s : {SETUP, RASTER, RESOLVE})
        modules_f64_[s] = create_shader_module(c.device(), std::string(SHADER_NAMES[s]) + "_f64");
  } catch (...) {
    release();
    throw;
  }
}

ComputePipelines::~ComputePipelines() { release(); }

void ComputePipelines::release() {
  VkDevice d = c_.device();
  for (auto& [key, p] : pipelines_)
    if (p) vkDestroyPipeline(d, p, nullptr);
  pipelines_.clear();
  for (auto* modules : {&modules_, &modules_f64_}) {
    for (VkShaderModule m : *modules)
      if (m) vkDestroyShaderModule(d, m, nullptr);
    modules->fill(VK_NULL_HANDLE);
  }
  descriptors_.reset();
}

VkPipeline ComputePipelines::pipeline(Stage s, const Numeric& n, Mode mode) {
  const bool by_mode = s == RESOLVE || (s == RASTER && !(plan_ & PLAN_RESOLVE));
  const std::uint32_t m = by_mode ? std::uint32_t(mode) : 0u;
  const std::uint32_t mask = plan_bits_read(s);
  const std::uint32_t plan = (plan_ & mask) | (PLAN_ALL & ~mask);
  VkPipeline& p = pipelines_[{int(s), m, n.clipping, n.bits, n.edge32, n.float_edges, plan}];
  if (p) return p;
  const std::uint32_t values[6] = {m, n.clipping ? VK_TRUE : VK_FALSE, std::uint32_t(n.bits), n.edge32 ? VK_TRUE : VK_FALSE,
                                   n.float_edges, plan};
  const VkSpecializationMapEntry entries[6] = {{0, 0, 4}, {1, 4, 4}, {2, 8, 4}, {3, 12, 4}, {4, 16, 4}, {5, 20, 4}};
  const VkSpecializationInfo spec{6, entries, sizeof values, values};
  // float_edges 3 (float64) is only in the FLOAT64_EDGES modules; the others are the same there.
  const VkShaderModule module = n.float_edges == 3 && modules_f64_[s] ? modules_f64_[s] : modules_[s];
  return p = create(module, &spec);
}

VkPipeline ComputePipelines::create(VkShaderModule module, const VkSpecializationInfo* spec) const {
  VkComputePipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module, "main", spec};
  info.layout = descriptors_->layout();
  VkPipeline p = VK_NULL_HANDLE;
  VK_CHECK(vkCreateComputePipelines(c_.device(), VK_NULL_HANDLE, 1, &info, nullptr, &p));
  return p;
}

void ComputePipelines::bind(CommandRecorder& r, VkPipeline p, const GpuParams& params) const {
  const VkDescriptorSet set = descriptors_->set();
  vkCmdBindPipeline(r.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, p);
  vkCmdBindDescriptorSets(r.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, descriptors_->layout(), 0, 1, &set, 0, nullptr);
  vkCmdPushConstants(r.cmd(), descriptors_->layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(GpuParams), &params);
}

void ComputePipelines::dispatch(CommandRecorder& r, VkPipeline p, const GpuParams& params, std::uint64_t n) const {
  bind(r, p, params);
  if (n == 0) return;
  const std::uint64_t groups = (n + LOCAL_SIZE - 1) / LOCAL_SIZE;
  const std::uint64_t rows = (groups + DISPATCH_ROW_GROUPS - 1) / DISPATCH_ROW_GROUPS;
  const std::uint32_t max_rows = c_.properties().limits.maxComputeWorkGroupCount[1];
  if (rows > max_rows) throw DeviceError("dispatch of " + std::to_string(n) + " invocations exceeds the device's workgroup count limit");
  vkCmdDispatch(r.cmd(), std::uint32_t(rows == 1 ? groups : DISPATCH_ROW_GROUPS), std::uint32_t(rows), 1);
}

void ComputePipelines::dispatch_pixels(CommandRecorder& r, VkPipeline p, const GpuParams& params) const {
  bind(r, p, params);
  vkCmdDispatch(r.cmd(), (params.width + LOCAL_SIZE - 1) / LOCAL_SIZE, params.height, 1);  // height <= 16384
}

void ComputePipelines::dispatch_indirect(CommandRecorder& r, VkPipeline p, const GpuParams& params, VkBuffer commands,
                                         VkDeviceSize offset) const {
  r.barrier(VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT, VK_ACCESS_INDIRECT_COMMAND_READ_BIT);
  bind(r, p, params);
  vkCmdDispatchIndirect(r.cmd(), commands, offset);
}

}  // namespace ro::gpu
