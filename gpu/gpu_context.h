// The Vulkan instance and device for the compute backend: headless (no window, no surface),
// Vulkan 1.2 with shaderInt64 and shaderBufferInt64Atomics, one compute queue, and optionally
// the Khronos validation layer with a messenger that prints and counts every message.
#pragma once
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include <memory>

#include "validation_messenger.h"
#include "vk_check.h"

namespace ro::gpu {

struct DeviceInfo {
  std::uint32_t index = 0;
  std::string name;
  std::string type;          // "integrated", "discrete", "virtual", "cpu", "other"
  std::uint32_t api_version = 0;
  std::string unsuitable;    // "" if the backend can use it, else why not
};

// Every Vulkan physical device, with why it can or cannot run the backend. Throws DeviceError
// when there is no Vulkan loader or driver at all.
std::vector<DeviceInfo> list_devices();
std::string api_version_string(std::uint32_t v);

// RASTER_VALIDATION=1 in the environment.
bool validation_requested();

class GpuContext {
 public:
  // device_index < 0: RASTER_DEVICE if set, else the first suitable device.
  GpuContext(int device_index, bool validation);
  ~GpuContext();
  GpuContext(const GpuContext&) = delete;
  GpuContext& operator=(const GpuContext&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_; }
  std::uint32_t timestamp_valid_bits() const { return timestamp_bits_; }
  // shaderFloat64 is there (and enabled): the float64 numeric variant can run.
  bool has_float64() const { return float64_; }
  bool validation() const { return messenger_ != nullptr; }
  // Validation warnings and errors received so far, and the first one's text.
  std::size_t validation_messages() const { return messenger_ ? messenger_->messages() : 0; }
  std::string first_validation_message() const { return messenger_ ? messenger_->first_message() : ""; }

 private:
  void release();
  VkInstance instance_ = VK_NULL_HANDLE;
  std::unique_ptr<ValidationMessenger> messenger_;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  std::uint32_t timestamp_bits_ = 0;
  bool float64_ = false;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
};

}  // namespace ro::gpu
