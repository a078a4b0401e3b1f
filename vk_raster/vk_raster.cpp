#include "vk_raster.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "gpu_context.h"  // validation_requested
#include "mapped_buffer.h"
#include "shading.h"
#include "transforms.h"
#include "triangle_setup.h"
#include "vertex_stage.h"
#include "vk_check.h"
#include "vk_raster_pipeline.h"

namespace ro {
namespace gpu {

// Timestamps: 0 before the render pass, 1 after it, 2 after the read-back copies.
constexpr std::uint32_t VKR_TIMESTAMPS = 3;

// Host-visible buffers (grown as needed), the command buffer, fence and timestamps.
struct VkRasterBuffers {
  const VkRasterDevice& d;
  MappedBuffer vertices, indices, lines, texels, faceted, readback;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  VkQueryPool queries = VK_NULL_HANDLE;
  std::vector<const Texture*> packed_textures;  // what `texels` holds, per object (null: none)
  std::vector<std::uint32_t> texel_offsets;

  explicit VkRasterBuffers(const VkRasterDevice& device) : d(device) {
    try {
      VkCommandPoolCreateInfo pool_info{};
      pool_info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
      pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
      pool_info.queueFamilyIndex = d.queue_family();
      VK_CHECK(vkCreateCommandPool(d.device(), &pool_info, nullptr, &pool));
      VkCommandBufferAllocateInfo cb{};
      cb.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
      cb.commandPool = pool;
      cb.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      cb.commandBufferCount = 1;
      VK_CHECK(vkAllocateCommandBuffers(d.device(), &cb, &cmd));
      VkFenceCreateInfo fence_info{};
      fence_info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
      VK_CHECK(vkCreateFence(d.device(), &fence_info, nullptr, &fence));
      if (d.timestamp_valid_bits() > 0) {
        VkQueryPoolCreateInfo q{};
        q.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
        q.queryType = VK_QUERY_TYPE_TIMESTAMP;
        q.queryCount = VKR_TIMESTAMPS;
        VK_CHECK(vkCreateQueryPool(d.device(), &q, nullptr, &queries));
      }
    } catch (...) {
      release();
      throw;
    }
  }
  ~VkRasterBuffers() { release(); }
  void release() {
    VkDevice dev = d.device();
    for (MappedBuffer* b : {&vertices, &indices, &lines, &texels, &faceted, &readback}) destroy_mapped_buffer(dev, *b);
    if (queries) vkDestroyQueryPool(dev, queries, nullptr);
    if (fence) vkDestroyFence(dev, fence, nullptr);
    if (pool) vkDestroyCommandPool(dev, pool, nullptr);
    queries = VK_NULL_HANDLE, fence = VK_NULL_HANDLE, pool = VK_NULL_HANDLE;
  }
  // `b` holds at least `bytes` (contents not kept when it grows).
  void ensure(MappedBuffer& b, VkDeviceSize bytes, VkBufferUsageFlags usage, const char* what) {
    bytes = std::max<VkDeviceSize>(bytes, 256);
    if (b.size >= bytes) return;
    destroy_mapped_buffer(d.device(), b);
    b = create_mapped_buffer(d.device(), d.memory_properties(), bytes + bytes / 2, usage, true, what);
  }
  template <class T>
  void upload(MappedBuffer& b, const std::vector<T>& data, VkBufferUsageFlags usage, const char* what) {
    ensure(b, data.size() * sizeof(T), usage, what);
    if (!data.empty()) std::memcpy(b.mapped, data.data(), data.size() * sizeof(T));
  }
};

namespace {

// One draw per object: its range of indices (triangles) or line vertices (wireframe).
struct ObjectDraw {
  VkRasterPush push{};
  std::uint32_t first = 0, count = 0;
};

// The frame's vertex, index, line and faceted data, built on the host.
struct FrameInput {
  std::vector<VkRasterVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<VkRasterLineVertex> lines;
  std::vector<float> faceted;
  std::vector<ObjectDraw> draws;
};

void count_cull(Cull c, RenderStats& s) {
  if (c == Cull::back_facing) ++s.culled_back_facing;
  if (c == Cull::degenerate) ++s.culled_degenerate;
  if (c == Cull::outside) ++s.culled_outside;
  if (c == Cull::non_finite) ++s.rejected_non_finite;
}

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

}  // namespace
}  // namespace gpu

using namespace gpu;

namespace {

// Vulkan framebuffer y of contract window y: H - y, one float32 rounding. Where that rounding
// moves the driver's 8-bit snap off the flip of the contract's snapped y (only at a snapping
// tie), the exact flip (H * 2^8 - Y) / 2^8 is given instead and counted.
float flip_y(float y, int height, std::size_t& corrections) {
  const float f = float(height) - y;
  if (!finite_xy(vec3(0.0f, y, 0.0f)) || std::abs(y) >= 32768.0f) return f;  // beyond exact fixed point in float
  const int64_t want = (int64_t(height) << SUBPIXEL_BITS) - snap(y);
  if (snap(f) == want) return f;
  ++corrections;
  return std::ldexp(float(want), -SUBPIXEL_BITS);
}

// A wireframe line's end: the centre of the contract's end pixel, in the Vulkan frame.
VkRasterLineVertex line_end(i64vec2 p, int height, bool no_flip, std::uint32_t triangle) {
  const float px = float(p.x >> SUBPIXEL_BITS), py = float(p.y >> SUBPIXEL_BITS);
  return {px + 0.5f, no_flip ? py + 0.5f : float(height) - py - 0.5f, triangle, 0};
}

// The contract's vertex stage and triangle setup on the host (cpu/), for the window
// coordinates, the cull counts and the wireframe's outlines; the driver culls and draws.
void build_frame(const LoadedScene& loaded, Mode mode, float angle_deg, bool no_flip, const std::vector<std::uint32_t>& texel_offsets,
                 FrameInput& in, RenderResult& r, std::size_t& corrections) {
  const Scene& scene = loaded.scene;
  const int W = scene.width, H = scene.height;
  const FrameTransforms frame = frame_transforms(scene);
  const bool wireframe = mode == Mode::wireframe, faceted = mode == Mode::faceted || mode == Mode::texture_faceted;
  RenderStats& s = r.stats;
  std::uint32_t global = 0;
  TriangleSetup setup;
  ClippedSetup clipped_setup;
  for (std::size_t o = 0; o < loaded.objects.size(); ++o) {
    const LoadedObject& object = loaded.objects[o];
    const Mesh& mesh = *object.mesh;
    add_object(object, global, r);
    const ObjectTransforms t = object_transforms(object.desc, angle_deg, frame, scene.light);
    const std::vector<WindowVertex> wv = run_vertex_stage(mesh, t, object.desc.diffuse, scene.light);
    const std::uint32_t base = std::uint32_t(in.vertices.size());
    std::vector<glm::vec4> h;  // perspective: homogeneous window coordinates (cpu/renderer.cpp)
    for (std::size_t i = 0; i < wv.size() && frame.perspective; ++i)
      h.emplace_back(wv[i].window, clip_w(t.model_to_window, mesh.positions[i]));
    for (std::size_t i = 0; i < wv.size(); ++i) {
      const WindowVertex& v = wv[i];
      VkRasterVertex k{v.window.x, no_flip ? v.window.y : flip_y(v.window.y, H, corrections), v.window.z, 1.0f,
                       v.colour.x, v.colour.y, v.colour.z, v.uv.x, v.uv.y};
      if (frame.perspective)  // the y flip in homogeneous form, (H - y) w; the driver clips and divides
        k.y = no_flip ? h[i].y : float(H) * h[i].w - h[i].y, k.w = h[i].w;
      if (!finite_xy(v.window)) k.x = k.y = k.z = 0.0f, k.w = 1.0f;  // its triangles are drawn degenerate
      in.vertices.push_back(k);
    }
    ObjectDraw draw;
    const Texture* texture = mesh.has_uvs ? object.texture.get() : nullptr;
    draw.push.first_triangle = global;
    draw.push.wire_colour = pack_rgb(object.desc.diffuse);
    if (texture) {
      draw.push.texel_offset = texel_offsets[o];
      draw.push.texture_width = std::uint32_t(texture->width);
      draw.push.texture_height = std::uint32_t(texture->height);
    }
    draw.first = wireframe ? std::uint32_t(in.lines.size()) : std::uint32_t(in.indices.size());
    for (const glm::uvec3& tri : mesh.triangles) {
      const std::uint32_t id = global++;
      const glm::vec3 w[3] = {wv[tri.x].window, wv[tri.y].window, wv[tri.z].window};
      Cull cull;
      bool clipped;
      if (frame.perspective) {  // counted as the cpu counts them; the driver clips what it draws
        bool near_clipped, band_clipped;
        cull = setup_perspective(h[tri.x], h[tri.y], h[tri.z], frame.near, W, H, clipped_setup, near_clipped, band_clipped);
        s.clipped_near += near_clipped ? 1 : 0;
        s.clipped_guard_band += band_clipped ? 1 : 0;
        clipped = true;
      } else {
        cull = setup_triangle(w[0], w[1], w[2], W, H, setup);
        clipped = cull == Cull::clip;
        if (clipped) {
          ++s.clipped_guard_band;
          cull = setup_clipped(w[0], w[1], w[2], W, H, clipped_setup);
        }
      }
      count_cull(cull, s);
      if (wireframe) {
        if (cull != Cull::kept) continue;
        for (int e = 0; e < 3; ++e) {  // the cpu's outline (cpu/renderer.cpp draw_outline, draw_clipped_outline)
          i64vec2 a = setup.edge_start(e), b = setup.edge_end(e);
          if (frame.perspective) {
            ClipVertex ca, cb;
            if (!clip_segment_perspective(h[tri[(e + 1) % 3]], h[tri[(e + 2) % 3]], frame.near, GUARD_BAND_PIXELS, ca, cb))
              continue;
            a = i64vec2(snap(ca.x), snap(ca.y)), b = i64vec2(snap(cb.x), snap(cb.y));
          } else if (clipped) {
            ClipVertex ca = clip_vertex(w[(e + 1) % 3], glm::vec3(0.0f)), cb = clip_vertex(w[(e + 2) % 3], glm::vec3(0.0f));
            if (!clip_segment(ca, cb)) continue;
            a = i64vec2(snap(ca.x), snap(ca.y)), b = i64vec2(snap(cb.x), snap(cb.y));
          }
          in.lines.push_back(line_end(a, H, no_flip, id));
          in.lines.push_back(line_end(b, H, no_flip, id));
        }
        continue;
      }
      // A non-finite triangle is drawn as (base, base, base): zero area, so nothing, while
      // gl_PrimitiveID still counts it.
      const bool drop = cull == Cull::non_finite;
      in.indices.push_back(drop ? base : base + tri.x);
      in.indices.push_back(drop ? base : base + tri.y);
      in.indices.push_back(drop ? base : base + tri.z);
      if (faceted) {
        const glm::vec3 c = faceted_lambert(t.to_light_frame, t.light_position, object.desc.diffuse, scene.light.intensity,
                                            mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z]);
        in.faceted.insert(in.faceted.end(), {c.x, c.y, c.z});
      }
    }
    draw.count = (wireframe ? std::uint32_t(in.lines.size()) : std::uint32_t(in.indices.size())) - draw.first;
    in.draws.push_back(draw);
  }
  if (!faceted) in.faceted.assign(3, 0.0f);  // the binding needs a buffer
}

}  // namespace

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

  // Textures packed once per scene, r | g << 8 | b << 16 as the gpu backend's.
  std::vector<const Texture*> textures;
  for (const LoadedObject& o : loaded.objects) textures.push_back(o.mesh->has_uvs ? o.texture.get() : nullptr);
  if (textures != b.packed_textures || !b.texels.buffer) {
    std::vector<std::uint32_t> texels{0};
    b.texel_offsets.clear();
    for (const Texture* t : textures) {
      b.texel_offsets.push_back(std::uint32_t(texels.size()));
      if (!t) continue;
      for (std::size_t i = 0; i < std::size_t(t->width) * std::size_t(t->height); ++i)
        texels.push_back(std::uint32_t(t->rgb[3 * i]) | std::uint32_t(t->rgb[3 * i + 1]) << 8 | std::uint32_t(t->rgb[3 * i + 2]) << 16);
    }
    b.upload(b.texels, texels, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "vk-raster texels");
    b.packed_textures = textures;
  }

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
  const VkDeviceSize pixels = VkDeviceSize(W) * VkDeviceSize(H);
  b.ensure(b.readback, pixels * 4 * ATT_COUNT, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "vk-raster read-back");
  p.ensure_size(W, H);
  p.bind_storage(b.texels, b.faceted);

  VkCommandBuffer cmd = b.cmd;
  VK_CHECK(vkResetCommandBuffer(cmd, 0));
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  if (b.queries) {
    vkCmdResetQueryPool(cmd, b.queries, 0, VKR_TIMESTAMPS);
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, b.queries, 0);
  }
  std::array<VkClearValue, ATT_COUNT> clear{};
  clear[ATT_COLOUR].color.uint32[0] = pack_rgb(scene.background);
  clear[ATT_ID].color.uint32[0] = ID_NONE;
  clear[ATT_TEXEL].color.uint32[0] = ID_NONE;
  clear[ATT_DEPTH].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo rp{};
  rp.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  rp.renderPass = p.render_pass;
  rp.framebuffer = p.framebuffer;
  rp.renderArea = {{0, 0}, {std::uint32_t(W), std::uint32_t(H)}};
  rp.clearValueCount = ATT_COUNT;
  rp.pClearValues = clear.data();
  vkCmdBeginRenderPass(cmd, &rp, VK_SUBPASS_CONTENTS_INLINE);
  const float half = std::ldexp(1.0f, k);
  const VkViewport viewport{-half, -half, 2 * half, 2 * half, 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, {std::uint32_t(W), std::uint32_t(H)}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, 0, 1, &p.set, 0, nullptr);
  const VkDeviceSize zero = 0;
  auto draw_all = [&](VkPipeline pipeline) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    for (ObjectDraw& d : in.draws) {
      d.push.inv_half = std::ldexp(1.0f, -k);
      vkCmdPushConstants(cmd, p.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof d.push, &d.push);
      if (d.count == 0) continue;
      if (wireframe) vkCmdDraw(cmd, d.count, 1, d.first, 0);
      else vkCmdDrawIndexed(cmd, d.count, 1, d.first, 0, 0);
    }
  };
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
  if (b.queries) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, b.queries, 1);
  for (int a = 0; a < ATT_COUNT; ++a) {
    VkBufferImageCopy region{};
    region.bufferOffset = VkDeviceSize(a) * pixels * 4;
    region.imageSubresource = {VkImageAspectFlags(a == ATT_DEPTH ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0, 0, 1};
    region.imageExtent = {std::uint32_t(W), std::uint32_t(H), 1};
    vkCmdCopyImageToBuffer(cmd, p.images[a].image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, b.readback.buffer, 1, &region);
  }
  VkMemoryBarrier to_host{};
  to_host.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0, nullptr, 0, nullptr);
  if (b.queries) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, b.queries, 2);
  VK_CHECK(vkEndCommandBuffer(cmd));
  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  VK_CHECK(vkQueueSubmit(device_->queue(), 1, &submit, b.fence));
  VK_CHECK(vkWaitForFences(device_->device(), 1, &b.fence, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(device_->device(), 1, &b.fence));

  // Vulkan's row 0 is the top; the Framebuffer's is the bottom (y up): rows are reversed,
  // except under the test-only wrong mapping, whose rows are already the contract's.
  Framebuffer& fb = r.framebuffer;
  if (fb.width != W || fb.height != H) fb.resize(W, H);
  const auto* src = static_cast<const std::uint8_t*>(b.readback.mapped);
  const std::size_t row = std::size_t(W) * 4;
  void* dst[ATT_COUNT] = {fb.colour.data(), fb.id.data(), fb.texel.data(), fb.depth.data()};
  for (int a = 0; a < ATT_COUNT; ++a)
    for (int y = 0; y < H; ++y)
      std::memcpy(static_cast<std::uint8_t*>(dst[a]) + std::size_t(no_flip_ ? y : H - 1 - y) * row,
                  src + std::size_t(a) * pixels * 4 + std::size_t(y) * row, row);
  if (wireframe) std::fill(fb.depth.begin(), fb.depth.end(), 1.0f);  // its depth held ids; the contract's stays 1.0
  r.stats.stage_ms = {{"host", host_ms}};
  if (b.queries) {
    std::array<std::uint64_t, VKR_TIMESTAMPS> t{};
    VK_CHECK(vkGetQueryPoolResults(device_->device(), b.queries, 0, VKR_TIMESTAMPS, sizeof t, t.data(), sizeof(std::uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    const double ms = double(device_->properties().limits.timestampPeriod) * 1e-6;
    const std::uint32_t bits = device_->timestamp_valid_bits();
    const std::uint64_t mask = bits >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << bits) - 1;
    r.stats.stage_ms.push_back({"draw", double((t[1] - t[0]) & mask) * ms});
    r.stats.stage_ms.push_back({"readback", double((t[2] - t[1]) & mask) * ms});
  }
  r.stats.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  device_->throw_on_validation_messages();
}

RenderResult render_vk_raster(const LoadedScene& scene, Mode mode, float angle_deg, const VkRasterOptions& options) {
  VkRasterRenderer renderer(options);
  return renderer.render(scene, mode, angle_deg);
}

}  // namespace ro
