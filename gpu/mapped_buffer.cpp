#include "mapped_buffer.h"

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
    for (int pass = prefer_device_local ? 0 : 1; pass < 2 && type == UINT32_MAX; ++pass) {
      const VkMemoryPropertyFlags want = pass == 0 ? need | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT : need;
      for (std::uint32_t t = 0; t < memory.memoryTypeCount; ++t)
        if ((req.memoryTypeBits & (1u << t)) && (memory.memoryTypes[t].propertyFlags & want) == want) {
          type = t;
          break;
        }
    }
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

void destroy_mapped_buffer(VkDevice device, MappedBuffer& b) {
  if (b.mapped) vkUnmapMemory(device, b.memory);
  if (b.buffer) vkDestroyBuffer(device, b.buffer, nullptr);
  if (b.memory) vkFreeMemory(device, b.memory, nullptr);
  b = MappedBuffer{};
}

}  // namespace ro::gpu
