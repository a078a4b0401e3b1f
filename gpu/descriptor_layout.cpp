#include "descriptor_layout.h"

#include <map>

#include "vk_check.h"

namespace ro::gpu {

DescriptorLayout::DescriptorLayout(VkDevice device, const std::vector<VkDescriptorType>& types, VkShaderStageFlags stages,
                                   std::uint32_t push_bytes)
    : device_(device), types_(types), stages_(stages) {
  try {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    std::map<VkDescriptorType, std::uint32_t> counts;
    for (std::uint32_t i = 0; i < types.size(); ++i) {
      bindings.push_back({i, types[i], 1, stages, nullptr});
      ++counts[types[i]];
    }
    VkDescriptorSetLayoutCreateInfo set_info{};
    set_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    set_info.bindingCount = std::uint32_t(bindings.size());
    set_info.pBindings = bindings.data();
    VK_CHECK(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set_layout_));
    const VkPushConstantRange push{stages, 0, push_bytes};
    VkPipelineLayoutCreateInfo layout_info{};
    layout_info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &set_layout_;
    layout_info.pushConstantRangeCount = 1;
    layout_info.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(device, &layout_info, nullptr, &layout_));
    std::vector<VkDescriptorPoolSize> sizes;
    for (auto [type, n] : counts) sizes.push_back({type, n});
    VkDescriptorPoolCreateInfo pool_info{};
    pool_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    pool_info.maxSets = 1;
    pool_info.poolSizeCount = std::uint32_t(sizes.size());
    pool_info.pPoolSizes = sizes.data();
    VK_CHECK(vkCreateDescriptorPool(device, &pool_info, nullptr, &pool_));
    VkDescriptorSetAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    alloc.descriptorPool = pool_;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &set_layout_;
    VK_CHECK(vkAllocateDescriptorSets(device, &alloc, &set_));
  } catch (...) {
    release();
    throw;
  }
}

DescriptorLayout::~DescriptorLayout() { release(); }

void DescriptorLayout::release() {
  if (pool_) vkDestroyDescriptorPool(device_, pool_, nullptr);  // frees the set
  if (layout_) vkDestroyPipelineLayout(device_, layout_, nullptr);
  if (set_layout_) vkDestroyDescriptorSetLayout(device_, set_layout_, nullptr);
  pool_ = VK_NULL_HANDLE, layout_ = VK_NULL_HANDLE, set_layout_ = VK_NULL_HANDLE, set_ = VK_NULL_HANDLE;
}

void DescriptorLayout::write(const std::vector<VkDescriptorBufferInfo>& buffers, const std::vector<VkBufferView>& views) const {
  std::vector<VkWriteDescriptorSet> writes;
  for (std::uint32_t i = 0; i < types_.size(); ++i) {
    const bool texel = types_[i] == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
    writes.push_back({VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, set_, i, 0, 1, types_[i], nullptr,
                      texel ? nullptr : &buffers.at(i), texel ? &views.at(i) : nullptr});
  }
  vkUpdateDescriptorSets(device_, std::uint32_t(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace ro::gpu
