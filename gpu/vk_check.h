// Vulkan error handling: a check that never compiles away (file, line, call, result name), and
// the exception for device problems (no Vulkan, no suitable device, validation messages), which
// `raster` reports as exit status 2.
#pragma once
#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

#include "errors.h"

namespace ro::gpu {

using ro::DeviceError;  // scene/errors.h: exit status 2

const char* vk_result_name(VkResult r);

[[noreturn]] void vk_fail(const char* file, int line, const char* call, VkResult r);

}  // namespace ro::gpu

// Evaluates `call` once, in every build type, and throws DeviceError unless it is VK_SUCCESS.
#define VK_CHECK(call)                                                         \
  do {                                                                         \
    const VkResult vk_check_result_ = (call);                                  \
    if (vk_check_result_ != VK_SUCCESS)                                        \
      ::ro::gpu::vk_fail(__FILE__, __LINE__, #call, vk_check_result_);         \
  } while (0)
