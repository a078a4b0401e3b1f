#include "gpu_renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <memory>
#include <vector>

#include "gpu_context.h"
#include "gpu_layout.h"
#include "host_import.h"
#include "mapped_buffer.h"
#include "shader_module.h"
#include "transforms.h"

namespace ro {
namespace gpu {
namespace {

// The frame plan's bits (common.glsl's PLAN_*, specialization constant 5).
constexpr std::uint32_t PLAN_DEPTH_TEST = 1, PLAN_NEAR_FAR = 2, PLAN_VERTEX_LIGHTING = 4, PLAN_WRITE_DEPTH = 8,
                        PLAN_WRITE_IDS = 16, PLAN_WRITE_TEXELS = 32, PLAN_BARYCENTRICS = 64, PLAN_EDGES64 = 128,
                        PLAN_TILED_RESOLVE = 256, PLAN_WIRE_RESOLVE = 512, PLAN_FACE_LIGHTING = 1024,
                        PLAN_TEXTURE = 2048, PLAN_RESOLVE = 4096, PLAN_WHOLE_BOXES = 8192, PLAN_FUSED_BINNING = 16384,
                        PLAN_WIDE_RESOLVE = 32768, PLAN_ROW_RUNS = 65536,
                        PLAN_LEAN_RECORDS = 131072, PLAN_SPLIT_TILES = 262144, PLAN_QUAD_STORES = 524288,
                        PLAN_KEYED_COPIES = 1048576, PLAN_ALL = 0x1fffff;
std::uint32_t plan_bits(const FramePlan& p) {
  return (p.depth_test ? PLAN_DEPTH_TEST : 0) | (p.near_far_test ? PLAN_NEAR_FAR : 0) |
         (p.vertex_lighting ? PLAN_VERTEX_LIGHTING : 0) | (p.face_lighting ? PLAN_FACE_LIGHTING : 0) |
         (p.texture ? PLAN_TEXTURE : 0) | (p.write_depth ? PLAN_WRITE_DEPTH : 0) |
         (p.write_ids ? PLAN_WRITE_IDS : 0) | (p.write_texels ? PLAN_WRITE_TEXELS : 0) |
         (p.barycentrics ? PLAN_BARYCENTRICS : 0) | PLAN_EDGES64;
}

// The compute pipelines, in the order they run (wireframe replaces binning and raster; the tile
// list runs only with split tiles).
enum Stage { VERTEX, SETUP, BINNING, TILE_LIST, RASTER, WIREFRAME, RESOLVE, STAGE_COUNT };
constexpr std::array<const char*, STAGE_COUNT> SHADER_NAMES = {"vertex_stage", "triangle_setup", "binning", "tile_list",
                                                               "rasterizer", "wireframe", "shading"};

// Timestamps: 0 start, 1 after vertex, 2 after setup, 3 after binning or the tile list (first submission);
// 4 start, 5 after raster (or wireframe), 6 after resolve (second submission).
constexpr std::uint32_t TIMESTAMPS = 7;

}  // namespace

struct Buffers {
  explicit Buffers(const GpuContext& c) : context(&c) {}
  const GpuContext* context;
  std::array<MappedBuffer, BINDING_COUNT> b;
  bool changed = true;  // a buffer was (re)created: rewrite the descriptor set
  // Depth keys [0, n) are all ones (as the fill leaves them): the resolve puts each key it reads
  // back, so after a whole frame of n pixels the next frame of at most n needs no fill. 0 for a
  // new buffer (its memory is whatever the driver gives, also beyond the last frame's pixels: a
  // buffer is at least 256 bytes) and while a frame is between its raster and its resolve.
  std::uint64_t depth_keys_cleared = 0;

  // Read-only views of nine buffers as uniform texel buffers (gpu_shared.h's VIEW_*).
  static constexpr std::array<std::uint32_t, VIEW_COUNT> VIEW_BINDINGS = {
      BINDING_SHADE, BINDING_SETUP, BINDING_TEXELS, BINDING_VERTICES_OUT, BINDING_WORK, BINDING_INDICES,
      BINDING_POSITIONS, BINDING_NORMALS, BINDING_UVS};
  static constexpr std::array<VkFormat, VIEW_COUNT> VIEW_FORMATS = {
      VK_FORMAT_R32G32B32A32_UINT, VK_FORMAT_R32G32B32A32_UINT, VK_FORMAT_R32_UINT,
      VK_FORMAT_R32G32B32A32_UINT, VK_FORMAT_R32G32_UINT,       VK_FORMAT_R32_UINT,
      VK_FORMAT_R32_UINT,          VK_FORMAT_R32_UINT,          VK_FORMAT_R32_UINT};
  static VkDeviceSize texel_bytes(VkFormat f) {
    return f == VK_FORMAT_R32_UINT ? 4 : f == VK_FORMAT_R32G32_UINT ? 8 : 16;
  }
  std::array<VkBufferView, VIEW_COUNT> views{};
  // The frame's colour: the caller's framebuffer imported for the frame (host_import.h), else
  // b[BINDING_COLOUR], copied out after the frame.
  HostImport colour_import;
  VkDeviceSize colour_bytes = 0;  // the imported range
  VkBuffer colour_buffer() const { return colour_import ? colour_import.buffer : b[BINDING_COLOUR].buffer; }
  VkDeviceSize colour_offset() const { return colour_import ? colour_import.offset : 0; }
  VkDeviceSize colour_range() const { return colour_import ? colour_bytes : VK_WHOLE_SIZE; }

  ~Buffers() {
    release_host_import(context->device(), colour_import);
    for (VkBufferView& v : views)
      if (v) vkDestroyBufferView(context->device(), v, nullptr);
    for (MappedBuffer& x : b) destroy_mapped_buffer(context->device(), x);
  }
  // Makes binding `i` hold at least `bytes`; a new buffer does not keep the old contents.
  void ensure(std::uint32_t i, VkDeviceSize bytes, const char* what) {
    bytes = std::max<VkDeviceSize>(bytes, 256);
    if (b[i].size >= bytes) return;
    const VkPhysicalDeviceLimits& limits = context->properties().limits;
    if (bytes > limits.maxStorageBufferRange)
      throw DeviceError(std::string("the ") + what + " buffer needs " + std::to_string(bytes) +
                        " bytes, more than this device's maxStorageBufferRange (" +
                        std::to_string(limits.maxStorageBufferRange) + "); use a smaller size or mesh");
    const int view = view_of(i);
    if (view >= 0) {
      const VkDeviceSize texel = texel_bytes(VIEW_FORMATS[view]);
      bytes = (bytes + texel - 1) / texel * texel;
      if (bytes / texel > limits.maxTexelBufferElements)
        throw DeviceError(std::string("the ") + what + " buffer needs " + std::to_string(bytes / texel) +
                          " texel-buffer elements, more than this device's maxTexelBufferElements (" +
                          std::to_string(limits.maxTexelBufferElements) + "); use a smaller mesh or texture");
      if (views[view]) vkDestroyBufferView(context->device(), views[view], nullptr), views[view] = VK_NULL_HANDLE;
    }
    destroy_mapped_buffer(context->device(), b[i]);
    if (i == BINDING_DEPTH_KEYS) depth_keys_cleared = 0;
    const VkBufferUsageFlags usage =
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
        VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |  // the tile list's dispatch command
        (view >= 0 ? VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT : 0);
    b[i] = create_mapped_buffer(context->device(), context->memory_properties(), bytes, usage, true, what);
    if (view >= 0) {
      VkBufferViewCreateInfo info{};
      info.sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO;
      info.buffer = b[i].buffer;
      info.format = VIEW_FORMATS[view];
      info.offset = 0;
      info.range = VK_WHOLE_SIZE;
      VK_CHECK(vkCreateBufferView(context->device(), &info, nullptr, &views[view]));
    }
    changed = true;
  }
  static int view_of(std::uint32_t binding) {
    for (std::uint32_t k = 0; k < VIEW_COUNT; ++k)
      if (VIEW_BINDINGS[k] == binding) return int(k);
    return -1;
  }
  template <class T>
  void upload(std::uint32_t i, const std::vector<T>& data, const char* what) {
    ensure(i, data.size() * sizeof(T), what);
    if (!data.empty()) std::memcpy(b[i].mapped, data.data(), data.size() * sizeof(T));
  }
  template <class T>
  const T* view(std::uint32_t i) const { return static_cast<const T*>(b[i].mapped); }
};

// Shader modules, the one descriptor set and pipeline layout, the pipelines, and the command
// buffer, fence and timestamp pool of the frame.
class Pipelines {
 public:
  explicit Pipelines(const GpuContext& c) : c_(c) {
    VkDevice d = c.device();
    try {
      std::array<VkDescriptorSetLayoutBinding, BINDING_COUNT + VIEW_COUNT> bindings{};
      for (std::uint32_t i = 0; i < BINDING_COUNT; ++i)
        bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
      for (std::uint32_t k = 0; k < VIEW_COUNT; ++k)
        bindings[BINDING_COUNT + k] = {BINDING_COUNT + k, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
      VkDescriptorSetLayoutCreateInfo set_info{};
      set_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
      set_info.bindingCount = std::uint32_t(bindings.size());
      set_info.pBindings = bindings.data();
      VK_CHECK(vkCreateDescriptorSetLayout(d, &set_info, nullptr, &set_layout));
      VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(GpuParams)};
      VkPipelineLayoutCreateInfo layout_info{};
      layout_info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
      layout_info.setLayoutCount = 1;
      layout_info.pSetLayouts = &set_layout;
      layout_info.pushConstantRangeCount = 1;
      layout_info.pPushConstantRanges = &push;
      VK_CHECK(vkCreatePipelineLayout(d, &layout_info, nullptr, &layout));
      for (int s = 0; s < STAGE_COUNT; ++s) modules[s] = create_shader_module(d, SHADER_NAMES[s]);
      // The float64 variant's stages, only where the device can run them.
      if (c.has_float64())
        for (Stage s : {SETUP, RASTER, RESOLVE}) modules_f64[s] = create_shader_module(d, std::string(SHADER_NAMES[s]) + "_f64");
      const VkDescriptorPoolSize pool_sizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, BINDING_COUNT},
                                                  {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, VIEW_COUNT}};
      VkDescriptorPoolCreateInfo pool_info{};
      pool_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
      pool_info.maxSets = 1;
      pool_info.poolSizeCount = 2;
      pool_info.pPoolSizes = pool_sizes;
      VK_CHECK(vkCreateDescriptorPool(d, &pool_info, nullptr, &descriptor_pool));
      VkDescriptorSetAllocateInfo alloc{};
      alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
      alloc.descriptorPool = descriptor_pool;
      alloc.descriptorSetCount = 1;
      alloc.pSetLayouts = &set_layout;
      VK_CHECK(vkAllocateDescriptorSets(d, &alloc, &set));
      VkCommandPoolCreateInfo cmd_pool{};
      cmd_pool.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
      cmd_pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
      cmd_pool.queueFamilyIndex = c.queue_family();
      VK_CHECK(vkCreateCommandPool(d, &cmd_pool, nullptr, &command_pool));
      VkCommandBufferAllocateInfo cb{};
      cb.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
      cb.commandPool = command_pool;
      cb.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      cb.commandBufferCount = 1;
      VK_CHECK(vkAllocateCommandBuffers(d, &cb, &cmd));
      VkFenceCreateInfo fence_info{};
      fence_info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
      VK_CHECK(vkCreateFence(d, &fence_info, nullptr, &fence));
      if (c.timestamp_valid_bits() > 0) {
        VkQueryPoolCreateInfo q{};
        q.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
        q.queryType = VK_QUERY_TYPE_TIMESTAMP;
        q.queryCount = TIMESTAMPS;
        VK_CHECK(vkCreateQueryPool(d, &q, nullptr, &queries));
      }
    } catch (...) {
      release();
      throw;
    }
  }
  ~Pipelines() { release(); }

  // The pipeline of a stage, with or without guard-band clipping (specialization constant 1,
  // CLIPPING), created on first use. llvmpipe runs a branch under a mask even when no lane takes
  // it, so frames without clipped triangles use pipelines that have no clipping code at all.
  // Also specialised: the subpixel bits (constant 2; 8 is the contract, others are the study's
  // fixed-point variants), 32-bit wrapping edge functions (constant 3, the fixed4-i32 variant) and
  // float32 edge functions (constant 4, the float32 variants).
  VkPipeline stage(Stage s, bool clipping, int bits, bool edge32, std::uint32_t float_edges) {
    return specialised(s, 0, clipping, bits, edge32, float_edges);
  }
  // The raster pipeline; where it shades the fragments itself (PLAN_RESOLVE cleared), of a mode.
  VkPipeline raster(Mode mode, bool clipping, int bits, bool edge32, std::uint32_t float_edges) {
    return specialised(RASTER, (plan_ & PLAN_RESOLVE) ? 0u : std::uint32_t(mode), clipping, bits, edge32, float_edges);
  }
  // The resolve pipeline of a mode (specialization constant 0, MODE), likewise.
  VkPipeline resolve(Mode mode, bool clipping, int bits, bool edge32, std::uint32_t float_edges) {
    return specialised(RESOLVE, std::uint32_t(mode), clipping, bits, edge32, float_edges);
  }

  void write_descriptors(const Buffers& buffers) {
    std::array<VkDescriptorBufferInfo, BINDING_COUNT> infos{};
    std::array<VkWriteDescriptorSet, BINDING_COUNT + VIEW_COUNT> writes{};
    for (std::uint32_t i = 0; i < BINDING_COUNT; ++i) {
      infos[i] = i == BINDING_COLOUR ? VkDescriptorBufferInfo{buffers.colour_buffer(), buffers.colour_offset(), buffers.colour_range()}
                                     : VkDescriptorBufferInfo{buffers.b[i].buffer, 0, VK_WHOLE_SIZE};
      writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, set, i, 0, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                   nullptr, &infos[i], nullptr};
    }
    for (std::uint32_t k = 0; k < VIEW_COUNT; ++k)
      writes[BINDING_COUNT + k] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, set, BINDING_COUNT + k, 0, 1,
                                   VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, nullptr, nullptr, &buffers.views[k]};
    vkUpdateDescriptorSets(c_.device(), std::uint32_t(writes.size()), writes.data(), 0, nullptr);
  }

  void begin() {
    VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo info{};
    info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &info));
  }
  void submit_and_wait() {
    submit();
    wait();
  }
  void submit() {
    VK_CHECK(vkEndCommandBuffer(cmd));
    VkSubmitInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    info.commandBufferCount = 1;
    info.pCommandBuffers = &cmd;
    VK_CHECK(vkQueueSubmit(c_.queue(), 1, &info, fence));
  }
  void wait() {
    VK_CHECK(vkWaitForFences(c_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(c_.device(), 1, &fence));
  }
  // Earlier transfers and shader writes are visible to later shader reads and writes.
  void barrier() {
    memory_barrier(VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
  }
  // ... to the host.
  void host_barrier() { memory_barrier(VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT); }
  // ... to `access` at stage `stage`.
  void memory_barrier(VkPipelineStageFlags stage, VkAccessFlags access) {
    VkMemoryBarrier b{};
    b.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
    b.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    b.dstAccessMask = access;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, stage, 0, 1, &b,
                         0, nullptr, 0, nullptr);
  }
  void timestamp(std::uint32_t i) {
    if (queries) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries, i);
  }
  void reset_timestamps() {
    if (queries) vkCmdResetQueryPool(cmd, queries, 0, TIMESTAMPS);
  }
  // n invocations of stage s, laid out as gpu_shared.h's DISPATCH_ROW_GROUPS rows.
  void dispatch(Stage s, bool clipping, int bits, bool edge32, std::uint32_t float_edges, const GpuParams& params,
                std::uint64_t n) {
    dispatch(stage(s, clipping, bits, edge32, float_edges), params, n);
  }
  void bind(VkPipeline pipeline, const GpuParams& params) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(GpuParams), &params);
  }
  void dispatch(VkPipeline pipeline, const GpuParams& params, std::uint64_t n) {
    bind(pipeline, params);
    if (n == 0) return;
    const std::uint64_t groups = (n + LOCAL_SIZE - 1) / LOCAL_SIZE;
    const std::uint64_t rows = (groups + DISPATCH_ROW_GROUPS - 1) / DISPATCH_ROW_GROUPS;
    const std::uint32_t max_rows = c_.properties().limits.maxComputeWorkGroupCount[1];
    if (rows > max_rows) throw DeviceError("dispatch of " + std::to_string(n) + " invocations exceeds the device's workgroup count limit");
    vkCmdDispatch(cmd, std::uint32_t(rows == 1 ? groups : DISPATCH_ROW_GROUPS), std::uint32_t(rows), 1);
  }
  // One invocation per pixel: rows of ceil(width / LOCAL_SIZE) workgroups, one row per pixel row.
  void dispatch_pixels(VkPipeline pipeline, const GpuParams& params) {
    bind(pipeline, params);
    vkCmdDispatch(cmd, (params.width + LOCAL_SIZE - 1) / LOCAL_SIZE, params.height, 1);  // height <= 16384
  }
  // A dispatch whose command an earlier one wrote at `offset` of `commands`: the tiled resolve's
  // (one invocation per pixel of each tile binning listed) and the keyed raster's of split tiles,
  // both in the tile buffer's head (gpu_shared.h's BINDING_TILES).
  void dispatch_indirect(VkPipeline pipeline, const GpuParams& params, VkBuffer commands, VkDeviceSize offset) {
    memory_barrier(VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT, VK_ACCESS_INDIRECT_COMMAND_READ_BIT);
    bind(pipeline, params);
    vkCmdDispatchIndirect(cmd, commands, offset);
  }
  // Stage times in ms from the timestamps, or empty when the queue has none.
  std::vector<std::pair<std::string, double>> stage_ms(bool wireframe, bool fused_binning, bool tile_list) {
    if (!queries) return {};
    std::array<std::uint64_t, TIMESTAMPS> t{};
    VK_CHECK(vkGetQueryPoolResults(c_.device(), queries, 0, TIMESTAMPS, sizeof t, t.data(), sizeof(std::uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    const double ms = double(c_.properties().limits.timestampPeriod) * 1e-6;
    const std::uint32_t bits = c_.timestamp_valid_bits();
    const std::uint64_t mask = bits >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << bits) - 1;
    auto d = [&](int a, int b) { return double((t[b] - t[a]) & mask) * ms; };  // modulo the valid bits
    if (wireframe) return {{"vertex", d(0, 1)}, {"setup", d(1, 2)}, {"wireframe", d(4, 5)}, {"resolve", d(5, 6)}};
    if (tile_list) return {{"vertex", d(0, 1)}, {"setup", d(1, 2)}, {"tiles", d(2, 3)}, {"raster", d(4, 5)}, {"resolve", d(5, 6)}};
    if (fused_binning) return {{"vertex", d(0, 1)}, {"setup", d(1, 2)}, {"raster", d(4, 5)}, {"resolve", d(5, 6)}};  // binning in setup
    return {{"vertex", d(0, 1)}, {"setup", d(1, 2)}, {"binning", d(2, 3)}, {"raster", d(4, 5)}, {"resolve", d(5, 6)}};
  }

  // The frame plan of the pipelines that later calls return (specialization constant 5).
  void set_plan(std::uint32_t plan_bits) { plan_ = plan_bits; }

  VkCommandBuffer cmd = VK_NULL_HANDLE;

 private:
  VkPipeline specialised(Stage s, std::uint32_t mode, bool clipping, int bits, bool edge32, std::uint32_t float_edges) {
    // Only the plan bits a stage reads are part of its key, so a new plan recompiles no more
    // than the stages it changes.
    const std::uint32_t mask = s == VERTEX ? PLAN_VERTEX_LIGHTING | PLAN_FACE_LIGHTING
                               : s == SETUP ? PLAN_FACE_LIGHTING | PLAN_VERTEX_LIGHTING | PLAN_TEXTURE | PLAN_BARYCENTRICS |
                                                 PLAN_FUSED_BINNING | PLAN_TILED_RESOLVE | PLAN_WHOLE_BOXES | PLAN_LEAN_RECORDS |
                                                 PLAN_SPLIT_TILES
                               : s == BINNING ? PLAN_TILED_RESOLVE | PLAN_WHOLE_BOXES | PLAN_LEAN_RECORDS | PLAN_SPLIT_TILES
                               : s == WIREFRAME ? PLAN_WIRE_RESOLVE | PLAN_LEAN_RECORDS
                               : s == RASTER ? PLAN_DEPTH_TEST | PLAN_NEAR_FAR | PLAN_BARYCENTRICS | PLAN_EDGES64 | PLAN_RESOLVE | PLAN_ROW_RUNS |
                                                PLAN_LEAN_RECORDS | PLAN_SPLIT_TILES | PLAN_TEXTURE | PLAN_QUAD_STORES |
                                                PLAN_KEYED_COPIES
                               : s == RESOLVE ? PLAN_WRITE_DEPTH | PLAN_WRITE_IDS | PLAN_WRITE_TEXELS | PLAN_BARYCENTRICS |
                                                    PLAN_EDGES64 | PLAN_TILED_RESOLVE | PLAN_WIDE_RESOLVE | PLAN_LEAN_RECORDS
                                              : 0u;
    const std::uint32_t plan = (plan_ & mask) | (PLAN_ALL & ~mask);
    VkPipeline& p = pipelines[{int(s), mode, clipping, bits, edge32, float_edges, plan}];
    if (p) return p;
    const std::uint32_t values[6] = {mode, clipping ? VK_TRUE : VK_FALSE, std::uint32_t(bits), edge32 ? VK_TRUE : VK_FALSE,
                                     float_edges, plan};
    const VkSpecializationMapEntry entries[6] = {{0, 0, 4}, {1, 4, 4}, {2, 8, 4}, {3, 12, 4}, {4, 16, 4}, {5, 20, 4}};
    const VkSpecializationInfo spec{6, entries, sizeof values, values};
    // float_edges 3 (float64) is only in the FLOAT64_EDGES modules; the others are the same there.
    const VkShaderModule module = float_edges == 3 && modules_f64[s] ? modules_f64[s] : modules[s];
    return p = create_pipeline(module, &spec);
  }
  VkPipeline create_pipeline(VkShaderModule module, const VkSpecializationInfo* spec) {
    VkComputePipelineCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT,
                  module, "main", spec};
    info.layout = layout;
    VkPipeline p = VK_NULL_HANDLE;
    VK_CHECK(vkCreateComputePipelines(c_.device(), VK_NULL_HANDLE, 1, &info, nullptr, &p));
    return p;
  }
  void release() {
    VkDevice d = c_.device();
    for (auto& [key, p] : pipelines)
      if (p) vkDestroyPipeline(d, p, nullptr);
    pipelines.clear();
    if (queries) vkDestroyQueryPool(d, queries, nullptr);
    if (fence) vkDestroyFence(d, fence, nullptr);
    if (command_pool) vkDestroyCommandPool(d, command_pool, nullptr);
    if (descriptor_pool) vkDestroyDescriptorPool(d, descriptor_pool, nullptr);
    for (VkShaderModule m : modules)
      if (m) vkDestroyShaderModule(d, m, nullptr);
    for (VkShaderModule m : modules_f64)
      if (m) vkDestroyShaderModule(d, m, nullptr);
    modules_f64.fill(VK_NULL_HANDLE);
    if (layout) vkDestroyPipelineLayout(d, layout, nullptr);
    if (set_layout) vkDestroyDescriptorSetLayout(d, set_layout, nullptr);
    queries = VK_NULL_HANDLE, fence = VK_NULL_HANDLE, command_pool = VK_NULL_HANDLE;
    descriptor_pool = VK_NULL_HANDLE, layout = VK_NULL_HANDLE, set_layout = VK_NULL_HANDLE;
    modules.fill(VK_NULL_HANDLE);
  }

  const GpuContext& c_;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  std::array<VkShaderModule, STAGE_COUNT> modules{};
  std::array<VkShaderModule, STAGE_COUNT> modules_f64{};  // SETUP, RASTER, RESOLVE: FLOAT64_EDGES builds
  // (stage, mode (resolve only), clipping, subpixel bits, 32-bit edges, float edges) -> pipeline,
  // made on first use
  // and the frame plan's bits) -> pipeline, made on first use
  std::map<std::tuple<int, std::uint32_t, bool, int, bool, std::uint32_t, std::uint32_t>, VkPipeline> pipelines;
  std::uint32_t plan_ = PLAN_ALL;
  VkDescriptorPool descriptor_pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkCommandPool command_pool = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  VkQueryPool queries = VK_NULL_HANDLE;
};

namespace {

void copy4(float out[4], glm::vec3 v) { out[0] = v.x, out[1] = v.y, out[2] = v.z, out[3] = 0.0f; }

// A small-edge extent of `units` at `bits` subpixel bits, for the left-out reason: "127 pixels",
// or below a pixel "2047/4096 pixel".
std::string extent_text(int units, int bits) {
  const int pixels = units >> bits;
  if (pixels >= 1) return std::to_string(pixels) + (pixels == 1 ? " pixel" : " pixels");
  return std::to_string(units) + "/" + std::to_string(1 << bits) + " pixel";
}

// Where an object's vertices, triangles and texels sit in the concatenated device arrays.
struct Placement {
  std::uint32_t first_vertex, vertex_count, first_triangle, triangle_count;
  std::uint32_t texel_offset = 0, texture_width = 0, texture_height = 0;  // width 0: no texture
};

}  // namespace

// The scene's meshes and textures in the device's input layout: vertices and triangles
// concatenated in draw order (global triangle index = position in this order, as on the CPU),
// each texture packed once. It depends only on the meshes and textures, so it is built and
// uploaded when they change, not every frame; `meshes` and `textures` keep them alive, so
// comparing pointers is safe.
struct SceneGeometry {
  std::vector<std::shared_ptr<const Mesh>> meshes;
  std::vector<std::shared_ptr<const Texture>> textures;  // null where the object draws untextured
  std::vector<Placement> placements;
  std::vector<float> positions, normals, uvs;
  std::vector<std::uint32_t> indices, texels;

  bool holds(const LoadedScene& loaded) const {
    if (loaded.objects.size() != meshes.size()) return false;
    for (std::size_t i = 0; i < meshes.size(); ++i)
      if (loaded.objects[i].mesh != meshes[i] || drawn_texture(loaded.objects[i]) != textures[i]) return false;
    return true;
  }
  static std::shared_ptr<const Texture> drawn_texture(const LoadedObject& object) {
    return object.mesh->has_uvs ? object.texture : nullptr;  // as cpu/renderer.cpp
  }
};

namespace {

SceneGeometry flatten_geometry(const LoadedScene& loaded) {
  SceneGeometry g;
  std::map<const Texture*, std::uint32_t> texel_offsets;
  std::uint32_t first_vertex = 0, first_triangle = 0;
  for (const LoadedObject& object : loaded.objects) {
    const Mesh& mesh = *object.mesh;
    if (std::uint64_t(first_vertex) + mesh.positions.size() > UINT32_MAX / 3 ||
        std::uint64_t(first_triangle) + mesh.triangles.size() > MAX_GPU_TRIANGLES)
      throw DeviceError("scene too large for the gpu backend (at most " + std::to_string(MAX_GPU_TRIANGLES) + " triangles)");
    Placement p{first_vertex, std::uint32_t(mesh.positions.size()), first_triangle, std::uint32_t(mesh.triangles.size())};
    const std::shared_ptr<const Texture> texture = SceneGeometry::drawn_texture(object);
    if (texture) {
      auto [it, fresh] = texel_offsets.emplace(texture.get(), std::uint32_t(g.texels.size()));
      if (fresh) {
        const std::size_t n = std::size_t(texture->width) * std::size_t(texture->height);
        if (g.texels.size() + n > UINT32_MAX) throw DeviceError("textures too large for the gpu backend");
        g.texels.reserve(g.texels.size() + n);
        for (std::size_t k = 0; k < n; ++k) {
          const std::uint8_t* c = &texture->rgb[3 * k];
          g.texels.push_back(std::uint32_t(c[0]) | std::uint32_t(c[1]) << 8 | std::uint32_t(c[2]) << 16);
        }
      }
      p.texel_offset = it->second;
      p.texture_width = std::uint32_t(texture->width);
      p.texture_height = std::uint32_t(texture->height);
    }
    g.meshes.push_back(object.mesh);
    g.textures.push_back(texture);
    g.placements.push_back(p);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      for (int k = 0; k < 3; ++k) g.positions.push_back(mesh.positions[i][k]);
      for (int k = 0; k < 3; ++k) g.normals.push_back(mesh.normals[i][k]);
      for (int k = 0; k < 2; ++k) g.uvs.push_back(mesh.uvs[i][k]);
    }
    for (const glm::uvec3& tri : mesh.triangles)
      for (int k = 0; k < 3; ++k) g.indices.push_back(first_vertex + tri[k]);
    first_vertex += p.vertex_count;
    first_triangle += p.triangle_count;
  }
  return g;
}

// The per-frame part: each object's transforms and light at this angle, and the frame's counts.
std::vector<GpuObject> frame_objects(const LoadedScene& loaded, const SceneGeometry& g, float angle_deg, RenderResult& r) {
  const Scene& scene = loaded.scene;
  const FrameTransforms frame = frame_transforms(scene);
  std::vector<GpuObject> objects;
  for (std::size_t i = 0; i < loaded.objects.size(); ++i) {
    const LoadedObject& object = loaded.objects[i];
    const Placement& p = g.placements[i];
    add_object(object, p.first_triangle, r);

    const ObjectTransforms t = object_transforms(object.desc, angle_deg, frame, scene.light);
    GpuObject o{};
    o.model_to_window = t.model_to_window;
    o.to_light_frame = t.to_light_frame;
    o.normal_to_light_frame = t.normal_to_light_frame;
    copy4(o.light_position, t.light_position);
    copy4(o.diffuse, object.desc.diffuse);
    copy4(o.intensity, scene.light.intensity);
    o.first_vertex = p.first_vertex;
    o.vertex_count = p.vertex_count;
    o.first_triangle = p.first_triangle;
    o.triangle_count = p.triangle_count;
    o.wire_colour = pack_rgb(object.desc.diffuse);
    o.texel_offset = p.texel_offset;
    o.texture_width = p.texture_width;
    o.texture_height = p.texture_height;
    objects.push_back(o);
  }
  return objects;
}

}  // namespace
}  // namespace gpu

using namespace gpu;

GpuRenderer::GpuRenderer(const GpuOptions& options)
    : context_(std::make_unique<GpuContext>(options.device, options.validation.value_or(validation_requested()))),
      work_items_cap_(options.max_work_items),
      pipelines_(std::make_unique<Pipelines>(*context_)),
      buffers_(std::make_unique<Buffers>(*context_)),
      work_capacity_(std::uint32_t(std::min<std::uint64_t>(std::max<std::uint32_t>(options.initial_work_items, 1), max_work_items()))),
      clip_capacity_(std::uint32_t(std::min<std::uint64_t>(std::max<std::uint32_t>(options.initial_clip_parts, 1), max_clip_parts()))) {
#ifdef RASTER_LEAK_SWITCH
  // Sanitizer builds only: RASTER_TEST_LEAK=1 leaks one allocation here, so the asan run can show
  // that LeakSanitizer still reports the project's own leaks with the driver kept loaded
  // (tests/gpu/CMakeLists.txt, gpu.asan.deliberate_leak_is_caught).
  if (const char* leak = std::getenv("RASTER_TEST_LEAK"); leak && std::strcmp(leak, "1") == 0) {
    static char* volatile dropped;  // volatile: the allocation and the drop are not optimised away
    dropped = new char[64];
    dropped[0] = 1;
    dropped = nullptr;
  }
#endif
}

GpuRenderer::~GpuRenderer() {
  if (context_) vkDeviceWaitIdle(context_->device());
  buffers_.reset();
  pipelines_.reset();
}

std::uint64_t GpuRenderer::max_work_items() const {
  const std::uint64_t range = context_->properties().limits.maxStorageBufferRange / 8;  // 8 bytes a work item
  return work_items_cap_ != 0 ? std::min(range, work_items_cap_) : range;
}

std::uint64_t GpuRenderer::max_clip_parts() const {
  return context_->properties().limits.maxStorageBufferRange / sizeof(GpuClipPart);
}

void GpuRenderer::set_numeric(int subpixel_bits, float guard_band_pixels, bool edge32, std::uint32_t float_edges) {
  // Snapped |X| <= 2^29 and samples below 2^(14 + bits) keep every edge product below 2^62 and
  // a clipped polygon's twice-area below 2^61 (numerics.md, the range proof).
  if (subpixel_bits < 1 || subpixel_bits > 16 || !(guard_band_pixels > 0.0f) ||
      double(guard_band_pixels) * std::ldexp(1.0, subpixel_bits) > std::ldexp(1.0, 29))
    throw std::invalid_argument("fixed point of " + std::to_string(subpixel_bits) + " bits with a guard band of " +
                                std::to_string(guard_band_pixels) + " pixels can overflow int64");
  subpixel_bits_ = subpixel_bits;
  guard_band_ = guard_band_pixels;
  edge32_ = edge32;
  if (float_edges == 3 && !context_->has_float64())
    throw DeviceError("the float64 variant needs shaderFloat64, which " + device_name() + " does not have");
  float_edges_ = float_edges > 4 ? 0 : float_edges;
}

bool GpuRenderer::has_float64() const { return context_->has_float64(); }
bool GpuRenderer::writes_colour_in_place() const { return context_->imports_host_memory(); }

std::string GpuRenderer::device_name() const { return context_->properties().deviceName; }

RenderResult GpuRenderer::render(const LoadedScene& loaded, Mode mode, float angle_deg, const FrameRequest& request) {
  RenderResult r;
  render(loaded, mode, angle_deg, r, request);
  return r;
}

void GpuRenderer::render(const LoadedScene& loaded, Mode mode, float angle_deg, RenderResult& r, const FrameRequest& request) {
  const Scene& scene = loaded.scene;
  // The plan applies to the fixed-point grids, the contract's and the study's fixed variants'
  // (the same pipelines, specialised to their bits); the 32-bit wrapping and float variants run whole.
  const bool int64_edges = !edge32_ && float_edges_ == 0;
  // The plan, and the gpu's own left-out items below, apply to planned frames of those.
  const bool leaving_out = !request.full && int64_edges;
  const FixedGrid grid{subpixel_bits_, guard_band_};
  const FramePlan plan = plan_frame(loaded, mode, angle_deg, request.outputs, !leaving_out, grid);
  begin_frame(mode, r);
  Framebuffer& fb = r.framebuffer;
  if (fb.width != scene.width || fb.height != scene.height || fb.has_depth() != plan.write_depth ||
      fb.has_ids() != plan.write_ids || fb.has_texels() != plan.write_texels)
    fb.resize(scene.width, scene.height, plan.write_depth, plan.write_ids, plan.write_texels);  // overwritten below
  RenderStats& s = r.stats;
  s.backend = "gpu";
  s.left_out = plan.left_out;
  const auto start = std::chrono::steady_clock::now();
  Buffers& b = *buffers_;
  if (!geometry_ || !geometry_->holds(loaded)) {
    geometry_.reset();  // kept only once every upload succeeded
    auto fresh = std::make_unique<SceneGeometry>(flatten_geometry(loaded));
    b.upload(BINDING_POSITIONS, fresh->positions, "positions");
    b.upload(BINDING_NORMALS, fresh->normals, "normals");
    b.upload(BINDING_UVS, fresh->uvs, "uvs");
    b.upload(BINDING_INDICES, fresh->indices, "indices");
    b.upload(BINDING_TEXELS, fresh->texels, "texels");
    geometry_ = std::move(fresh);
  }
  const SceneGeometry& g = *geometry_;
  std::vector<GpuObject> objects = frame_objects(loaded, g, angle_deg, r);
  const bool wireframe = mode == Mode::wireframe;

  GpuParams params{};
  params.width = std::uint32_t(scene.width);
  params.height = std::uint32_t(scene.height);
  params.mode = std::uint32_t(mode);
  params.object_count = std::uint32_t(objects.size());
  params.vertex_count = std::uint32_t(g.positions.size() / 3);
  params.triangle_count = std::uint32_t(g.indices.size() / 3);
  params.tiles_x = (params.width + TILE_SIZE - 1) / TILE_SIZE;
  params.background = pack_rgb(scene.background);
  params.guard_band = guard_band_;
  params.small_edge_extent = gpu::small_edge_extent(subpixel_bits_);
  const FrameTransforms frame = frame_transforms(scene);
  params.near_w = frame.perspective ? frame.near : 0.0f;
  const std::uint64_t pixels = std::uint64_t(params.width) * params.height;

  b.ensure(BINDING_VERTICES_OUT, std::uint64_t(params.vertex_count) * sizeof(GpuVertex), "window vertices");
  b.ensure(BINDING_SETUP, std::uint64_t(params.triangle_count) * sizeof(GpuTriangle), "triangle setup");
  b.ensure(BINDING_SHADE, std::uint64_t(params.triangle_count) * SHADE_RECORD * 16, "shade records");
  b.ensure(BINDING_COUNTERS, COUNTER_COUNT * sizeof(std::uint64_t), "counters");
  b.ensure(BINDING_DEPTH_KEYS, pixels * sizeof(std::uint64_t), "depth keys");
  b.ensure(BINDING_COLOUR, pixels * 4, "colour");
  b.ensure(BINDING_DEPTH, pixels * 4, "depth");
  b.ensure(BINDING_ID, pixels * 4, "id");
  b.ensure(BINDING_WIRE_LAST, pixels * 4, "wireframe");
  b.ensure(BINDING_TEXEL, pixels * 4, "texel");
  // The colour read-back copy left out: where the device works in host memory, the caller's
  // colour buffer is the frame's, imported for this frame and released after it (the
  // descriptors then point back at the renderer's own, rewritten next frame).
  struct ReleaseColourImport {
    Buffers& b;
    ~ReleaseColourImport() {
      if (b.colour_import) release_host_import(b.context->device(), b.colour_import), b.changed = true;
    }
  } release_colour_import{b};
  if (leaving_out) {
    b.colour_import = import_host_range(*context_, fb.colour.data(), pixels * 4,
                                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    b.colour_bytes = pixels * 4;
    if (b.colour_import) b.changed = true;
  }
  // No resolve at all where the plan proved one fragment a pixel (the depth test left out) and
  // only colour is returned: the raster shades each fragment with the resolve's functions.
  const bool raster_colours = leaving_out && !wireframe && !plan.depth_test && !plan.write_ids &&
                              !plan.write_texels && !plan.write_depth;
  // Else the resolve only where binning put work (wireframe has no binning; --full and the
  // study's variants resolve every pixel).
  const bool tiled = leaving_out && !wireframe && !raster_colours;
  const std::uint64_t tile_count = std::uint64_t(params.tiles_x) * ((params.height + TILE_SIZE - 1) / TILE_SIZE);
  b.ensure(BINDING_TILES, (TILES_HEADER + 2 * tile_count) * 4, "tiles");
  // Wireframe without a resolve where no ids are returned: the outlines object by object, each
  // storing its colour, so the last object drawn at a pixel gives its colour, as on the CPU.
  const bool wire_direct = leaving_out && wireframe && !plan.write_ids;
  // The buffers the resolve would have written everywhere are filled before the frame instead.
  const bool prefilled = tiled || wire_direct || raster_colours;
  // Where the colour buffer is the caller's host memory, the host fills its first half while the
  // device fills the rest: lavapipe runs a fill on its queue's one thread, and the host would
  // wait for it anyway (docs/gpu.md).
  const std::uint64_t host_filled = prefilled && b.colour_import ? pixels / 2 : 0;
  // Binning planned: setup bins each triangle it keeps (no binning pass), and a triangle whose box
  // fits a tile's size is one work item, whatever tiles it straddles.
  const bool planned_binning = leaving_out && !wireframe;
  // Setup records without the snapped vertices (read from the shade record) and vertex indices.
  const bool lean_records = planned_binning && plan.barycentrics;
  // The tiled resolve takes four pixels of a row an invocation where rows are whole groups of four.
  static_assert(TILE_SIZE * TILE_SIZE % (4 * LOCAL_SIZE) == 0, "a tile is whole workgroups of four pixels an invocation");
  const bool wide_resolve = tiled && params.width % 4 == 0;
  // Split tiles: a depth-tested frame of several objects, one of them covering each pixel at most
  // once, colour only. Binning marks each tile with its objects' bits; a tile only such an object
  // reaches is shaded by the raster (one fragment a pixel), the others keyed and resolved.
  const bool split_tiles = tiled && planned_binning && plan.depth_test && objects.size() > 1 && !plan.write_depth &&
                           !plan.write_ids && !plan.write_texels &&
                           std::find(plan.covers_once.begin(), plan.covers_once.end(), true) != plan.covers_once.end();
  // The raster that shades stores whole groups of four pixels of a row where rows are whole
  // groups and no fragment is dropped by the near/far test.
  const bool quad_stores = (raster_colours || split_tiles) && params.width % 4 == 0 && !plan.near_far_test;
  for (std::size_t i = 0; i < objects.size(); ++i)
    objects[i].tile_bit = !split_tiles ? 1u : plan.covers_once[i] && i < TILE_OBJECT_BITS ? 1u << i : TILE_KEYED;
  b.upload(BINDING_OBJECTS, objects, "objects");
  const std::uint32_t bits = plan_bits(plan) | (tiled ? PLAN_TILED_RESOLVE : 0) | (wire_direct ? 0 : PLAN_WIRE_RESOLVE) |
                             (raster_colours ? 0 : PLAN_RESOLVE) |
                             (planned_binning ? PLAN_FUSED_BINNING | PLAN_WHOLE_BOXES | PLAN_ROW_RUNS : 0) |
                             (wide_resolve ? PLAN_WIDE_RESOLVE : 0) | (lean_records ? PLAN_LEAN_RECORDS : 0) |
                             (split_tiles ? PLAN_SPLIT_TILES : 0) | (quad_stores ? PLAN_QUAD_STORES : 0);
  Pipelines& p = *pipelines_;
  p.set_plan(bits);
  const std::uint64_t max_items = max_work_items();

  // First submission: clear, vertex stage, triangle setup, binning. Repeated with a larger
  // work or clip buffer while the binning or setup counter says the buffer was too small.
  regrows_ = 0;
  const std::uint64_t* counters = b.view<std::uint64_t>(BINDING_COUNTERS);
  // Without clipping first, unless the last frame clipped; setup counts the triangles that need
  // it either way, and the pipelines without it draw none of them, so then the submission runs
  // again with clipping.
  bool clipping = clipping_ || frame.perspective;  // perspective: every triangle goes through the clip
  const std::uint64_t max_parts = max_clip_parts();
  for (;;) {
    b.ensure(BINDING_WORK, std::uint64_t(work_capacity_) * 8, "work items");
    b.ensure(BINDING_CLIP_PARTS, std::uint64_t(clip_capacity_) * sizeof(GpuClipPart), "clipped triangles");
    if (b.changed) p.write_descriptors(b), b.changed = false;
    params.work_capacity = work_capacity_;
    params.clip_capacity = clip_capacity_;
    p.begin();
    p.reset_timestamps();
    vkCmdFillBuffer(p.cmd, b.b[BINDING_COUNTERS].buffer, 0, VK_WHOLE_SIZE, 0);
    if (wireframe && !wire_direct) {
      vkCmdFillBuffer(p.cmd, b.b[BINDING_ID].buffer, 0, pixels * 4, ID_NONE);
      vkCmdFillBuffer(p.cmd, b.b[BINDING_WIRE_LAST].buffer, 0, pixels * 4, 0);
    } else if (!wireframe && (request.full || b.depth_keys_cleared < pixels)) {
      // All ones: index ID_NONE, and above every fragment's key, since fragments have z < 1.
      vkCmdFillBuffer(p.cmd, b.b[BINDING_DEPTH_KEYS].buffer, 0, pixels * 8, 0xffffffffu);
    }
    if (tiled) {
      // No tile listed yet; the dispatch command's y and z. The pixels the resolve will not
      // visit get what it writes for an empty pixel (shading.comp).
      VkBuffer tiles = b.b[BINDING_TILES].buffer;
      // (Disjoint ranges: transfers without a barrier between them must not overlap.)
      vkCmdFillBuffer(p.cmd, tiles, 0, 4, 0);
      vkCmdFillBuffer(p.cmd, tiles, 4, 4, std::uint32_t(TILE_SIZE * TILE_SIZE) / LOCAL_SIZE / (wide_resolve ? 4 : 1));
      vkCmdFillBuffer(p.cmd, tiles, 8, 4, 1);
      vkCmdFillBuffer(p.cmd, tiles, 12, (TILES_HEADER - 3 + tile_count) * 4, 0);
    }
    if (prefilled) {
      vkCmdFillBuffer(p.cmd, b.colour_buffer(), b.colour_offset() + host_filled * 4, (pixels - host_filled) * 4,
                      params.background);
      if (plan.write_depth) vkCmdFillBuffer(p.cmd, b.b[BINDING_DEPTH].buffer, 0, pixels * 4, 0x3f800000u);  // 1.0f
      if (plan.write_ids) vkCmdFillBuffer(p.cmd, b.b[BINDING_ID].buffer, 0, pixels * 4, ID_NONE);
      if (plan.write_texels) vkCmdFillBuffer(p.cmd, b.b[BINDING_TEXEL].buffer, 0, pixels * 4, ID_NONE);
    }
    p.barrier();
    p.timestamp(0);
    p.dispatch(VERTEX, clipping, subpixel_bits_, edge32_, float_edges_, params, params.vertex_count);
    p.barrier();
    p.timestamp(1);
    p.dispatch(SETUP, clipping, subpixel_bits_, edge32_, float_edges_, params, params.triangle_count);
    p.barrier();
    p.timestamp(2);
    if (!wireframe && !planned_binning) p.dispatch(BINNING, clipping, subpixel_bits_, edge32_, float_edges_, params, params.triangle_count);
    if (split_tiles) p.dispatch(TILE_LIST, clipping, subpixel_bits_, edge32_, float_edges_, params, tile_count);
    p.host_barrier();
    p.timestamp(3);
    p.submit();
    std::fill_n(fb.colour.data(), host_filled, params.background);  // while the device fills the rest
    p.wait();
    if (!clipping && counters[COUNTER_CLIPPED] > 0) {
      clipping = true;
      ++regrows_;
      continue;
    }
    const std::uint64_t parts = counters[COUNTER_CLIP_PARTS];
    if (parts > clip_capacity_) {  // binning skipped the clipped triangles: grow and re-run
      if (parts > max_parts)
        throw DeviceError("guard-band clipping needs " + std::to_string(parts) + " clipped triangles, more than the device's storage buffer range holds (" +
                          std::to_string(max_parts) + ")");
      clip_capacity_ = std::uint32_t(std::min<std::uint64_t>(std::max<std::uint64_t>(parts, 2ull * clip_capacity_), max_parts));
      ++regrows_;
      continue;
    }
    // Split tiles: room between the two ends for the keyed copies (at most the back's count),
    // where the device's storage buffer range allows.
    const std::uint64_t needed = counters[COUNTER_WORK_ITEMS] + counters[COUNTER_BACK_ITEMS];
    const std::uint64_t with_copies = needed + (split_tiles ? counters[COUNTER_BACK_ITEMS] : 0);
    const std::uint64_t wanted = with_copies <= max_items ? with_copies : needed;
    if (wanted <= work_capacity_) break;
    if (wanted > max_items)
      throw DeviceError("binning needs " + std::to_string(wanted) + " work items, more than the device's storage buffer range holds (" +
                        std::to_string(max_items) + ")");
    work_capacity_ = std::uint32_t(std::min<std::uint64_t>(std::max<std::uint64_t>(wanted, 2ull * work_capacity_), max_items));
    ++regrows_;
  }
  s.culled_back_facing = counters[COUNTER_BACK_FACING];
  s.culled_degenerate = counters[COUNTER_DEGENERATE];
  clipping_ = counters[COUNTER_CLIPPED] > 0;
  s.culled_outside = counters[COUNTER_OUTSIDE];
  s.clipped_guard_band = counters[COUNTER_CLIPPED];
  s.clipped_near = counters[COUNTER_NEAR];
  s.rejected_non_finite = counters[COUNTER_NON_FINITE];
  // The raster's items: from the buffer's start, then (split tiles' single-cover objects) its end.
  params.work_front = std::uint32_t(counters[COUNTER_WORK_ITEMS]);
  params.work_count = std::uint32_t(counters[COUNTER_WORK_ITEMS] + counters[COUNTER_BACK_ITEMS]);
  // Arithmetic: 32-bit edge values when setup found no triangle too large for them (and none
  // clipped), decided here since only setup knows the extents.
  const bool small_edges = leaving_out && !wireframe && !clipping && counters[COUNTER_LARGE_EDGES] == 0;
  // Split tiles' keyed raster over the front and the copies the shading raster makes, where they
  // fit between the two ends and its grid in one row of workgroups (gpu_shared.h).
  const std::uint64_t front = counters[COUNTER_WORK_ITEMS], back = counters[COUNTER_BACK_ITEMS];
  const bool keyed_copies = split_tiles && front + 2 * back <= work_capacity_ &&
                            (front + back + LOCAL_SIZE - 1) / LOCAL_SIZE <= context_->properties().limits.maxComputeWorkGroupCount[0];
  if (tiled)
    s.left_out.push_back({"resolve of untouched tiles",
                          "binning listed the 16x16 tiles that some triangle's box touches; the others keep the background, filled"});
  if (planned_binning) {
    s.left_out.push_back({"binning pass", "setup bins each triangle it keeps, from the box in its registers"});
    s.left_out.push_back({"binning of small triangles by tile",
                          "a triangle whose pixel box is at most 32x32 is one work item, walked whole, whatever tiles it straddles"});
    s.left_out.push_back({"pixels of a row outside its covered run",
                          "a row's covered pixels are one run (three half-lines of x meet in one interval): the raster walks from its first to its last"});
  }
  if (lean_records)
    s.left_out.push_back({"vertex positions and indices in the setup record",
                          "the raster reads the shade record's 32-bit copies of the snapped vertices (exact inside the guard band); only the wireframe reads the indices"});
  if (plan.face_lighting && !plan.vertex_lighting)  // common.glsl's light_frame_vertices()
    s.left_out.push_back({"face lighting from the model positions",
                          "the mode has no Gouraud colour: the vertex stage puts each vertex in the lighting frame once, where the colour would be, and setup lights each face from its corners"});
  if (wide_resolve)
    s.left_out.push_back({"one resolve invocation a pixel",
                          "the width is a multiple of 4: each invocation resolves four pixels of a row, one vector access for the four"});
  if (raster_colours)
    s.left_out.push_back({"resolve", "one fragment a pixel (no depth test) and only colour asked for: the raster shades each fragment and stores its colour"});
  if (wire_direct)
    s.left_out.push_back({"wireframe resolve",
                          "no triangle ids were asked for: the outlines are drawn object by object, storing their colour"});
  if (small_edges)
    s.left_out.push_back({"64-bit edge functions",
                          "every kept triangle spans at most " + extent_text(params.small_edge_extent, subpixel_bits_) +
                              ", so every edge value fits in 31 bits"});
  if (split_tiles)
    s.left_out.push_back({"depth test and resolve of tiles one object covers once",
                          "setup marked each tile with the objects whose triangles touch it; a tile only an object whose front faces cover each pixel once reaches gets one fragment a pixel: the raster shades it"});
  if (keyed_copies)
    s.left_out.push_back({"keyed raster over the single-cover objects' items",
                          "the shading raster copied for it only the items that reach a keyed tile, and counted its grid on the device (an indirect dispatch)"});
  if (quad_stores)
    s.left_out.push_back({"one colour store a pixel where the raster shades",
                          "rows are whole groups of four pixels and no fragment is dropped: each covered group of four of a row is stored as one vector"});
  const std::uint32_t keyed_bits = (small_edges ? bits & ~PLAN_EDGES64 : bits) | (keyed_copies ? PLAN_KEYED_COPIES : 0);
  // The split frame's shading raster: one fragment a pixel, no depth test, no resolve. It draws
  // only the single-cover objects: no texture sampling where none of them has a texture (white
  // texels), and no weights where then nothing is interpolated and no depth clipped.
  bool shading_textured = false;
  for (const GpuObject& o : objects) shading_textured = shading_textured || (o.tile_bit < TILE_KEYED && o.texture_width != 0);
  const bool shading_texture = has_texture_pass(mode) && shading_textured;
  const bool shading_interpolates = plan.near_far_test || mode == Mode::depth || has_gouraud_pass(mode) || shading_texture;
  const std::uint32_t shading_bits = keyed_bits & ~(PLAN_RESOLVE | PLAN_DEPTH_TEST) &
                                     ~(shading_texture ? 0u : PLAN_TEXTURE) & ~(shading_interpolates ? 0u : PLAN_BARYCENTRICS);
  if (split_tiles && has_texture_pass(mode) && !shading_texture)
    s.left_out.push_back({"texture sampling in the single-cover tiles", "no object drawn there has a texture: its texels are white"});
  p.set_plan(keyed_bits);

  // Second submission: rasterize the work items (or draw the outlines), then resolve and shade.
  const std::uint64_t keys_cleared = std::max(b.depth_keys_cleared, pixels);  // filled, or cleared before
  if (!wireframe) b.depth_keys_cleared = 0;  // until the resolve has put them back
  p.begin();
  p.timestamp(4);
  if (wire_direct) {
    for (const GpuObject& o : objects) {  // in draw order; each object's stores before the next's
      GpuParams object_params = params;
      object_params.first_triangle = o.first_triangle;
      object_params.triangle_count = o.triangle_count;
      p.dispatch(WIREFRAME, clipping, subpixel_bits_, edge32_, float_edges_, object_params, 3ull * o.triangle_count);
      p.barrier();
    }
  } else if (wireframe) {
    p.dispatch(WIREFRAME, clipping, subpixel_bits_, edge32_, float_edges_, params, 3ull * params.triangle_count);
  } else {
    VkBuffer tiles = b.b[BINDING_TILES].buffer;
    if (keyed_copies) {  // the keyed raster's command before any copy: the front's groups
      const std::uint32_t command[3] = {std::uint32_t((front + LOCAL_SIZE - 1) / LOCAL_SIZE), 1, 1};
      vkCmdUpdateBuffer(p.cmd, tiles, TILES_KEYED_COMMAND * 4, sizeof command, command);
      p.barrier();
    }
    if (split_tiles) {  // the single-cover tiles' pixels (the two rasters' pixels are apart)
      p.set_plan(shading_bits);
      GpuParams single_cover = params;  // only the single-cover objects' items, at the buffer's end
      single_cover.work_front = 0;
      single_cover.work_count = std::uint32_t(back);
      single_cover.copies_first = std::uint32_t(front);
      p.dispatch(p.raster(mode, clipping, subpixel_bits_, edge32_, float_edges_), single_cover, single_cover.work_count);
      p.set_plan(keyed_bits);
    }
    if (keyed_copies) {  // the front, then the copies after it, all from the buffer's start
      GpuParams keyed = params;
      keyed.work_front = work_capacity_;
      keyed.copies_first = std::uint32_t(front);
      p.barrier();
      p.dispatch_indirect(p.raster(mode, clipping, subpixel_bits_, edge32_, float_edges_), keyed, tiles,
                          TILES_KEYED_COMMAND * 4);
    } else {
      p.dispatch(p.raster(mode, clipping, subpixel_bits_, edge32_, float_edges_), params, params.work_count);
    }
  }
  p.barrier();
  p.timestamp(5);
  if (!wire_direct && !raster_colours) {
    const VkPipeline resolve = p.resolve(mode, clipping, subpixel_bits_, edge32_, float_edges_);
    if (tiled) p.dispatch_indirect(resolve, params, b.b[BINDING_TILES].buffer, 0);
    else p.dispatch_pixels(resolve, params);
  }
  p.host_barrier();
  p.timestamp(6);
  p.submit_and_wait();
  if (!wireframe) b.depth_keys_cleared = keys_cleared;

  if (b.colour_import)
    s.left_out.push_back({"colour read-back copy",
                          "the device works in host memory: the caller's colour buffer was imported (VK_EXT_external_memory_host) and written in place"});
  else
    std::memcpy(fb.colour.data(), b.b[BINDING_COLOUR].mapped, pixels * 4);
  if (plan.write_depth) std::memcpy(fb.depth.data(), b.b[BINDING_DEPTH].mapped, pixels * 4);
  if (plan.write_ids) std::memcpy(fb.id.data(), b.b[BINDING_ID].mapped, pixels * 4);
  if (plan.write_texels) std::memcpy(fb.texel.data(), b.view<std::uint32_t>(BINDING_TEXEL), pixels * 4);
  s.stage_ms = p.stage_ms(wireframe, planned_binning, split_tiles);
  s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  context_->throw_on_validation_messages();
}

RenderResult render_gpu(const LoadedScene& scene, Mode mode, float angle_deg, const GpuOptions& options) {
  GpuRenderer renderer(options);
  return renderer.render(scene, mode, angle_deg);
}

}  // namespace ro
