// One command buffer with its pool and fence, and a timestamp query pool: what a headless backend
// records each frame into (the compute backend and vk-raster), then submits and waits for.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "headless_device.h"

namespace ro::gpu {

VkCommandPool create_command_pool(VkDevice device, std::uint32_t queue_family);  // resettable buffers
VkCommandBuffer allocate_command_buffer(VkDevice device, VkCommandPool pool);
VkFence create_fence(VkDevice device, bool signalled);

class CommandRecorder {
 public:
  // `timestamps` queries, where the queue has timestamps (else none are written or read).
  CommandRecorder(const HeadlessDevice& device, std::uint32_t timestamps);
  ~CommandRecorder();
  CommandRecorder(const CommandRecorder&) = delete;
  CommandRecorder& operator=(const CommandRecorder&) = delete;

  VkCommandBuffer cmd() const { return cmd_; }
  void begin();  // resets the buffer and its timestamps, begins a one-time submission
  void submit();  // ends and submits, signalling the fence
  void wait();    // for the last submission
  void submit_and_wait() { submit(), wait(); }

  // Earlier shader and transfer writes visible to `access` at `stage`.
  void barrier(VkPipelineStageFlags stage, VkAccessFlags access);
  // Timestamp 0 is a frame's first: writing it resets them all.
  void timestamp(std::uint32_t i, VkPipelineStageFlagBits stage = VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
  // Milliseconds from timestamp a to b of the last frame (modulo the queue's valid bits); the
  // timestamps are read once a frame, by the first call after wait().
  bool has_timestamps() const { return queries_ != VK_NULL_HANDLE; }
  double ms_between(std::uint32_t a, std::uint32_t b);

 private:
  void release();
  const HeadlessDevice& d_;
  std::uint32_t count_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkQueryPool queries_ = VK_NULL_HANDLE;
  std::vector<std::uint64_t> times_;  // empty until read after the last wait
};

}  // namespace ro::gpu
