// The vk-raster backend: the driver's own fixed-function rasterizer (a Vulkan graphics pipeline)
// fed the contract's float32 window coordinates, returning the same RenderResult as the cpu and
// gpu backends. Coverage, depth interpolation, attribute interpolation and lines are the
// driver's; transforms, lighting and the shading equations are the contract's. docs/vk-raster.md.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "mode.h"
#include "frame_result.h"
#include "scene.h"

namespace ro {

struct VkRasterOptions {
  int device = -1;                 // physical device index; < 0: RASTER_DEVICE, else the first suitable
  std::optional<bool> validation;  // unset: RASTER_VALIDATION=1 in the environment
  // Test only: skip the y flip (and reverse the front face), so the driver's top-left rule
  // lands on the contract's bottom-left; compare must catch it. Also RASTER_VK_RASTER_WRONG_MAPPING=no-flip.
  bool wrong_mapping_no_flip = false;
};

namespace gpu {
class VkRasterDevice;
class VkRasterPipelines;
struct VkRasterBuffers;
}  // namespace gpu

// A device, its pipelines and buffers, reused frame after frame. Throws gpu::DeviceError for
// device problems and validation messages.
class VkRasterRenderer {
 public:
  explicit VkRasterRenderer(const VkRasterOptions& options = {});
  ~VkRasterRenderer();
  VkRasterRenderer(VkRasterRenderer&&) = delete;  // holds the device: neither moved nor copied

  RenderResult render(const LoadedScene& scene, Mode mode, float angle_deg);
  void render(const LoadedScene& scene, Mode mode, float angle_deg, RenderResult& out);

  std::string device_name() const;
  std::uint32_t sub_pixel_precision_bits() const;  // the device's subPixelPrecisionBits
  std::uint32_t sub_texel_precision_bits() const;  // the device's subTexelPrecisionBits
  bool bresenham_lines() const;                     // wireframe uses VK_EXT_line_rasterization's
  // "llvmpipe (...): subPixelPrecisionBits 8, wireframe: Bresenham lines (VK_EXT_line_rasterization)"
  std::string describe() const;
  // Vertices of the last frame whose flipped y, H - y in float32, did not snap to the flip of the
  // contract's snapped y (a rounding at a snapping tie); they are given the exact flip instead.
  std::size_t last_flip_corrections() const { return flip_corrections_; }

 private:
  std::unique_ptr<gpu::VkRasterDevice> device_;
  std::unique_ptr<gpu::VkRasterPipelines> pipelines_;
  std::unique_ptr<gpu::VkRasterBuffers> buffers_;
  bool no_flip_ = false;
  std::size_t flip_corrections_ = 0;
};

// One frame with a fresh device (the `raster render --backend vk-raster` path).
RenderResult render_vk_raster(const LoadedScene& scene, Mode mode, float angle_deg, const VkRasterOptions& options = {});

}  // namespace ro
