#include "device_buffers.h"

#include <string>

#include "descriptor_layout.h"

namespace ro::gpu {
namespace {

// Which binding each view reads, in what format (gpu_shared.h's VIEW_*).
constexpr std::array<std::uint32_t, VIEW_COUNT> VIEW_BINDINGS = {
    BINDING_SHADE, BINDING_SETUP, BINDING_TEXELS, BINDING_VERTICES_OUT, BINDING_WORK, BINDING_INDICES,
    BINDING_POSITIONS, BINDING_NORMALS, BINDING_UVS};
constexpr std::array<VkFormat, VIEW_COUNT> VIEW_FORMATS = {
    VK_FORMAT_R32G32B32A32_UINT, VK_FORMAT_R32G32B32A32_UINT, VK_FORMAT_R32_UINT,
    VK_FORMAT_R32G32B32A32_UINT, VK_FORMAT_R32G32_UINT,       VK_FORMAT_R32_UINT,
    VK_FORMAT_R32_UINT,          VK_FORMAT_R32_UINT,          VK_FORMAT_R32_UINT};

VkDeviceSize texel_bytes(VkFormat f) { return f == VK_FORMAT_R32_UINT ? 4 : f == VK_FORMAT_R32G32_UINT ? 8 : 16; }

int view_of(std::uint32_t binding) {
  for (std::uint32_t k = 0; k < VIEW_COUNT; ++k)
    if (VIEW_BINDINGS[k] == binding) return int(k);
  return -1;
}

}  // namespace

DeviceBuffers::~DeviceBuffers() {
  release_host_import(context->device(), colour_import);
  for (VkBufferView& v : views)
    if (v) vkDestroyBufferView(context->device(), v, nullptr);
  for (MappedBuffer& x : b) destroy_mapped_buffer(context->device(), x);
}

void DeviceBuffers::ensure(std::uint32_t i, VkDeviceSize bytes, const char* what) {
  bytes = std::max<VkDeviceSize>(bytes, 256);
  if (b[i].size >= bytes) return;
  const VkPhysicalDeviceLimits& limits = context->properties().limits;
  if (bytes > limits.maxStorageBufferRange)
    throw DeviceError(std::string("the ") + what + " buffer needs " + std::to_string(bytes) +
                      " bytes, more than this device's maxStorageBufferRange (" +
                      std::to_string(limits.maxStorageBufferRange) + "); use a smaller size or mesh");
  const int view = view_of(i);
  if (view >= 0) {
    const VkDeviceSize texel = texel_bytes(VIEW_FORMATS[view]);
    bytes = (bytes + texel - 1) / texel * texel;
    if (bytes / texel > limits.maxTexelBufferElements)
      throw DeviceError(std::string("the ") + what + " buffer needs " + std::to_string(bytes / texel) +
                        " texel-buffer elements, more than this device's maxTexelBufferElements (" +
                        std::to_string(limits.maxTexelBufferElements) + "); use a smaller mesh or texture");
    if (views[view]) vkDestroyBufferView(context->device(), views[view], nullptr), views[view] = VK_NULL_HANDLE;
  }
  if (i == BINDING_DEPTH_KEYS) depth_keys_cleared = 0;
  const VkBufferUsageFlags usage =
      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
      VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |  // the tile list's dispatch command
      (view >= 0 ? VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT : 0);
  ensure_mapped_buffer(context->device(), context->memory_properties(), b[i], bytes, usage, what);
  if (view >= 0) {
    VkBufferViewCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO;
    info.buffer = b[i].buffer;
    info.format = VIEW_FORMATS[view];
    info.offset = 0;
    info.range = VK_WHOLE_SIZE;
    VK_CHECK(vkCreateBufferView(context->device(), &info, nullptr, &views[view]));
  }
  changed = true;
}

std::vector<VkDescriptorType> DeviceBuffers::descriptor_types() {
  std::vector<VkDescriptorType> types(BINDING_COUNT, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  types.resize(BINDING_COUNT + VIEW_COUNT, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER);
  return types;
}

void DeviceBuffers::write_descriptors(const DescriptorLayout& layout) {
  if (!changed) return;
  std::vector<VkDescriptorBufferInfo> infos(BINDING_COUNT + VIEW_COUNT);
  std::vector<VkBufferView> texel_views(BINDING_COUNT + VIEW_COUNT, VK_NULL_HANDLE);
  for (std::uint32_t i = 0; i < BINDING_COUNT; ++i)
    infos[i] = i == BINDING_COLOUR && colour_import ? VkDescriptorBufferInfo{colour_import.buffer, colour_import.offset, colour_bytes}
                                                    : VkDescriptorBufferInfo{b[i].buffer, 0, VK_WHOLE_SIZE};
  for (std::uint32_t k = 0; k < VIEW_COUNT; ++k) texel_views[BINDING_COUNT + k] = views[k];
  layout.write(infos, texel_views);
  changed = false;
}

}  // namespace ro::gpu
