// vk-raster's render pass and its attachments: colour, id, texel and depth images at the
// frame's size, recreated when the size changes, read back by copies after the pass.
#include <vector>

#include "mapped_buffer.h"
#include "vk_raster_pipeline.h"

namespace ro::gpu {
namespace {

// Device-local where there is such a type, else any the image allows.
std::uint32_t attachment_memory_type(const VkPhysicalDeviceMemoryProperties& m, std::uint32_t allowed) {
  std::uint32_t t = memory_type(m, allowed, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (t == UINT32_MAX) t = memory_type(m, allowed, 0);
  if (t == UINT32_MAX) throw DeviceError("no memory type for the vk-raster attachments");
  return t;
}

}  // namespace

// Colour, id and texel (R32_UINT) and depth, cleared at the start, read back by copies.
VkRenderPass create_render_pass(VkDevice dev) {
  std::array<VkAttachmentDescription, ATT_COUNT> att{};
  for (int i = 0; i < ATT_COUNT; ++i) {
    att[i].format = i == ATT_DEPTH ? VKR_DEPTH_FORMAT : VKR_ID_FORMAT;
    att[i].samples = VK_SAMPLE_COUNT_1_BIT;
    att[i].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    att[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    att[i].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    att[i].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    att[i].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    att[i].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  }
  const VkAttachmentReference colour_refs[3] = {{ATT_COLOUR, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL},
                                                {ATT_ID, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL},
                                                {ATT_TEXEL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}};
  const VkAttachmentReference depth_ref{ATT_DEPTH, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 3;
  subpass.pColorAttachments = colour_refs;
  subpass.pDepthStencilAttachment = &depth_ref;
  const VkPipelineStageFlags attach_stages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                             VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                             VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  const VkAccessFlags attach_writes = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  // The last frame's copies before this frame's clears; this frame's writes before its copies.
  const VkSubpassDependency deps[2] = {
      {VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, attach_stages, VK_ACCESS_TRANSFER_READ_BIT,
       attach_writes | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT, 0},
      {0, VK_SUBPASS_EXTERNAL, attach_stages, VK_PIPELINE_STAGE_TRANSFER_BIT, attach_writes, VK_ACCESS_TRANSFER_READ_BIT, 0}};
  VkRenderPassCreateInfo rp{};
  rp.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  rp.attachmentCount = ATT_COUNT;
  rp.pAttachments = att.data();
  rp.subpassCount = 1;
  rp.pSubpasses = &subpass;
  rp.dependencyCount = 2;
  rp.pDependencies = deps;
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VK_CHECK(vkCreateRenderPass(dev, &rp, nullptr, &render_pass));
  return render_pass;
}

void VkRasterPipelines::destroy_attachments() {
  VkDevice dev = d_.device();
  if (framebuffer) vkDestroyFramebuffer(dev, framebuffer, nullptr);
  framebuffer = VK_NULL_HANDLE;
  for (VkRasterImage& i : images) {
    if (i.view) vkDestroyImageView(dev, i.view, nullptr);
    if (i.image) vkDestroyImage(dev, i.image, nullptr);
    if (i.memory) vkFreeMemory(dev, i.memory, nullptr);
    i = VkRasterImage{};
  }
  width = height = 0;
}

void VkRasterPipelines::ensure_size(int w, int h) {
  if (w == width && h == height) return;
  destroy_attachments();
  try {
    create_attachments(w, h);
  } catch (...) {
    destroy_attachments();
    throw;
  }
}

void VkRasterPipelines::create_attachments(int w, int h) {
  VkDevice dev = d_.device();
  std::array<VkImageView, ATT_COUNT> views{};
  for (int a = 0; a < ATT_COUNT; ++a) {
    const bool depth = a == ATT_DEPTH;
    VkImageCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = depth ? VKR_DEPTH_FORMAT : VKR_ID_FORMAT;
    info.extent = {std::uint32_t(w), std::uint32_t(h), 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = (depth ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT) |
                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkRasterImage& img = images[a];
    VK_CHECK(vkCreateImage(dev, &info, nullptr, &img.image));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev, img.image, &req);
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = attachment_memory_type(d_.memory_properties(), req.memoryTypeBits);
    VK_CHECK(vkAllocateMemory(dev, &alloc, nullptr, &img.memory));
    VK_CHECK(vkBindImageMemory(dev, img.image, img.memory, 0));
    VkImageViewCreateInfo view{};
    view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view.image = img.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = info.format;
    view.subresourceRange = {VkImageAspectFlags(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0, 1, 0, 1};
    VK_CHECK(vkCreateImageView(dev, &view, nullptr, &img.view));
    views[a] = img.view;
  }
  VkFramebufferCreateInfo fb{};
  fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
  fb.renderPass = render_pass;
  fb.attachmentCount = ATT_COUNT;
  fb.pAttachments = views.data();
  fb.width = std::uint32_t(w);
  fb.height = std::uint32_t(h);
  fb.layers = 1;
  VK_CHECK(vkCreateFramebuffer(dev, &fb, nullptr, &framebuffer));
  width = w, height = h;
}

}  // namespace ro::gpu
