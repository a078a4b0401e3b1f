// One descriptor set layout, a pipeline layout of it and one push-constant range, and the one
// descriptor set a backend binds (the compute backend's storage buffers and texel views,
// vk-raster's two storage buffers).
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace ro::gpu {

class DescriptorLayout {
 public:
  // Binding i of the set is of type types[i], seen by `stages`.
  DescriptorLayout(VkDevice device, const std::vector<VkDescriptorType>& types, VkShaderStageFlags stages,
                   std::uint32_t push_bytes);
  ~DescriptorLayout();
  DescriptorLayout(const DescriptorLayout&) = delete;
  DescriptorLayout& operator=(const DescriptorLayout&) = delete;

  VkPipelineLayout layout() const { return layout_; }
  VkDescriptorSet set() const { return set_; }
  VkShaderStageFlags stages() const { return stages_; }
  // Points binding i at buffers[i] (a storage buffer) or views[i] (a texel buffer), as its type says.
  void write(const std::vector<VkDescriptorBufferInfo>& buffers, const std::vector<VkBufferView>& views) const;

 private:
  void release();
  VkDevice device_;
  std::vector<VkDescriptorType> types_;
  VkShaderStageFlags stages_;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace ro::gpu
