// A buffer in host-visible, coherent memory, persistently mapped: the compute backend's storage
// buffers and the presenter's staging buffers. On lavapipe (and integrated GPUs) all memory is
// host-visible; a discrete GPU would rather use device-local memory and staging copies (not
// done here).
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>

namespace ro::gpu {

struct MappedBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
};

// With `prefer_device_local`, a memory type that is also device-local is taken when there is
// one. Throws DeviceError (`what` names the buffer) and leaves nothing allocated.
MappedBuffer create_mapped_buffer(VkDevice device, const VkPhysicalDeviceMemoryProperties& memory, VkDeviceSize bytes,
                                  VkBufferUsageFlags usage, bool prefer_device_local, const char* what);

// The first memory type among `allowed` (a mask of type indices) with every flag of `flags`, or
// UINT32_MAX when there is none.
std::uint32_t memory_type(const VkPhysicalDeviceMemoryProperties& memory, std::uint32_t allowed, VkMemoryPropertyFlags flags);

// Makes `b` hold at least `bytes` (256 at the least; with `headroom`, half as much again when it
// grows), recreating it, without its contents, when it is smaller. Returns whether it did.
bool ensure_mapped_buffer(VkDevice device, const VkPhysicalDeviceMemoryProperties& memory, MappedBuffer& b,
                          VkDeviceSize bytes, VkBufferUsageFlags usage, const char* what, bool headroom = false);

// Unmaps and frees `b` (if it holds anything) and empties it.
void destroy_mapped_buffer(VkDevice device, MappedBuffer& b);

}  // namespace ro::gpu
