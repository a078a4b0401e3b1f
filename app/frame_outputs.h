// The files a render writes besides the PNG: depth and triangle ids as PFM, stats as JSON.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "renderer.h"

namespace ro {

// Depth as one-channel PFM: window z per pixel, 1.0 where nothing was drawn.
std::vector<std::uint8_t> depth_pfm(const Framebuffer& fb);
// Triangle ids as three-channel PFM: (object id, triangle index in its mesh, texel index), or
// (-1, -1, -1) where no triangle won; the texel index T*w + S is -1 where no texture was
// sampled. Exact below 2^24 (meshes are limited to that; textures above 4096x4096 lose it).
std::vector<std::uint8_t> id_pfm(const Framebuffer& fb, const std::vector<ObjectRange>& objects);
// The frame ms of `raster render --repeat N`: the same frame rendered N times.
struct FrameTimes {
  int count = 0;
  double median = 0.0, min = 0.0;
};
FrameTimes frame_times(std::vector<double> ms);

// `times`, when given (--repeat), adds repeat, ms_median and ms_min.
std::string stats_json(const RenderStats& stats, int width, int height, float angle_deg, const FrameTimes* times = nullptr);
// The one-line summary: model, vertices, triangles, culled (the seed's title order), mode, time;
// with `times`, the median and minimum of the repeated frames.
std::string summary_line(const RenderStats& stats, const FrameTimes* times = nullptr);

}  // namespace ro
