// One frame of `raster view`: the chosen backend's render, or in the diff view both backends'
// renders of the same frame and the heatmap of their difference (compare/images.h), with what
// the title shows.
#pragma once
#include <cstdint>
#include <vector>

#include "backends.h"
#include "viewer_state.h"

namespace ro {

struct ViewFrame {
  int width = 0, height = 0;
  std::vector<std::uint32_t> rgba;  // RGBA8, R in the low byte, rows bottom first
  FrameFacts facts;
};

// `scene` is already animated and sized. Throws DeviceError when the gpu backend fails.
ViewFrame draw_view_frame(Backends& backends, const LoadedScene& scene, const ViewerState& state);

}  // namespace ro
