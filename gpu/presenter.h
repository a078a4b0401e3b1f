// Shows CPU images in a window through a Vulkan swapchain: each frame is written (flipped to
// rows top first, channels swizzled, letterboxed; gpu/letterbox.h) into a host-visible staging
// buffer, copied into the acquired swapchain image with vkCmdCopyBufferToImage between layout
// transitions (UNDEFINED -> TRANSFER_DST_OPTIMAL -> PRESENT_SRC_KHR), and presented. Two frames
// in flight, each with its own staging buffer, command buffer, "acquired" semaphore and fence;
// one "copied" semaphore per swapchain image. The swapchain is recreated when the window's size
// changes and when acquire or present says it is out of date or suboptimal.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mapped_buffer.h"
#include "present_device.h"
#include "swapchain.h"

namespace ro::gpu {

class Presenter {
 public:
  // Throws DeviceError when no device can present to the surface.
  Presenter(const std::vector<std::string>& instance_extensions, const SurfaceFactory& create_surface,
            int device_index, bool validation);
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  // Shows `rgba` (width*height, R in the low byte, rows bottom first) in a window whose
  // framebuffer is window_w x window_h, scaled to fit undistorted. Returns false when nothing was
  // shown (minimised window, or the swapchain had to be recreated first; draw again).
  bool present(const std::uint32_t* rgba, int width, int height, int window_w, int window_h);

  const std::string& device_name() const { return device_->name(); }
  std::size_t validation_messages() const { return device_->validation_messages(); }
  VkExtent2D extent() const { return swapchain_.extent; }

 private:
  static constexpr int FRAMES_IN_FLIGHT = 2;
  struct Frame {
    VkCommandBuffer commands = VK_NULL_HANDLE;
    VkSemaphore acquired = VK_NULL_HANDLE;
    VkFence done = VK_NULL_HANDLE;
    MappedBuffer staging;
  };
  void recreate(VkExtent2D wanted);
  void ensure_staging(Frame& f, VkDeviceSize bytes);
  void record_copy(const Frame& f, VkImage image);
  void release();

  std::unique_ptr<PresentDevice> device_;
  Swapchain swapchain_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  std::array<Frame, FRAMES_IN_FLIGHT> frames_{};
  int frame_ = 0;
  bool stale_ = false;  // acquire or present said suboptimal or out of date
};

}  // namespace ro::gpu
