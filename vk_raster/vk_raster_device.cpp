// vk-raster's device: what it needs of the driver, and the features it enables.
#include "instance.h"
#include "vk_raster_pipeline.h"

namespace ro::gpu {
namespace {

bool format_has(VkPhysicalDevice d, VkFormat f, VkFormatFeatureFlags need) {
  VkFormatProperties p;
  vkGetPhysicalDeviceFormatProperties(d, f, &p);
  return (p.optimalTilingFeatures & need) == need;
}

std::string unsuitable_reason(VkPhysicalDevice d) {
  VkPhysicalDeviceProperties p;
  vkGetPhysicalDeviceProperties(d, &p);
  if (p.apiVersion < VK_API_VERSION_1_2) return "needs Vulkan 1.2";
  VkPhysicalDeviceFeatures f;
  vkGetPhysicalDeviceFeatures(d, &f);
  if (!f.shaderInt64) return "no shaderInt64 (the shared equations' header declares int64)";
  if (!f.geometryShader) return "no geometryShader (gl_PrimitiveID in the fragment shader)";
  if (!f.independentBlend) return "no independentBlend (the wireframe's two passes write different attachments)";
  if (first_queue_family(d, VK_QUEUE_GRAPHICS_BIT) == UINT32_MAX) return "no graphics queue";
  if (!format_has(d, VKR_ID_FORMAT, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
    return "R32_UINT is not a colour attachment format";
  if (!format_has(d, VKR_DEPTH_FORMAT, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
    return "D32_SFLOAT is not a depth attachment format";
  return "";
}

}  // namespace

VkRasterDevice::VkRasterDevice(int device_index, bool validation)
    : HeadlessDevice("raster-oracle vk-raster", device_index, validation, "run the vk-raster backend",
                     VK_QUEUE_GRAPHICS_BIT, unsuitable_reason) {
  std::vector<const char*> extensions;
  VkPhysicalDeviceLineRasterizationFeaturesEXT lines{};
  lines.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_LINE_RASTERIZATION_FEATURES_EXT;
  VkPhysicalDeviceFeatures2 features{};
  features.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  if (has_device_extension(physical_device(), VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME)) {
    features.pNext = &lines;
    vkGetPhysicalDeviceFeatures2(physical_device(), &features);
    bresenham_ = lines.bresenhamLines == VK_TRUE;
  }
  VkPhysicalDeviceLineRasterizationFeaturesEXT enable_lines{};
  enable_lines.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_LINE_RASTERIZATION_FEATURES_EXT;
  enable_lines.bresenhamLines = VK_TRUE;
  VkPhysicalDeviceFeatures2 enable{};
  enable.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  enable.features.shaderInt64 = VK_TRUE;
  enable.features.geometryShader = VK_TRUE;
  enable.features.independentBlend = VK_TRUE;
  if (bresenham_) {
    extensions.push_back(VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME);
    enable.pNext = &enable_lines;
  }
  create_logical_device(extensions, &enable);
}

}  // namespace ro::gpu
