// What both headless backends start from (the compute backend's GpuContext and vk-raster's
// device): an instance, optionally with the Khronos validation layer and a messenger that prints
// and counts every message; the physical device (--device, else RASTER_DEVICE, else the first
// suitable one); its first queue family with the wanted flags; and a logical device with one
// queue of it, whose features and extensions the backend chooses.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "validation_messenger.h"
#include "vk_check.h"

namespace ro::gpu {

// The first queue family of `d` with all of `flags`, or UINT32_MAX; its timestampValidBits go
// to *timestamp_bits when given.
std::uint32_t first_queue_family(VkPhysicalDevice d, VkQueueFlags flags, std::uint32_t* timestamp_bits = nullptr);

class HeadlessDevice {
 public:
  ~HeadlessDevice();
  HeadlessDevice(const HeadlessDevice&) = delete;
  HeadlessDevice& operator=(const HeadlessDevice&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_; }
  std::uint32_t timestamp_valid_bits() const { return timestamp_bits_; }
  bool validation() const { return messenger_ != nullptr; }
  // Validation warnings and errors received so far, and the first one's text.
  std::size_t validation_messages() const { return messenger_ ? messenger_->messages() : 0; }
  std::string first_validation_message() const { return messenger_ ? messenger_->first_message() : ""; }
  // Throws DeviceError ("N Vulkan validation message(s); the first: ...") if any arrived: a
  // frame rendered with validation on is only good when the layer said nothing.
  void throw_on_validation_messages() const;

 protected:
  // `unsuitable` says why a device cannot serve ("" when it can); `purpose` ends the errors'
  // "cannot ..." (choose_physical_device, instance.h). Throws DeviceError.
  HeadlessDevice(const char* application, int device_index, bool validation, const std::string& purpose,
                 VkQueueFlags queue_flags, const std::function<std::string(VkPhysicalDevice)>& unsuitable);
  // The logical device and its queue, with `extensions` and the feature chain `features` (a
  // VkPhysicalDeviceFeatures2). Called once, by the backend's constructor.
  void create_logical_device(const std::vector<const char*>& extensions, const void* features);

 private:
  void release();
  VkInstance instance_ = VK_NULL_HANDLE;
  std::unique_ptr<ValidationMessenger> messenger_;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  std::uint32_t timestamp_bits_ = 0;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
};

}  // namespace ro::gpu
