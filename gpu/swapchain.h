// The window's swapchain: created for the surface's current size (or the window's, where the
// surface leaves it to us), recreated on resize and when the presentation engine reports it out
// of date. Images are written by transfer (vkCmdCopyBufferToImage), so TRANSFER_DST usage is
// required; the format is an 8-bit RGBA or BGRA one.
#pragma once
#include <vulkan/vulkan.h>

#include <vector>

#include "present_device.h"

namespace ro::gpu {

struct Swapchain {
  VkSwapchainKHR handle = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  bool bgra = false;                   // B in the low byte (B8G8R8A8 formats)
  VkExtent2D extent{0, 0};
  std::vector<VkImage> images;
  std::vector<VkSemaphore> copied;     // per image: its copy finished, present may read it
};

// A new swapchain of about `wanted` pixels, replacing `old` (which the caller destroys after,
// with destroy_swapchain, once the device is idle). extent is 0x0 while the window is minimised;
// then handle stays null.
Swapchain create_swapchain(const PresentDevice& device, VkExtent2D wanted, VkSwapchainKHR old);
void destroy_swapchain(const PresentDevice& device, Swapchain& swapchain);

}  // namespace ro::gpu
