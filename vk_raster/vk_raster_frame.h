// vk-raster's host side of a frame (cpu/'s vertex stage and triangle setup): the vertices in
// the Vulkan frame (y flipped, exactly at snapping ties), one draw per object, the wireframe's
// outlines as line ends, the faceted colours, and the cull counts the driver does not give.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "frame_result.h"
#include "mode.h"
#include "scene.h"
#include "vk_raster_shared.h"

namespace ro::gpu {

// One draw per object: its range of indices (triangles) or line vertices (wireframe).
struct ObjectDraw {
  VkRasterPush push{};
  std::uint32_t first = 0, count = 0;
};

// The frame's vertex, index, line and faceted data, built on the host.
struct FrameInput {
  std::vector<VkRasterVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<VkRasterLineVertex> lines;
  std::vector<float> faceted;
  std::vector<ObjectDraw> draws;
};

// `texel_offsets`: each object's first texel in the packed texture buffer.
void build_frame(const LoadedScene& loaded, Mode mode, float angle_deg, bool no_flip, const std::vector<std::uint32_t>& texel_offsets,
                 FrameInput& in, RenderResult& r, std::size_t& corrections);

}  // namespace ro::gpu
