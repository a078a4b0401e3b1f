// The CPU half of presentation: an RGBA8 image with rows bottom first (y up, as every frame and
// heatmap here) written into a swapchain-sized buffer with rows top first (as Vulkan images are
// addressed), channels in the swapchain's order, scaled by the largest factor that fits without
// distortion (nearest sample) and centred, black around it. Pure, so it is tested without a window.
#pragma once
#include <cstdint>

namespace ro::gpu {

// Where the image lands in the target: offset and size in target pixels.
struct LetterboxRect {
  int x = 0, y = 0, width = 0, height = 0;  // y counted from the top row of the target
};

// The largest undistorted fit of src_w x src_h into dst_w x dst_h, centred (never 0 wide or high
// when both sizes are positive).
LetterboxRect letterbox_rect(int src_w, int src_h, int dst_w, int dst_h);

// `src`: src_w*src_h pixels, R in the low byte, row 0 the bottom. `dst`: dst_w*dst_h pixels, row 0
// the top, R in the low byte unless `bgra` (then B in the low byte, for B8G8R8A8 formats).
// Alpha is written as 255.
void letterbox(const std::uint32_t* src, int src_w, int src_h, std::uint32_t* dst, int dst_w, int dst_h, bool bgra);

}  // namespace ro::gpu
