// The Vulkan instance, created the same way for the compute context and the window's
// presenter: optional Khronos validation layer, and clear errors for a missing driver, layer or
// extension.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace ro::gpu {

inline constexpr const char* VALIDATION_LAYER = "VK_LAYER_KHRONOS_validation";

// With `validation`, the layer and VK_EXT_debug_utils are added. Throws DeviceError.
VkInstance create_instance(const char* application, std::uint32_t api_version,
                           std::vector<const char*> extensions, bool validation);

// RASTER_DEVICE as a device index, -1 when unset. Throws DeviceError when it is not a number.
int device_from_env();

}  // namespace ro::gpu
