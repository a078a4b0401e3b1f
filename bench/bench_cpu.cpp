// CPU reference: ms per frame for each mode on the ogre at 1600x900, one thread, with the clear
// of the buffers measured in the same run as the floor. Run (median of 10 repetitions):
//   build/release/bench/bench_cpu --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>

#include "renderer.h"

namespace {

const ro::LoadedScene& ogre_scene() {
  static const ro::LoadedScene scene = [] {
    const std::string dir = ro::shared_asset_dir();
    ro::Scene s;  // seed defaults: 1600x900
    ro::ObjectDesc o;
    o.mesh = dir + "/meshes/ogre.obj";
    o.texture = dir + "/textures/ogre.png";
    s.objects.push_back(o);
    return ro::load_scene(s);
  }();
  return scene;
}

void BM_Clear(benchmark::State& state) {
  ro::Framebuffer fb(1600, 900);
  for (auto _ : state) {
    fb.clear(0xff000000u);
    benchmark::DoNotOptimize(fb.colour.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Clear)->Unit(benchmark::kMillisecond)->Name("clear/1600x900");

void BM_Mode(benchmark::State& state) {
  const ro::Mode mode = static_cast<ro::Mode>(state.range(0));
  const ro::LoadedScene& scene = ogre_scene();
  ro::RenderResult r;
  for (auto _ : state) {
    ro::render_cpu(scene, mode, 0.0f, r);  // buffers reused: each frame pays one clear, as above
    benchmark::DoNotOptimize(r.framebuffer.colour.data());
  }
  state.SetLabel(std::string(ro::mode_name(mode)));
}
BENCHMARK(BM_Mode)->DenseRange(0, ro::MODE_COUNT - 1)->Unit(benchmark::kMillisecond)->Name("ogre_1600x900/mode");

}  // namespace

BENCHMARK_MAIN();
