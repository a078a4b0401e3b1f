// The Vulkan instance and logical device, created the same way for the compute context and the
// window's presenter: optional Khronos validation layer, and clear errors for a missing driver,
// layer or extension.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ro::gpu {

inline constexpr const char* VALIDATION_LAYER = "VK_LAYER_KHRONOS_validation";

// With `validation`, the layer and VK_EXT_debug_utils are added. Throws DeviceError.
VkInstance create_instance(const char* application, std::uint32_t api_version,
                           std::vector<const char*> extensions, bool validation);

// A logical device with one queue of `queue_family`, the `extensions`, and the feature chain
// `features` (a VkPhysicalDeviceFeatures2, or null). Throws DeviceError.
VkDevice create_device(VkPhysicalDevice physical, std::uint32_t queue_family,
                       const std::vector<const char*>& extensions, const void* features);

// RASTER_DEVICE as a device index, -1 when unset. Throws DeviceError when it is not a number.
int device_from_env();

std::vector<VkPhysicalDevice> physical_devices(VkInstance instance);

// Whether `d` offers the device extension `name` (false where it cannot be asked).
bool has_device_extension(VkPhysicalDevice d, const char* name);

// Device `device_index` (< 0: RASTER_DEVICE if set, else the first device for which
// `unsuitable` returns ""). `purpose` ends the errors' "cannot ..." ("run the gpu backend").
// Throws DeviceError, naming each device's reason.
VkPhysicalDevice choose_physical_device(VkInstance instance, int device_index, const std::string& purpose,
                                        const std::function<std::string(VkPhysicalDevice)>& unsuitable);

}  // namespace ro::gpu
