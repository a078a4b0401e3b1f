#include "presenter.h"

#include <cstring>

#include "command_recorder.h"
#include "letterbox.h"

namespace ro::gpu {
namespace {

VkImageMemoryBarrier image_barrier(VkImage image, VkImageLayout from, VkImageLayout to, VkAccessFlags src,
                                   VkAccessFlags dst) {
  VkImageMemoryBarrier b{};
  b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
  b.srcAccessMask = src;
  b.dstAccessMask = dst;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  return b;
}

}  // namespace

Presenter::Presenter(const std::vector<std::string>& instance_extensions, const SurfaceFactory& create_surface,
                     int device_index, bool validation)
    : device_(std::make_unique<PresentDevice>(instance_extensions, create_surface, device_index, validation)) {
  try {
    VkDevice d = device_->device();
    pool_ = create_command_pool(d, device_->queue_family());
    for (Frame& f : frames_) {
      f.commands = allocate_command_buffer(d, pool_);
      VkSemaphoreCreateInfo s{};
      s.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
      VK_CHECK(vkCreateSemaphore(d, &s, nullptr, &f.acquired));
      f.done = create_fence(d, true);  // signalled: the first wait returns at once
    }
  } catch (...) {
    release();
    throw;
  }
}

Presenter::~Presenter() { release(); }

void Presenter::release() {
  if (!device_ || !device_->device()) return;
  VkDevice d = device_->device();
  vkDeviceWaitIdle(d);  // nothing may still use what is destroyed below
  for (Frame& f : frames_) {
    destroy_mapped_buffer(d, f.staging);
    if (f.done) vkDestroyFence(d, f.done, nullptr);
    if (f.acquired) vkDestroySemaphore(d, f.acquired, nullptr);
    f = Frame{};
  }
  if (pool_) vkDestroyCommandPool(d, pool_, nullptr);
  pool_ = VK_NULL_HANDLE;
  destroy_swapchain(*device_, swapchain_);
  device_.reset();
}

// Called only after the frame's fence has signalled, so its old buffer is no longer read.
void Presenter::ensure_staging(Frame& f, VkDeviceSize bytes) {
  if (f.staging.size >= bytes) return;
  destroy_mapped_buffer(device_->device(), f.staging);
  f.staging = create_mapped_buffer(device_->device(), device_->memory_properties(), bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                   false, "presenter's staging");
}

void Presenter::recreate(VkExtent2D wanted) {
  VkDevice d = device_->device();
  VK_CHECK(vkDeviceWaitIdle(d));  // the old swapchain's images and semaphores are idle
  Swapchain old = swapchain_;
  swapchain_ = Swapchain{};
  try {
    swapchain_ = create_swapchain(*device_, wanted, old.handle);
  } catch (...) {
    destroy_swapchain(*device_, old);
    throw;
  }
  destroy_swapchain(*device_, old);
  stale_ = false;
}

void Presenter::record_copy(const Frame& f, VkImage image) {
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(f.commands, &begin));
  // The old contents are not needed (UNDEFINED); the transfer stage waits on the acquire
  // semaphore (see the submit), so this barrier only orders the layout change before the copy.
  VkImageMemoryBarrier to_dst = image_barrier(image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                              0, VK_ACCESS_TRANSFER_WRITE_BIT);
  vkCmdPipelineBarrier(f.commands, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &to_dst);
  VkBufferImageCopy region{};
  region.bufferOffset = 0;
  region.bufferRowLength = 0;  // tightly packed, extent.width pixels a row
  region.bufferImageHeight = 0;
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {swapchain_.extent.width, swapchain_.extent.height, 1};
  vkCmdCopyBufferToImage(f.commands, f.staging.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  // Presentation needs no access mask: the semaphore signalled after this submit makes the
  // write visible to the presentation engine.
  VkImageMemoryBarrier to_present = image_barrier(image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                                  VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_ACCESS_TRANSFER_WRITE_BIT, 0);
  vkCmdPipelineBarrier(f.commands, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0, 0, nullptr,
                       0, nullptr, 1, &to_present);
  VK_CHECK(vkEndCommandBuffer(f.commands));
}

bool Presenter::present(const std::uint32_t* rgba, int width, int height, int window_w, int window_h) {
  if (window_w <= 0 || window_h <= 0) return false;  // minimised
  const VkExtent2D wanted{std::uint32_t(window_w), std::uint32_t(window_h)};
  if (!swapchain_.handle || stale_ || wanted.width != swapchain_.extent.width ||
      wanted.height != swapchain_.extent.height) {
    recreate(wanted);
    if (!swapchain_.handle) return false;
  }
  VkDevice d = device_->device();
  Frame& f = frames_[frame_];
  VK_CHECK(vkWaitForFences(d, 1, &f.done, VK_TRUE, UINT64_MAX));  // its buffer and semaphore are free

  std::uint32_t index = 0;
  const VkResult acquired = vkAcquireNextImageKHR(d, swapchain_.handle, UINT64_MAX, f.acquired, VK_NULL_HANDLE, &index);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {  // nothing was signalled; try again next frame
    stale_ = true;
    return false;
  }
  if (acquired == VK_SUBOPTIMAL_KHR) stale_ = true;  // the semaphore is signalled: use the image
  else VK_CHECK(acquired);

  const VkExtent2D e = swapchain_.extent;
  ensure_staging(f, VkDeviceSize(e.width) * e.height * 4);
  letterbox(rgba, width, height, static_cast<std::uint32_t*>(f.staging.mapped), int(e.width), int(e.height), swapchain_.bgra);
  VK_CHECK(vkResetFences(d, 1, &f.done));
  VK_CHECK(vkResetCommandBuffer(f.commands, 0));
  record_copy(f, swapchain_.images[index]);

  const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &f.acquired;
  submit.pWaitDstStageMask = &wait_stage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &f.commands;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &swapchain_.copied[index];
  VK_CHECK(vkQueueSubmit(device_->queue(), 1, &submit, f.done));

  VkPresentInfoKHR present{};
  present.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &swapchain_.copied[index];
  present.swapchainCount = 1;
  present.pSwapchains = &swapchain_.handle;
  present.pImageIndices = &index;
  const VkResult presented = vkQueuePresentKHR(device_->queue(), &present);
  frame_ = (frame_ + 1) % FRAMES_IN_FLIGHT;
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) stale_ = true;
  else VK_CHECK(presented);
  return true;
}

}  // namespace ro::gpu
