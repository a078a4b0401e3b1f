// ms per frame of every mode on the ogre at 1600x900 and 3840x2160 (and the cube at 1600x900): the gpu
// backend (Vulkan compute, one device reused frame after frame) and vk-raster (the driver's own
// rasterizer, the in-run anchor for speed targets; docs/vk-raster.md) beside the cpu reference, in
// the same run. Wall-clock time
// (the device's work runs on other threads on lavapipe). The gpu rows also report the device
// time per stage from the timestamp queries (ms per frame, averaged).
//   build/release/bench/bench_gpu [--benchmark_filter=ogre]
// cpu-t1 rows: the reference on one thread, cpu rows: on every core; LP_NUM_THREADS=1 puts
// llvmpipe (gpu and vk-raster rows) on one thread too (docs/benchmarks.md).
// and the stiff set's million-triangle and huge-knot cases: --benchmark_filter=stiff
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "gpu_renderer.h"
#include "renderer.h"
#include "scene.h"
#include "vk_raster.h"

namespace {

ro::LoadedScene load_mesh(const std::string& mesh, const std::string& texture, int width = 1600, int height = 900) {
  ro::Scene s = ro::default_scene();  // 1600x900, the seed camera and light
  s.width = width, s.height = height;
  s.objects[0].mesh = mesh;
  s.objects[0].texture = texture;
  return ro::load_scene(s);
}

// 40k triangles of a few pixels each: the small-triangle path.
const ro::LoadedScene& ogre() {
  static const ro::LoadedScene scene =
      load_mesh(ro::shared_asset_dir() + "/meshes/ogre.obj", ro::shared_asset_dir() + "/textures/ogre.png");
  return scene;
}

const ro::LoadedScene& ogre_4k() {
  static const ro::LoadedScene scene = load_mesh(ro::shared_asset_dir() + "/meshes/ogre.obj",
                                                 ro::shared_asset_dir() + "/textures/ogre.png", 3840, 2160);
  return scene;
}

// A million triangles of about a pixel each (scene/procedural_mesh.h), the ogre's texture.
const ro::LoadedScene& grid_1m() {
  static const ro::LoadedScene scene =
      load_mesh("procedural:grid:1000x500", ro::shared_asset_dir() + "/textures/ogre.png", 1600, 900);
  return scene;
}

// 12 triangles covering hundreds of thousands of pixels each: the big-triangle (binning) path.
const ro::LoadedScene& cube() {
  static const ro::LoadedScene scene =
      load_mesh(ro::asset_dir() + "/meshes/cube.obj", ro::asset_dir() + "/textures/checker.tex");
  return scene;
}

// Stiff cases (assets/scenes/sets/stiff.json) at their own 320x180: a million triangles, and the
// torus knot's surface at scale 1e5, where thousands of triangles are clipped to the guard band.
const ro::LoadedScene& stiff(const char* file) {
  static std::map<std::string, ro::LoadedScene> scenes;
  auto it = scenes.find(file);
  if (it == scenes.end())
    it = scenes.emplace(file, ro::load_scene(ro::load_scene_file(ro::asset_dir() + "/scenes/stiff/" + file))).first;
  return it->second;
}

ro::GpuRenderer& gpu() {
  static ro::GpuRenderer renderer{ro::GpuOptions{}};
  return renderer;
}

ro::VkRasterRenderer& vk_raster() {
  static ro::VkRasterRenderer renderer{ro::VkRasterOptions{}};
  return renderer;
}

// Buffers reused frame after frame, as in bench_cpu (the gpu rows also include allocating the
// returned framebuffer and the read-back copy).
// `threads`: 1, or 0 for every core ("cpu-t1" and "cpu" rows).
void bench_cpu(benchmark::State& state, const ro::LoadedScene* scene, ro::Mode mode, float angle, int threads) {
  ro::RenderResult r;
  for (auto _ : state) {
    ro::render_cpu(*scene, mode, angle, r, {ro::FrameOutputs::all(), false, threads});
    benchmark::DoNotOptimize(r.framebuffer.colour.data());
  }
}

void bench_gpu(benchmark::State& state, const ro::LoadedScene* scene, ro::Mode mode, float angle) {
  std::map<std::string, double> stage_sum;
  gpu().render(*scene, mode, angle);  // warm-up: llvmpipe JIT-compiles at first dispatch; buffers get sized
  for (auto _ : state) {
    ro::RenderResult r = gpu().render(*scene, mode, angle);
    for (const auto& [stage, ms] : r.stats.stage_ms) stage_sum[stage] += ms;
    benchmark::DoNotOptimize(r);
  }
  for (const auto& [stage, ms] : stage_sum)
    state.counters[stage + "_ms"] = benchmark::Counter(ms / double(state.iterations()));
}

// The host's vertex stage and setup (counts, outlines), the draw and the read-back, as the stats say.
void bench_vk_raster(benchmark::State& state, const ro::LoadedScene* scene, ro::Mode mode, float angle) {
  std::map<std::string, double> stage_sum;
  ro::RenderResult r;
  vk_raster().render(*scene, mode, angle, r);  // warm-up: llvmpipe compiles the pipeline at first use
  for (auto _ : state) {
    vk_raster().render(*scene, mode, angle, r);
    for (const auto& [stage, ms] : r.stats.stage_ms) stage_sum[stage] += ms;
    benchmark::DoNotOptimize(r.framebuffer.colour.data());
  }
  for (const auto& [stage, ms] : stage_sum)
    state.counters[stage + "_ms"] = benchmark::Counter(ms / double(state.iterations()));
}

// A benchmark's name from its parts. Built with append: GCC 12 at -O3 reports a false
// -Wrestrict inside the inlined `const char* + std::string` operator+ (GCC bug 105329).
std::string join(std::initializer_list<std::string_view> parts) {
  std::string name;
  for (std::string_view p : parts) name.append(p);
  return name;
}

}  // namespace

int main(int argc, char** argv) {
  const std::pair<const char*, const ro::LoadedScene* (*)()> scenes[] = {{"ogre_1600x900", [] { return &ogre(); }},
                                                                         {"ogre_3840x2160", [] { return &ogre_4k(); }},
                                                                         {"grid_1M_1600x900", [] { return &grid_1m(); }},
                                                                         {"cube_1600x900", [] { return &cube(); }}};
  for (const auto& [scene_name, scene] : scenes)
    for (int m = 0; m < ro::MODE_COUNT; ++m) {
      const ro::Mode mode = static_cast<ro::Mode>(m);
      const std::string prefix = join({scene_name, "/"}), mode_part = join({"/", ro::mode_name(mode)});
      const ro::LoadedScene* loaded = scene();
      benchmark::RegisterBenchmark(join({prefix, "cpu-t1", mode_part}).c_str(), bench_cpu, loaded, mode, 30.0f, 1)
          ->Unit(benchmark::kMillisecond)->UseRealTime();
      benchmark::RegisterBenchmark(join({prefix, "cpu", mode_part}).c_str(), bench_cpu, loaded, mode, 30.0f, 0)
          ->Unit(benchmark::kMillisecond)->UseRealTime();
      benchmark::RegisterBenchmark(join({prefix, "gpu/", ro::mode_name(mode)}).c_str(), bench_gpu, loaded, mode, 30.0f)
          ->Unit(benchmark::kMillisecond)->UseRealTime();
      benchmark::RegisterBenchmark(join({prefix, "vk-raster", mode_part}).c_str(), bench_vk_raster, loaded, mode, 30.0f)
          ->Unit(benchmark::kMillisecond)->UseRealTime();
    }
  for (const char* file : {"million.json", "huge_knot.json"})
    for (ro::Mode mode : {ro::Mode::wireframe, ro::Mode::depth, ro::Mode::texture_smooth}) {
      const std::string prefix = join({"stiff_", file, "/"});
      const ro::LoadedScene* loaded = &stiff(file);
      benchmark::RegisterBenchmark(join({prefix, "cpu/", ro::mode_name(mode)}).c_str(), bench_cpu, loaded, mode, 0.0f, 0)
          ->Unit(benchmark::kMillisecond)->UseRealTime();
      benchmark::RegisterBenchmark(join({prefix, "gpu/", ro::mode_name(mode)}).c_str(), bench_gpu, loaded, mode, 0.0f)
          ->Unit(benchmark::kMillisecond)->UseRealTime();
    }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
