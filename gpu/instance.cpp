#include "instance.h"

#include <cstdlib>
#include <cstring>
#include <string>

#include "keep_drivers_loaded.h"
#include "vk_check.h"

namespace ro::gpu {
namespace {

bool has_layer(const char* name) {
  std::uint32_t n = 0;
  VK_CHECK(vkEnumerateInstanceLayerProperties(&n, nullptr));
  std::vector<VkLayerProperties> layers(n);
  VK_CHECK(vkEnumerateInstanceLayerProperties(&n, layers.data()));
  for (const auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

}  // namespace

bool has_device_extension(VkPhysicalDevice d, const char* name) {
  std::uint32_t n = 0;
  if (vkEnumerateDeviceExtensionProperties(d, nullptr, &n, nullptr) != VK_SUCCESS) return false;
  std::vector<VkExtensionProperties> extensions(n);
  if (vkEnumerateDeviceExtensionProperties(d, nullptr, &n, extensions.data()) != VK_SUCCESS) return false;
  for (const auto& e : extensions)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

VkInstance create_instance(const char* application, std::uint32_t api_version,
                           std::vector<const char*> extensions, bool validation) {
  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = application;
  app.apiVersion = api_version;
  std::vector<const char*> layers;
  if (validation) {
    if (!has_layer(VALIDATION_LAYER))
      throw DeviceError("RASTER_VALIDATION=1 but the Vulkan layer " + std::string(VALIDATION_LAYER) +
                        " is not installed (Debian: vulkan-validationlayers)");
    layers.push_back(VALIDATION_LAYER);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  VkInstanceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = std::uint32_t(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = std::uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkInstance instance = VK_NULL_HANDLE;
  const VkResult r = vkCreateInstance(&info, nullptr, &instance);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED)
    throw DeviceError(std::string("no Vulkan driver could be loaded (vkCreateInstance: ") + vk_result_name(r) +
                      "); install one, e.g. Mesa's lavapipe (mesa-vulkan-drivers)");
  if (r == VK_ERROR_EXTENSION_NOT_PRESENT) {
    std::string names;
    for (const char* e : extensions) names += std::string(names.empty() ? "" : ", ") + e;
    throw DeviceError("the Vulkan driver lacks an instance extension this needs (" + names + ")");
  }
  VK_CHECK(r);
  keep_drivers_loaded();  // the loader has opened the driver and the layers
  return instance;
}

VkDevice create_device(VkPhysicalDevice physical, std::uint32_t queue_family,
                       const std::vector<const char*>& extensions, const void* features) {
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{};
  queue.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  queue.queueFamilyIndex = queue_family;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkDeviceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  info.pNext = features;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  info.enabledExtensionCount = std::uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkDevice device = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDevice(physical, &info, nullptr, &device));
  keep_drivers_loaded();  // and whatever the driver opened for the device
  return device;
}

int device_from_env() {
  const char* env = std::getenv("RASTER_DEVICE");
  if (!env || !*env) return -1;
  char* end = nullptr;
  const long v = std::strtol(env, &end, 10);
  if (*end != '\0' || v < 0 || v > 1000000)
    throw DeviceError(std::string("RASTER_DEVICE='") + env + "' is not a device index (see `raster devices`)");
  return int(v);
}

std::vector<VkPhysicalDevice> physical_devices(VkInstance instance) {
  std::uint32_t n = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, nullptr));
  std::vector<VkPhysicalDevice> devices(n);
  if (n) VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, devices.data()));
  devices.resize(n);
  return devices;
}

VkPhysicalDevice choose_physical_device(VkInstance instance, int device_index, const std::string& purpose,
                                        const std::function<std::string(VkPhysicalDevice)>& unsuitable) {
  const std::vector<VkPhysicalDevice> devices = physical_devices(instance);
  if (devices.empty()) throw DeviceError("no Vulkan physical device found (is a driver such as lavapipe installed?)");
  if (device_index < 0) device_index = device_from_env();
  if (device_index >= 0) {
    if (std::size_t(device_index) >= devices.size())
      throw DeviceError("Vulkan device " + std::to_string(device_index) + " does not exist (" +
                        std::to_string(devices.size()) + " found; see `raster devices`)");
    const std::string why = unsuitable(devices[device_index]);
    if (!why.empty()) throw DeviceError("Vulkan device " + std::to_string(device_index) + " cannot " + purpose + ": " + why);
    return devices[device_index];
  }
  std::string reasons;
  for (std::size_t i = 0; i < devices.size(); ++i) {
    const std::string why = unsuitable(devices[i]);
    if (why.empty()) return devices[i];
    reasons += " device " + std::to_string(i) + ": " + why + ";";
  }
  throw DeviceError("no Vulkan device can " + purpose + ":" + reasons);
}

}  // namespace ro::gpu
