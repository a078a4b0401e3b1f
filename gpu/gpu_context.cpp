#include "gpu_context.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

#include "instance.h"

namespace ro::gpu {
namespace {

constexpr std::uint32_t REQUIRED_API = VK_API_VERSION_1_2;

std::string unsuitable_reason(VkPhysicalDevice d) {
  VkPhysicalDeviceProperties p;
  vkGetPhysicalDeviceProperties(d, &p);
  if (p.apiVersion < REQUIRED_API) return "needs Vulkan 1.2, has " + api_version_string(p.apiVersion);
  VkPhysicalDeviceVulkan12Features f12{};
  f12.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES;
  VkPhysicalDeviceFeatures2 f{};
  f.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  f.pNext = &f12;
  vkGetPhysicalDeviceFeatures2(d, &f);
  if (!f.features.shaderInt64) return "no shaderInt64";
  if (!f12.shaderBufferInt64Atomics) return "no shaderBufferInt64Atomics";
  if (first_queue_family(d, VK_QUEUE_COMPUTE_BIT) == UINT32_MAX) return "no compute queue";
  return "";
}

const char* type_name(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}


}  // namespace

std::string api_version_string(std::uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

bool validation_requested() {
  const char* env = std::getenv("RASTER_VALIDATION");
  return env && std::strcmp(env, "1") == 0;
}

std::vector<DeviceInfo> list_devices() {
  VkInstance instance = create_instance("raster-oracle", REQUIRED_API, {}, false);
  std::vector<DeviceInfo> out;
  try {
    const auto devices = physical_devices(instance);
    for (std::uint32_t i = 0; i < devices.size(); ++i) {
      VkPhysicalDeviceProperties p;
      vkGetPhysicalDeviceProperties(devices[i], &p);
      out.push_back({i, p.deviceName, type_name(p.deviceType), p.apiVersion, unsuitable_reason(devices[i])});
    }
  } catch (...) {
    vkDestroyInstance(instance, nullptr);
    throw;
  }
  vkDestroyInstance(instance, nullptr);
  return out;
}

GpuContext::GpuContext(int device_index, bool validation)
    : HeadlessDevice("raster-oracle", device_index, validation, "run the gpu backend", VK_QUEUE_COMPUTE_BIT,
                     unsuitable_reason) {
  VkPhysicalDeviceFeatures available{};
  vkGetPhysicalDeviceFeatures(physical_device(), &available);
  float64_ = available.shaderFloat64 == VK_TRUE;  // optional: only the float64 study variant needs it
  VkPhysicalDeviceVulkan12Features f12{};
  f12.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES;
  f12.shaderBufferInt64Atomics = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{};
  features.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  features.pNext = &f12;
  features.features.shaderInt64 = VK_TRUE;
  features.features.shaderFloat64 = float64_ ? VK_TRUE : VK_FALSE;
  // Host memory imported as the colour buffer saves the read-back copy only where the device
  // works in host memory anyway; a discrete GPU would write it across the bus.
  const VkPhysicalDeviceType type = properties().deviceType;
  const bool shares_host_memory = type == VK_PHYSICAL_DEVICE_TYPE_CPU || type == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU;
  std::vector<const char*> extensions;
  if (shares_host_memory && has_device_extension(physical_device(), VK_EXT_EXTERNAL_MEMORY_HOST_EXTENSION_NAME)) {
    VkPhysicalDeviceExternalMemoryHostPropertiesEXT host{};
    host.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTERNAL_MEMORY_HOST_PROPERTIES_EXT;
    VkPhysicalDeviceProperties2 p2{};
    p2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
    p2.pNext = &host;
    vkGetPhysicalDeviceProperties2(physical_device(), &p2);
    host_import_alignment_ = host.minImportedHostPointerAlignment;
    extensions.push_back(VK_EXT_EXTERNAL_MEMORY_HOST_EXTENSION_NAME);
  }
  create_logical_device(extensions, &features);
}

}  // namespace ro::gpu
