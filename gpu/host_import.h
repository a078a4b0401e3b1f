// The caller's framebuffer colour, imported as device memory (VK_EXT_external_memory_host), so
// that on a device working in host memory (lavapipe) the frame is written in place and needs
// no read-back copy.
#pragma once
#include <vulkan/vulkan.h>

#include "gpu_context.h"

namespace ro::gpu {

struct HostImport {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;  // where the caller's first byte is in `buffer`
  explicit operator bool() const { return buffer != VK_NULL_HANDLE; }
};

// Imports the whole pages that hold [data, data + bytes) (an import starts and ends on the
// device's alignment); the device is only ever given the range itself, at `offset`. Returns an
// empty HostImport where the device cannot import it (no extension, an offset the storage
// descriptors cannot take, no memory type): the caller then copies. Throws DeviceError where
// a Vulkan call fails.
HostImport import_host_range(const GpuContext& c, void* data, VkDeviceSize bytes, VkBufferUsageFlags usage);
void release_host_import(VkDevice device, HostImport& h);

}  // namespace ro::gpu
