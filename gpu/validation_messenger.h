// The Khronos validation layer's messages: a VK_EXT_debug_utils messenger that prints every
// warning and error to stderr and counts them, so a run can fail on any. One per instance
// (the compute context's and the window's).
#pragma once
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstddef>
#include <string>

namespace ro::gpu {

class ValidationMessenger {
 public:
  // `who` tags the printed lines (e.g. "presenter"); "" for none. Throws DeviceError.
  ValidationMessenger(VkInstance instance, std::string who);
  ~ValidationMessenger();
  ValidationMessenger(const ValidationMessenger&) = delete;
  ValidationMessenger& operator=(const ValidationMessenger&) = delete;

  std::size_t messages() const { return messages_.load(); }
  const std::string& first_message() const { return first_message_; }

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT types,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);
  VkInstance instance_;
  std::string who_;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  std::atomic<std::size_t> messages_{0};
  std::string first_message_;
};

}  // namespace ro::gpu
