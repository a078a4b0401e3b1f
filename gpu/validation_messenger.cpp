#include "validation_messenger.h"

#include <iostream>

#include "vk_check.h"

namespace ro::gpu {

ValidationMessenger::ValidationMessenger(VkInstance instance, std::string who)
    : instance_(instance), who_(std::move(who)) {
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
  if (!create) throw DeviceError("VK_EXT_debug_utils is not available for the validation messenger");
  VkDebugUtilsMessengerCreateInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = &ValidationMessenger::on_message;
  info.pUserData = this;
  VK_CHECK(create(instance_, &info, nullptr, &messenger_));
}

ValidationMessenger::~ValidationMessenger() {
  auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
  if (destroy) destroy(instance_, messenger_, nullptr);
}

VKAPI_ATTR VkBool32 VKAPI_CALL ValidationMessenger::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                               VkDebugUtilsMessageTypeFlagsEXT,
                                                               const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                               void* self) {
  auto* m = static_cast<ValidationMessenger*>(self);
  const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
  const char* text = data && data->pMessage ? data->pMessage : "";
  std::cerr << "vulkan validation " << level << (m->who_.empty() ? "" : " (" + m->who_ + ")") << ": " << text << "\n";
  if (m->messages_.fetch_add(1) == 0) m->first_message_ = text;
  return VK_FALSE;
}

}  // namespace ro::gpu
