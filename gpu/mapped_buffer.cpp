#include "mapped_buffer.h"

#include <algorithm>
#include <string>

#include "vk_check.h"

namespace ro::gpu {

MappedBuffer create_mapped_buffer(VkDevice device, const VkPhysicalDeviceMemoryProperties& memory, VkDeviceSize bytes,
                                  VkBufferUsageFlags usage, bool prefer_device_local, const char* what) {
  MappedBuffer b;
  try {
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = bytes;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(device, &info, nullptr, &b.buffer));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, b.buffer, &req);
    const VkMemoryPropertyFlags need = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    std::uint32_t type = UINT32_MAX;
    if (prefer_device_local) type = memory_type(memory, req.memoryTypeBits, need | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (type == UINT32_MAX) type = memory_type(memory, req.memoryTypeBits, need);
    if (type == UINT32_MAX) throw DeviceError(std::string("no host-visible, coherent memory for the ") + what + " buffer");
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = type;
    VK_CHECK(vkAllocateMemory(device, &alloc, nullptr, &b.memory));
    VK_CHECK(vkBindBufferMemory(device, b.buffer, b.memory, 0));
    VK_CHECK(vkMapMemory(device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
  } catch (...) {
    destroy_mapped_buffer(device, b);
    throw;
  }
  b.size = bytes;
  return b;
}

std::uint32_t memory_type(const VkPhysicalDeviceMemoryProperties& memory, std::uint32_t allowed, VkMemoryPropertyFlags flags) {
  for (std::uint32_t t = 0; t < memory.memoryTypeCount; ++t)
    if ((allowed & (1u << t)) && (memory.memoryTypes[t].propertyFlags & flags) == flags) return t;
  return UINT32_MAX;
}

bool ensure_mapped_buffer(VkDevice device, const VkPhysicalDeviceMemoryProperties& memory, MappedBuffer& b,
                          VkDeviceSize bytes, VkBufferUsageFlags usage, const char* what, bool headroom) {
  bytes = std::max<VkDeviceSize>(bytes, 256);
  if (b.size >= bytes) return false;
  destroy_mapped_buffer(device, b);
  b = create_mapped_buffer(device, memory, headroom ? bytes + bytes / 2 : bytes, usage, true, what);
  return true;
}

void destroy_mapped_buffer(VkDevice device, MappedBuffer& b) {
  if (b.mapped) vkUnmapMemory(device, b.memory);
  if (b.buffer) vkDestroyBuffer(device, b.buffer, nullptr);
  if (b.memory) vkFreeMemory(device, b.memory, nullptr);
  b = MappedBuffer{};
}

}  // namespace ro::gpu
