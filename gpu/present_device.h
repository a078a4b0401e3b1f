// The Vulkan objects a window needs before it can show anything: an instance with the surface
// extensions the window system asks for, the window's surface, a physical device with one queue
// family that can both copy (graphics or compute) and present to that surface, and a device
// with VK_KHR_swapchain. Optionally the Khronos validation layer with a messenger that prints and
// counts every warning and error. Kept apart from GpuContext (the headless compute device): the
// window may be shown by a device other than the one that renders, and `raster render` never
// needs a surface.
#pragma once
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <memory>

#include "validation_messenger.h"
#include "vk_check.h"

namespace ro::gpu {

// Creates the window's surface on `instance` (the window system's part: glfwCreateWindowSurface).
using SurfaceFactory = std::function<VkResult(VkInstance instance, VkSurfaceKHR* surface)>;

class PresentDevice {
 public:
  // device_index < 0: RASTER_DEVICE if set, else the first device that can present to the surface.
  PresentDevice(const std::vector<std::string>& instance_extensions, const SurfaceFactory& create_surface,
                int device_index, bool validation);
  ~PresentDevice();
  PresentDevice(const PresentDevice&) = delete;
  PresentDevice& operator=(const PresentDevice&) = delete;

  VkInstance instance() const { return instance_; }
  VkSurfaceKHR surface() const { return surface_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queue_family() const { return family_; }
  const std::string& name() const { return name_; }
  const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_; }
  std::size_t validation_messages() const { return messenger_ ? messenger_->messages() : 0; }

 private:
  void release();
  void choose_device(int device_index);
  VkInstance instance_ = VK_NULL_HANDLE;
  std::unique_ptr<ValidationMessenger> messenger_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t family_ = 0;
  std::string name_;
  VkPhysicalDeviceMemoryProperties memory_{};
};

}  // namespace ro::gpu
