// One frame of `raster view`: the chosen backend's render, or in the diff view the cpu's and the
// other backend's (gpu, or vk-raster when it is shown) renders of the same frame and the heatmap of their difference (compare/images.h), with what
// the title shows.
#pragma once
#include <cstdint>
#include <vector>

#include "backends.h"
#include "images.h"
#include "viewer_state.h"

namespace ro {

// Kept from frame to frame, so each frame reuses the last one's buffers.
struct ViewFrame {
  int width = 0, height = 0;
  const std::vector<std::uint32_t>* rgba = nullptr;  // RGBA8, R in the low byte, rows bottom first
  FrameFacts facts;
  RenderResult cpu, gpu, vk;  // the backends' last renders; `rgba` points into one, or into
  Image heatmap;          // the heatmap in the diff view
};

// `scene` is already animated and sized. Throws DeviceError when the gpu backend fails.
void draw_view_frame(Backends& backends, const LoadedScene& scene, const ViewerState& state, ViewFrame& frame);

}  // namespace ro
