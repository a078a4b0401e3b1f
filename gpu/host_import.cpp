#include "host_import.h"

#include <cstdint>

#include "mapped_buffer.h"
#include "vk_check.h"

namespace ro::gpu {

HostImport import_host_range(const GpuContext& c, void* data, VkDeviceSize bytes, VkBufferUsageFlags usage) {
  HostImport h;
  const VkDeviceSize align = c.host_import_alignment();
  if (!c.imports_host_memory() || bytes == 0) return h;
  const auto address = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t base = address / align * align;
  h.offset = address - base;
  if (h.offset % c.properties().limits.minStorageBufferOffsetAlignment != 0) return HostImport{};
  const VkDeviceSize size = (h.offset + bytes + align - 1) / align * align;
  void* const pages = reinterpret_cast<void*>(base);

  auto properties_of = reinterpret_cast<PFN_vkGetMemoryHostPointerPropertiesEXT>(
      vkGetDeviceProcAddr(c.device(), "vkGetMemoryHostPointerPropertiesEXT"));
  if (!properties_of) return HostImport{};
  VkMemoryHostPointerPropertiesEXT host{};
  host.sType = VK_STRUCTURE_TYPE_MEMORY_HOST_POINTER_PROPERTIES_EXT;
  VK_CHECK(properties_of(c.device(), VK_EXTERNAL_MEMORY_HANDLE_TYPE_HOST_ALLOCATION_BIT_EXT, pages, &host));
  try {
    VkExternalMemoryBufferCreateInfo external{};
    external.sType = VK_STRUCTURE_TYPE_EXTERNAL_MEMORY_BUFFER_CREATE_INFO;
    external.handleTypes = VK_EXTERNAL_MEMORY_HANDLE_TYPE_HOST_ALLOCATION_BIT_EXT;
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.pNext = &external;
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(c.device(), &info, nullptr, &h.buffer));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(c.device(), h.buffer, &req);
    const std::uint32_t type = memory_type(c.memory_properties(), host.memoryTypeBits & req.memoryTypeBits,
                                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (type == UINT32_MAX || req.size > size) {
      release_host_import(c.device(), h);
      return h;
    }
    VkImportMemoryHostPointerInfoEXT import{};
    import.sType = VK_STRUCTURE_TYPE_IMPORT_MEMORY_HOST_POINTER_INFO_EXT;
    import.handleType = VK_EXTERNAL_MEMORY_HANDLE_TYPE_HOST_ALLOCATION_BIT_EXT;
    import.pHostPointer = pages;
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.pNext = &import;
    alloc.allocationSize = size;
    alloc.memoryTypeIndex = type;
    VK_CHECK(vkAllocateMemory(c.device(), &alloc, nullptr, &h.memory));
    VK_CHECK(vkBindBufferMemory(c.device(), h.buffer, h.memory, 0));
  } catch (...) {
    release_host_import(c.device(), h);
    throw;
  }
  return h;
}

void release_host_import(VkDevice device, HostImport& h) {
  if (h.buffer) vkDestroyBuffer(device, h.buffer, nullptr);
  if (h.memory) vkFreeMemory(device, h.memory, nullptr);
  h = HostImport{};
}

}  // namespace ro::gpu
