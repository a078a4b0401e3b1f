#include "gpu_test_util.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <memory>

namespace ro::test {

GpuRenderer& gpu_renderer() {
  static std::unique_ptr<GpuRenderer> renderer = [] {
    GpuOptions options;
    options.validation = true;
    return std::make_unique<GpuRenderer>(options);
  }();
  return *renderer;
}

Agreement compare(const RenderResult& cpu, const RenderResult& gpu) {
  Agreement a;
  const Framebuffer &c = cpu.framebuffer, &g = gpu.framebuffer;
  a.counts_equal = cpu.stats.same_counts(gpu.stats);
  if (c.width != g.width || c.height != g.height) {
    a.id_differ = a.depth_differ = a.colour_differ = SIZE_MAX;
    return a;
  }
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const size_t i = c.index(x, y);
      const bool id = c.id[i] != g.id[i];
      const bool depth = std::memcmp(&c.depth[i], &g.depth[i], sizeof(float)) != 0;
      const bool colour = c.colour[i] != g.colour[i];
      a.id_differ += id, a.depth_differ += depth, a.colour_differ += colour;
      a.texel_differ += (c.texel[i] != g.texel[i]);
      if ((id || depth || colour) && a.where.empty())
        a.where = "first difference at (" + std::to_string(x) + "," + std::to_string(y) + "): id " +
                  std::to_string(c.id[i]) + " vs " + std::to_string(g.id[i]) + ", depth " + std::to_string(c.depth[i]) +
                  " vs " + std::to_string(g.depth[i]) + ", colour " + std::to_string(c.colour[i]) + " vs " +
                  std::to_string(g.colour[i]);
    }
  return a;
}

void expect_agreement(const LoadedScene& scene, Mode mode, float angle_deg, size_t max_colour_differ) {
  const RenderResult cpu = render_cpu(scene, mode, angle_deg);
  const RenderResult gpu = gpu_renderer().render(scene, mode, angle_deg);
  const Agreement a = compare(cpu, gpu);
  const std::string what = cpu.stats.model + " " + std::string(mode_name(mode)) + " " +
                           std::to_string(scene.scene.width) + "x" + std::to_string(scene.scene.height) +
                           " at " + std::to_string(angle_deg) + " deg: " + a.where;
  EXPECT_TRUE(a.counts_equal) << what << " back-facing/degenerate/outside/clipped/non-finite: cpu "
                              << cpu.stats.counts() << " gpu " << gpu.stats.counts();
  EXPECT_EQ(a.id_differ, 0u) << what;
  EXPECT_EQ(a.depth_differ, 0u) << what;
  EXPECT_LE(a.colour_differ, max_colour_differ) << what;
  EXPECT_EQ(a.texel_differ, 0u) << what;
  EXPECT_EQ(cpu.objects.size(), gpu.objects.size());
  EXPECT_EQ(gpu.stats.model, cpu.stats.model);
  EXPECT_EQ(gpu.stats.backend, "gpu");
  // Record the per-mode count for the report (ctest --verbose shows it).
  ::testing::Test::RecordProperty("colour_differ_" + std::string(mode_name(mode)), int(a.colour_differ));
}

}  // namespace ro::test
