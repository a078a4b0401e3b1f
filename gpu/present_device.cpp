#include "present_device.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

#include "instance.h"

namespace ro::gpu {
namespace {

// The first queue family that can copy (graphics and compute queues can) and present, or
// UINT32_MAX with `why` set.
std::uint32_t present_family(VkPhysicalDevice d, VkSurfaceKHR surface, std::string& why) {
  if (!has_device_extension(d, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) {
    why = "no VK_KHR_swapchain";
    return UINT32_MAX;
  }
  std::uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(d, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(d, &n, families.data());
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!(families[i].queueFlags & (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT))) continue;
    VkBool32 supported = VK_FALSE;
    VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(d, i, surface, &supported));
    if (supported) return i;
  }
  why = "no queue family can present to this window";
  return UINT32_MAX;
}

}  // namespace

PresentDevice::PresentDevice(const std::vector<std::string>& instance_extensions, const SurfaceFactory& create_surface,
                             int device_index, bool validation) {
  std::vector<const char*> extensions;
  for (const std::string& e : instance_extensions) extensions.push_back(e.c_str());
  instance_ = create_instance("raster-oracle view", VK_API_VERSION_1_1, extensions, validation);
  try {
    if (validation) messenger_ = std::make_unique<ValidationMessenger>(instance_, "presenter");
    VK_CHECK(create_surface(instance_, &surface_));
    choose_device(device_index);
    device_ = create_device(physical_, family_, {VK_KHR_SWAPCHAIN_EXTENSION_NAME}, nullptr);
    vkGetDeviceQueue(device_, family_, 0, &queue_);
  } catch (...) {
    release();
    throw;
  }
}

void PresentDevice::choose_device(int device_index) {
  // The family found for the chosen device: the last one asked, as the search stops there.
  std::uint32_t family = UINT32_MAX;
  physical_ = choose_physical_device(instance_, device_index, "present to the window", [&](VkPhysicalDevice d) {
    std::string why;
    family = present_family(d, surface_, why);
    return why;
  });
  family_ = family;
  VkPhysicalDeviceProperties p;
  vkGetPhysicalDeviceProperties(physical_, &p);
  name_ = p.deviceName;
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
}

PresentDevice::~PresentDevice() { release(); }

void PresentDevice::release() {
  if (device_) vkDestroyDevice(device_, nullptr);
  device_ = VK_NULL_HANDLE;
  if (surface_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
  surface_ = VK_NULL_HANDLE;
  messenger_.reset();  // before its instance
  if (instance_) vkDestroyInstance(instance_, nullptr);
  instance_ = VK_NULL_HANDLE;
}

}  // namespace ro::gpu
