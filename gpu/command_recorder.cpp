#include "command_recorder.h"

namespace ro::gpu {

VkCommandPool create_command_pool(VkDevice device, std::uint32_t queue_family) {
  VkCommandPoolCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  info.queueFamilyIndex = queue_family;
  VkCommandPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateCommandPool(device, &info, nullptr, &pool));
  return pool;
}

VkCommandBuffer allocate_command_buffer(VkDevice device, VkCommandPool pool) {
  VkCommandBufferAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  info.commandPool = pool;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device, &info, &cmd));
  return cmd;
}

VkFence create_fence(VkDevice device, bool signalled) {
  VkFenceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  info.flags = signalled ? VK_FENCE_CREATE_SIGNALED_BIT : 0;
  VkFence fence = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device, &info, nullptr, &fence));
  return fence;
}

CommandRecorder::CommandRecorder(const HeadlessDevice& device, std::uint32_t timestamps) : d_(device), count_(timestamps) {
  try {
    pool_ = create_command_pool(d_.device(), d_.queue_family());
    cmd_ = allocate_command_buffer(d_.device(), pool_);
    fence_ = create_fence(d_.device(), false);
    if (d_.timestamp_valid_bits() > 0 && count_ > 0) {
      VkQueryPoolCreateInfo q{};
      q.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
      q.queryType = VK_QUERY_TYPE_TIMESTAMP;
      q.queryCount = count_;
      VK_CHECK(vkCreateQueryPool(d_.device(), &q, nullptr, &queries_));
    }
  } catch (...) {
    release();
    throw;
  }
}

CommandRecorder::~CommandRecorder() { release(); }

void CommandRecorder::release() {
  VkDevice dev = d_.device();
  if (queries_) vkDestroyQueryPool(dev, queries_, nullptr);
  if (fence_) vkDestroyFence(dev, fence_, nullptr);
  if (pool_) vkDestroyCommandPool(dev, pool_, nullptr);  // frees cmd_
  queries_ = VK_NULL_HANDLE, fence_ = VK_NULL_HANDLE, pool_ = VK_NULL_HANDLE, cmd_ = VK_NULL_HANDLE;
}

void CommandRecorder::begin() {
  VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd_, &info));
  times_.clear();
}

void CommandRecorder::submit() {
  VK_CHECK(vkEndCommandBuffer(cmd_));
  VkSubmitInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  info.commandBufferCount = 1;
  info.pCommandBuffers = &cmd_;
  VK_CHECK(vkQueueSubmit(d_.queue(), 1, &info, fence_));
}

void CommandRecorder::wait() {
  VK_CHECK(vkWaitForFences(d_.device(), 1, &fence_, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(d_.device(), 1, &fence_));
}

void CommandRecorder::barrier(VkPipelineStageFlags stage, VkAccessFlags access) {
  VkMemoryBarrier b{};
  b.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
  b.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = access;
  vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, stage, 0, 1, &b, 0,
                       nullptr, 0, nullptr);
}

void CommandRecorder::timestamp(std::uint32_t i, VkPipelineStageFlagBits stage) {
  if (!queries_) return;
  if (i == 0) vkCmdResetQueryPool(cmd_, queries_, 0, count_);  // a frame's first timestamp resets them all
  vkCmdWriteTimestamp(cmd_, stage, queries_, i);
}

double CommandRecorder::ms_between(std::uint32_t a, std::uint32_t b) {
  if (!queries_) return 0.0;
  if (times_.empty()) {
    times_.resize(count_);
    VK_CHECK(vkGetQueryPoolResults(d_.device(), queries_, 0, count_, count_ * sizeof(std::uint64_t), times_.data(),
                                   sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  }
  const std::uint32_t bits = d_.timestamp_valid_bits();
  const std::uint64_t mask = bits >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << bits) - 1;
  return double((times_[b] - times_[a]) & mask) * double(d_.properties().limits.timestampPeriod) * 1e-6;
}

}  // namespace ro::gpu
