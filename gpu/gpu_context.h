// The Vulkan instance and device for the compute backend: headless (no window, no surface),
// Vulkan 1.2 with shaderInt64 and shaderBufferInt64Atomics, one compute queue, and optionally
// the Khronos validation layer with a messenger that prints and counts every message.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "headless_device.h"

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

class GpuContext : public HeadlessDevice {
 public:
  // device_index < 0: RASTER_DEVICE if set, else the first suitable device.
  GpuContext(int device_index, bool validation);

  // shaderFloat64 is there (and enabled): the float64 numeric variant can run.
  bool has_float64() const { return float64_; }
  // VK_EXT_external_memory_host is enabled: the renderer may import the caller's framebuffer
  // (host memory) as a buffer, where the device's memory is the host's (a cpu or integrated
  // device); its pointer and size must be multiples of host_import_alignment().
  bool imports_host_memory() const { return host_import_alignment_ != 0; }
  VkDeviceSize host_import_alignment() const { return host_import_alignment_; }

 private:
  bool float64_ = false;
  VkDeviceSize host_import_alignment_ = 0;
};

}  // namespace ro::gpu
