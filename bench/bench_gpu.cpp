// ms per frame of every mode on the ogre at 1600x900: the gpu backend (Vulkan compute, one
// device reused frame after frame) beside the cpu reference, in the same run. Wall-clock time
// (the device's work runs on other threads on lavapipe). The gpu rows also report the device
// time per stage from the timestamp queries (ms per frame, averaged).
//   build/release/bench/raster_bench_gpu [--benchmark_filter=gpu]
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#include "gpu_renderer.h"
#include "renderer.h"
#include "scene.h"

namespace {

std::string shared_asset_dir() {
  if (const char* env = std::getenv("RASTER_SHARED_ASSETS")) return env;
  return RASTER_SHARED_ASSET_DIR;
}

const ro::LoadedScene& ogre() {
  static const ro::LoadedScene scene = [] {
    ro::Scene s = ro::default_scene();  // 1600x900, the seed camera and light
    s.objects[0].mesh = shared_asset_dir() + "/meshes/ogre.obj";
    s.objects[0].texture = shared_asset_dir() + "/textures/ogre.png";
    return ro::load_scene(s);
  }();
  return scene;
}

ro::GpuRenderer& gpu() {
  static ro::GpuRenderer renderer{ro::GpuOptions{}};
  return renderer;
}

void bench_cpu(benchmark::State& state, ro::Mode mode) {
  for (auto _ : state) benchmark::DoNotOptimize(ro::render_cpu(ogre(), mode, 30.0f));
}

void bench_gpu(benchmark::State& state, ro::Mode mode) {
  std::map<std::string, double> stage_sum;
  gpu().render(ogre(), mode, 30.0f);  // warm-up: buffers sized, shaders compiled by the driver
  for (auto _ : state) {
    ro::RenderResult r = gpu().render(ogre(), mode, 30.0f);
    for (const auto& [stage, ms] : r.stats.stage_ms) stage_sum[stage] += ms;
    benchmark::DoNotOptimize(r);
  }
  for (const auto& [stage, ms] : stage_sum)
    state.counters[stage + "_ms"] = benchmark::Counter(ms / double(state.iterations()));
}

}  // namespace

int main(int argc, char** argv) {
  for (int m = 0; m < ro::MODE_COUNT; ++m) {
    const ro::Mode mode = static_cast<ro::Mode>(m);
    const std::string name(ro::mode_name(mode));
    benchmark::RegisterBenchmark(("ogre_1600x900/cpu/" + name).c_str(), bench_cpu, mode)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark(("ogre_1600x900/gpu/" + name).c_str(), bench_gpu, mode)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
