// vk-raster's Vulkan objects: the device (graphics queue, geometryShader for gl_PrimitiveID in
// the fragment shader, independentBlend for the wireframe's per-attachment write masks, VK_EXT_line_rasterization's Bresenham lines where the device has them),
// the render pass with its colour, id, texel and depth attachments, and the graphics pipelines.
#pragma once
#include <vulkan/vulkan.h>

#include <array>
#include <map>
#include <memory>
#include <string>

#include "descriptor_layout.h"
#include "headless_device.h"
#include "mapped_buffer.h"
#include "vk_raster_shared.h"

namespace ro::gpu {

// The instance, the chosen physical device (as the gpu backend: --device, RASTER_DEVICE, else
// the first suitable) and a logical device with one graphics queue.
class VkRasterDevice : public HeadlessDevice {
 public:
  VkRasterDevice(int device_index, bool validation);
  bool bresenham_lines() const { return bresenham_; }  // VK_EXT_line_rasterization's, enabled

 private:
  bool bresenham_ = false;
};

// Attachment order in the render pass and the fragment shaders' outputs.
enum VkRasterAttachment { ATT_COLOUR, ATT_ID, ATT_TEXEL, ATT_DEPTH, ATT_COUNT };

// One image and its view, in device memory.
struct VkRasterImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

// Which pipeline: the triangles of one mode, or one of the wireframe's two passes.
enum class VkRasterPass { triangles, wire_colour, wire_id };

class VkRasterPipelines {
 public:
  // no_flip: the test-only wrong mapping (vk_raster.h), whose front face is clockwise.
  VkRasterPipelines(const VkRasterDevice& d, bool no_flip);
  ~VkRasterPipelines();
  VkRasterPipelines(const VkRasterPipelines&) = delete;
  VkRasterPipelines& operator=(const VkRasterPipelines&) = delete;

  // Made on first use; `mode` is scene/mode.h's (triangles only).
  VkPipeline pipeline(VkRasterPass pass, std::uint32_t mode, bool perspective = false);
  // The attachments and framebuffer at width x height, recreated when the size changes.
  void ensure_size(int width, int height);
  // The descriptor set reads these two storage buffers. Written every frame: a buffer grown
  // since the last frame may be a new buffer with the old one's handle (a driver may reuse
  // it), so comparing handles would keep a set that points at freed memory.
  void bind_storage(const MappedBuffer& texels, const MappedBuffer& faceted);

  const DescriptorLayout& descriptors() const { return *descriptors_; }
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  std::array<VkRasterImage, ATT_COUNT> images{};
  int width = 0, height = 0;

 private:
  void create_attachments(int w, int h);
  void destroy_attachments();
  VkShaderModule module(const char* name);
  const VkRasterDevice& d_;
  bool no_flip_;
  std::unique_ptr<DescriptorLayout> descriptors_;
  std::map<std::string, VkShaderModule> modules_;
  std::map<std::pair<int, std::uint32_t>, VkPipeline> pipelines_;
};

// The render pass of the four attachments (vk_raster_attachments.cpp).
VkRenderPass create_render_pass(VkDevice device);

inline constexpr VkFormat VKR_ID_FORMAT = VK_FORMAT_R32_UINT;  // colour, id and texel attachments
inline constexpr VkFormat VKR_DEPTH_FORMAT = VK_FORMAT_D32_SFLOAT;

}  // namespace ro::gpu
