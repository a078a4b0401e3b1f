// Shared by the GPU tests: one device per test process, and the CPU-vs-GPU comparison.
#pragma once
#include <string>

#include "gpu_renderer.h"
#include "renderer.h"

namespace ro::test {

// A process-wide renderer with validation on (created on first use; throws without a device).
GpuRenderer& gpu_renderer();

struct Agreement {
  size_t id_differ = 0;      // pixels whose winning triangle (or "none") differs
  size_t depth_differ = 0;   // pixels whose depth bits differ
  size_t colour_differ = 0;  // pixels whose RGBA8 differs
  size_t texel_differ = 0;   // pixels whose sampled texel differs (where Framebuffer has texels)
  bool counts_equal = false; // RenderStats::same_counts
  std::string where;         // first differing pixel, for the failure message
};

Agreement compare(const RenderResult& cpu, const RenderResult& gpu);

// Renders on both backends and checks: same ids, same depth bits, same cull counts, and at
// most `max_colour_differ` colour pixels apart (0 on lavapipe).
void expect_agreement(const LoadedScene& scene, Mode mode, float angle_deg, size_t max_colour_differ = 0);

}  // namespace ro::test
