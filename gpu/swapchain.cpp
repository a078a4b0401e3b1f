#include "swapchain.h"

#include <algorithm>

namespace ro::gpu {
namespace {

// UNORM first: the frames' bytes are already display-encoded, and a copy never converts, so an
// SRGB format would show the same bytes; UNORM just says so.
VkSurfaceFormatKHR choose_format(const PresentDevice& d) {
  std::uint32_t n = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(d.physical_device(), d.surface(), &n, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(n);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(d.physical_device(), d.surface(), &n, formats.data()));
  for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB})
    for (const VkSurfaceFormatKHR& f : formats)
      if (f.format == wanted) return f;
  throw DeviceError("the window's surface offers no 8-bit RGBA or BGRA format");
}

VkCompositeAlphaFlagBitsKHR choose_alpha(VkCompositeAlphaFlagsKHR supported) {
  for (VkCompositeAlphaFlagBitsKHR a : {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
                                        VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR, VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
    if (supported & a) return a;
  return VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
}

}  // namespace

Swapchain create_swapchain(const PresentDevice& d, VkExtent2D wanted, VkSwapchainKHR old) {
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(d.physical_device(), d.surface(), &caps));
  Swapchain s;
  // 0xFFFFFFFF: the surface takes its size from the swapchain, so use the window's.
  s.extent = caps.currentExtent.width != UINT32_MAX
                 ? caps.currentExtent
                 : VkExtent2D{std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width),
                              std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
  if (s.extent.width == 0 || s.extent.height == 0) return s;  // minimised
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
    throw DeviceError("the window's swapchain images cannot be written by transfer (no TRANSFER_DST usage)");
  const VkSurfaceFormatKHR format = choose_format(d);
  s.format = format.format;
  s.bgra = format.format == VK_FORMAT_B8G8R8A8_UNORM || format.format == VK_FORMAT_B8G8R8A8_SRGB;
  std::uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount && count > caps.maxImageCount) count = caps.maxImageCount;

  VkSwapchainCreateInfoKHR info{};
  info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
  info.surface = d.surface();
  info.minImageCount = count;
  info.imageFormat = format.format;
  info.imageColorSpace = format.colorSpace;
  info.imageExtent = s.extent;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;  // one queue copies and presents
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = choose_alpha(caps.supportedCompositeAlpha);
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always available; paced by the display
  info.clipped = VK_TRUE;
  info.oldSwapchain = old;
  VK_CHECK(vkCreateSwapchainKHR(d.device(), &info, nullptr, &s.handle));
  try {
    std::uint32_t n = 0;
    VK_CHECK(vkGetSwapchainImagesKHR(d.device(), s.handle, &n, nullptr));
    s.images.resize(n);
    VK_CHECK(vkGetSwapchainImagesKHR(d.device(), s.handle, &n, s.images.data()));
    // One "copied" semaphore per image, not per frame in flight: a present may still wait on its
    // semaphore when the next frame starts, and an image is only acquired again after its
    // previous present has consumed that wait.
    VkSemaphoreCreateInfo si{};
    si.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    s.copied.resize(n, VK_NULL_HANDLE);
    for (VkSemaphore& sem : s.copied) VK_CHECK(vkCreateSemaphore(d.device(), &si, nullptr, &sem));
  } catch (...) {
    destroy_swapchain(d, s);
    throw;
  }
  return s;
}

void destroy_swapchain(const PresentDevice& d, Swapchain& s) {
  for (VkSemaphore sem : s.copied)
    if (sem) vkDestroySemaphore(d.device(), sem, nullptr);
  if (s.handle) vkDestroySwapchainKHR(d.device(), s.handle, nullptr);
  s = Swapchain{};
}

}  // namespace ro::gpu
