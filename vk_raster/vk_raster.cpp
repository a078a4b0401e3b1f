#include "vk_raster.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "command_recorder.h"
#include "gpu_context.h"  // validation_requested
#include "mapped_buffer.h"
#include "packed_texels.h"
#include "transforms.h"
#include "vk_raster_frame.h"
#include "vk_raster_pipeline.h"

namespace ro {
namespace gpu {

// Timestamps: 0 before the render pass, 1 after it, 2 after the read-back copies.
constexpr std::uint32_t VKR_TIMESTAMPS = 3;

// Host-visible buffers (grown as needed, half as much again), and the frame's command buffer.
struct VkRasterBuffers {
  const VkRasterDevice& d;
  MappedBuffer vertices, indices, lines, texels, faceted, readback;
  CommandRecorder recorder;
  std::vector<const Texture*> packed_textures;  // what `texels` holds, per object (null: none)
  std::vector<std::uint32_t> texel_offsets;

  explicit VkRasterBuffers(const VkRasterDevice& device) : d(device), recorder(device, VKR_TIMESTAMPS) {}
  ~VkRasterBuffers() {
    for (MappedBuffer* b : {&vertices, &indices, &lines, &texels, &faceted, &readback}) destroy_mapped_buffer(d.device(), *b);
  }
  void ensure(MappedBuffer& b, VkDeviceSize bytes, VkBufferUsageFlags usage, const char* what) {
    ensure_mapped_buffer(d.device(), d.memory_properties(), b, bytes, usage, what, true);
  }
  template <class T>
  void upload(MappedBuffer& b, const std::vector<T>& data, VkBufferUsageFlags usage, const char* what) {
    ensure(b, data.size() * sizeof(T), usage, what);
    if (!data.empty()) std::memcpy(b.mapped, data.data(), data.size() * sizeof(T));
  }
  // The scene's textures packed once (texel 0 unused), as the gpu backend packs them.
  void pack_textures(const LoadedScene& loaded) {
    std::vector<const Texture*> textures;
    for (const LoadedObject& o : loaded.objects) textures.push_back(o.mesh->has_uvs ? o.texture.get() : nullptr);
    if (textures == packed_textures && texels.buffer) return;
    std::vector<std::uint32_t> packed{0};
    texel_offsets.clear();
    for (const Texture* t : textures) {
      texel_offsets.push_back(std::uint32_t(packed.size()));
      if (t) append_packed_texels(*t, packed);
    }
    upload(texels, packed, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "vk-raster texels");
    packed_textures = textures;
  }
};

namespace {

// The smallest k with 2^k >= the framebuffer's sides. The viewport (-2^k, -2^k, 2^(k+1),
// 2^(k+1)) has scale 2^k and offset 0, so Vulkan's viewport transform of x * 2^-k is x exactly.
int viewport_exponent(int width, int height, const VkPhysicalDeviceLimits& limits) {
  int k = 0;
  while ((1 << k) < std::max(width, height)) ++k;
  const float side = std::ldexp(1.0f, k + 1);
  if (side > float(limits.maxViewportDimensions[0]) || side > float(limits.maxViewportDimensions[1]) ||
      -side / 2 < limits.viewportBoundsRange[0] || side / 2 > limits.viewportBoundsRange[1])
    throw DeviceError("vk-raster maps the window exactly with a viewport of twice the framebuffer's side rounded up to a power "
                      "of two (" + std::to_string(int(side)) + "), beyond this device's maxViewportDimensions (" +
                      std::to_string(limits.maxViewportDimensions[0]) + "); use a smaller --size");
  return k;
}

// The render pass: clears, then one draw per object (the wireframe's two passes, each over every object).
void record_draws(VkCommandBuffer cmd, VkRasterPipelines& p, const VkRasterBuffers& b, FrameInput& in, const Scene& scene,
                  Mode mode, int k) {
  const std::uint32_t W = std::uint32_t(scene.width), H = std::uint32_t(scene.height);
  std::array<VkClearValue, ATT_COUNT> clear{};
  clear[ATT_COLOUR].color.uint32[0] = pack_rgb(scene.background);
  clear[ATT_ID].color.uint32[0] = ID_NONE;
  clear[ATT_TEXEL].color.uint32[0] = ID_NONE;
  clear[ATT_DEPTH].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo rp{};
  rp.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  rp.renderPass = p.render_pass;
  rp.framebuffer = p.framebuffer;
  rp.renderArea = {{0, 0}, {W, H}};
  rp.clearValueCount = ATT_COUNT;
  rp.pClearValues = clear.data();
  vkCmdBeginRenderPass(cmd, &rp, VK_SUBPASS_CONTENTS_INLINE);
  const float half = std::ldexp(1.0f, k);
  const VkViewport viewport{-half, -half, 2 * half, 2 * half, 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, {W, H}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  const VkDescriptorSet set = p.descriptors().set();
  const VkPipelineLayout layout = p.descriptors().layout();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
  const bool wireframe = mode == Mode::wireframe;
  auto draw_all = [&](VkPipeline pipeline) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    for (ObjectDraw& d : in.draws) {
      d.push.inv_half = std::ldexp(1.0f, -k);
      vkCmdPushConstants(cmd, layout, p.descriptors().stages(), 0, sizeof d.push, &d.push);
      if (d.count == 0) continue;
      if (wireframe) vkCmdDraw(cmd, d.count, 1, d.first, 0);
      else vkCmdDrawIndexed(cmd, d.count, 1, d.first, 0, 0);
    }
  };
  const VkDeviceSize zero = 0;
  if (wireframe) {
    vkCmdBindVertexBuffers(cmd, 0, 1, &b.lines.buffer, &zero);
    draw_all(p.pipeline(VkRasterPass::wire_colour, 0));  // the last line drawn gives the colour
    draw_all(p.pipeline(VkRasterPass::wire_id, 0));      // the smallest index gives the id
  } else {
    vkCmdBindVertexBuffers(cmd, 0, 1, &b.vertices.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, b.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    draw_all(p.pipeline(VkRasterPass::triangles, std::uint32_t(mode), frame_transforms(scene).perspective));
  }
  vkCmdEndRenderPass(cmd);
}

// The four attachments into the read-back buffer, one after the other, visible to the host.
void record_read_back(CommandRecorder& r, const VkRasterPipelines& p, const MappedBuffer& readback, int W, int H) {
  const VkDeviceSize pixels = VkDeviceSize(W) * VkDeviceSize(H);
  for (int a = 0; a < ATT_COUNT; ++a) {
    VkBufferImageCopy region{};
    region.bufferOffset = VkDeviceSize(a) * pixels * 4;
    region.imageSubresource = {VkImageAspectFlags(a == ATT_DEPTH ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0, 0, 1};
    region.imageExtent = {std::uint32_t(W), std::uint32_t(H), 1};
    vkCmdCopyImageToBuffer(r.cmd(), p.images[a].image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1, &region);
  }
  r.barrier(VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
}

// Vulkan's row 0 is the top; the Framebuffer's is the bottom (y up): rows are reversed, except
// under the test-only wrong mapping, whose rows are already the contract's.
void copy_rows(const MappedBuffer& readback, Framebuffer& fb, bool no_flip) {
  const int W = fb.width, H = fb.height;
  const std::size_t pixels = std::size_t(W) * std::size_t(H), row = std::size_t(W) * 4;
  const auto* src = static_cast<const std::uint8_t*>(readback.mapped);
  void* dst[ATT_COUNT] = {fb.colour.data(), fb.id.data(), fb.texel.data(), fb.depth.data()};
  for (int a = 0; a < ATT_COUNT; ++a)
    for (int y = 0; y < H; ++y)
      std::memcpy(static_cast<std::uint8_t*>(dst[a]) + std::size_t(no_flip ? y : H - 1 - y) * row,
                  src + std::size_t(a) * pixels * 4 + std::size_t(y) * row, row);
}

}  // namespace
}  // namespace gpu

using namespace gpu;

VkRasterRenderer::VkRasterRenderer(const VkRasterOptions& options) {
  const char* env = std::getenv("RASTER_VK_RASTER_WRONG_MAPPING");
  no_flip_ = options.wrong_mapping_no_flip || (env && std::strcmp(env, "no-flip") == 0);
  device_ = std::make_unique<VkRasterDevice>(options.device, options.validation.value_or(validation_requested()));
  pipelines_ = std::make_unique<VkRasterPipelines>(*device_, no_flip_);
  buffers_ = std::make_unique<VkRasterBuffers>(*device_);
}

VkRasterRenderer::~VkRasterRenderer() {
  if (device_) vkDeviceWaitIdle(device_->device());
  buffers_.reset();
  pipelines_.reset();
}

std::string VkRasterRenderer::device_name() const { return device_->properties().deviceName; }
std::uint32_t VkRasterRenderer::sub_pixel_precision_bits() const { return device_->properties().limits.subPixelPrecisionBits; }
std::uint32_t VkRasterRenderer::sub_texel_precision_bits() const { return device_->properties().limits.subTexelPrecisionBits; }
bool VkRasterRenderer::bresenham_lines() const { return device_->bresenham_lines(); }

std::string VkRasterRenderer::describe() const {
  return device_name() + ": subPixelPrecisionBits " + std::to_string(sub_pixel_precision_bits()) + ", wireframe: " +
         (bresenham_lines() ? "Bresenham lines (VK_EXT_line_rasterization)" : "the device's default lines (no Bresenham lines)") +
         (no_flip_ ? ", WRONG MAPPING (test only: y not flipped)" : "");
}

RenderResult VkRasterRenderer::render(const LoadedScene& scene, Mode mode, float angle_deg) {
  RenderResult r;
  render(scene, mode, angle_deg, r);
  return r;
}

void VkRasterRenderer::render(const LoadedScene& loaded, Mode mode, float angle_deg, RenderResult& r) {
  const Scene& scene = loaded.scene;
  const int W = scene.width, H = scene.height;
  const int k = viewport_exponent(W, H, device_->properties().limits);
  const auto start = std::chrono::steady_clock::now();
  begin_frame(mode, r);
  r.stats.backend = "vk-raster";
  VkRasterBuffers& b = *buffers_;
  VkRasterPipelines& p = *pipelines_;
  const bool wireframe = mode == Mode::wireframe;
  b.pack_textures(loaded);

  FrameInput in;
  flip_corrections_ = 0;
  build_frame(loaded, mode, angle_deg, no_flip_, b.texel_offsets, in, r, flip_corrections_);
  if (wireframe && r.stats.triangles >= (1u << 24))
    throw DeviceError("vk-raster's wireframe keeps the smallest id with a depth of index * 2^-24: at most 2^24 triangles");
  const double host_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  b.upload(b.vertices, in.vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "vk-raster vertices");
  b.upload(b.indices, in.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "vk-raster indices");
  b.upload(b.lines, in.lines, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "vk-raster lines");
  b.upload(b.faceted, in.faceted, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "vk-raster faceted colours");
  b.ensure(b.readback, VkDeviceSize(W) * VkDeviceSize(H) * 4 * ATT_COUNT, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "vk-raster read-back");
  p.ensure_size(W, H);
  p.bind_storage(b.texels, b.faceted);

  CommandRecorder& rec = b.recorder;
  rec.begin();
  rec.timestamp(0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
  record_draws(rec.cmd(), p, b, in, scene, mode, k);
  rec.timestamp(1);
  record_read_back(rec, p, b.readback, W, H);
  rec.timestamp(2);
  rec.submit_and_wait();

  Framebuffer& fb = r.framebuffer;
  if (fb.width != W || fb.height != H) fb.resize(W, H);
  copy_rows(b.readback, fb, no_flip_);
  if (wireframe) std::fill(fb.depth.begin(), fb.depth.end(), 1.0f);  // its depth held ids; the contract's stays 1.0
  r.stats.stage_ms = {{"host", host_ms}};
  if (rec.has_timestamps()) {
    r.stats.stage_ms.push_back({"draw", rec.ms_between(0, 1)});
    r.stats.stage_ms.push_back({"readback", rec.ms_between(1, 2)});
  }
  r.stats.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  device_->throw_on_validation_messages();
}

RenderResult render_vk_raster(const LoadedScene& scene, Mode mode, float angle_deg, const VkRasterOptions& options) {
  VkRasterRenderer renderer(options);
  return renderer.render(scene, mode, angle_deg);
}

}  // namespace ro
