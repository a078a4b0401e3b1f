// CPU reference: ms per frame for each mode, on one thread and on every core, on the ogre at
// 1600x900 and 3840x2160 and on a generated million-triangle grid at 1600x900; the clear of the
// buffers at both sizes measured in the same run as the floor, and the cost of starting and
// joining the threads once (a frame starts them three times). Run (median of 3 repetitions):
//   build/release/bench/bench_cpu --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// `--threads N` makes the "all" rows N threads. The table with the ratios is in docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "parallel.h"
#include "renderer.h"

namespace {

int all_threads = 0;  // --threads N; 0: every core

const ro::LoadedScene& scene(const std::string& mesh, int width, int height) {
  static std::map<std::string, ro::LoadedScene> scenes;
  const std::string key = mesh + "@" + std::to_string(width) + "x" + std::to_string(height);
  auto it = scenes.find(key);
  if (it == scenes.end()) {
    const std::string dir = ro::shared_asset_dir();
    ro::Scene s;  // seed defaults
    s.width = width, s.height = height;
    ro::ObjectDesc o;
    o.mesh = mesh == "ogre" ? dir + "/meshes/ogre.obj" : mesh;
    o.texture = dir + "/textures/ogre.png";
    s.objects.push_back(o);
    it = scenes.emplace(key, ro::load_scene(s)).first;
  }
  return it->second;
}

void BM_Clear(benchmark::State& state) {
  ro::Framebuffer fb(int(state.range(0)), int(state.range(1)));
  for (auto _ : state) {
    fb.clear(0xff000000u);
    benchmark::DoNotOptimize(fb.colour.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Clear)->Args({1600, 900})->Args({3840, 2160})->Unit(benchmark::kMillisecond)->Name("clear");

// Starting and joining every core's thread for empty jobs: what one phase of a frame pays.
void BM_Spawn(benchmark::State& state) {
  const int threads = ro::resolve_threads(all_threads);
  for (auto _ : state) ro::parallel_for(threads, threads, [](int k) { benchmark::DoNotOptimize(k); });
  state.SetLabel(std::to_string(threads) + " threads");
}
BENCHMARK(BM_Spawn)->Unit(benchmark::kMicrosecond)->Name("spawn_join");

// range(0): mode; range(1): threads, 0 for every core.
void bench_mode(benchmark::State& state, const std::string& mesh, int width, int height) {
  const ro::Mode mode = static_cast<ro::Mode>(state.range(0));
  const int threads = state.range(1) == 1 ? 1 : ro::resolve_threads(all_threads);
  const ro::LoadedScene& s = scene(mesh, width, height);
  ro::RenderResult r;
  // Colour only, as `raster view` and `raster render` without --depth-out/--id-out ask.
  const ro::FrameRequest request{ro::FrameOutputs::colour_only(), false, threads};
  for (auto _ : state) {
    ro::render_cpu(s, mode, 0.0f, r, request);  // buffers reused: each frame pays one clear
    benchmark::DoNotOptimize(r.framebuffer.colour.data());
  }
  state.SetLabel(std::string(ro::mode_name(mode)) + " t" + std::to_string(threads));
}

void apply(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({benchmark::CreateDenseRange(0, ro::MODE_COUNT - 1, 1), {1, 0}})->Unit(benchmark::kMillisecond);
}
BENCHMARK_CAPTURE(bench_mode, ogre_1600x900, std::string("ogre"), 1600, 900)->Apply(apply);
BENCHMARK_CAPTURE(bench_mode, ogre_3840x2160, std::string("ogre"), 3840, 2160)->Apply(apply);
BENCHMARK_CAPTURE(bench_mode, grid_1M_1600x900, std::string("procedural:grid:1000x500"), 1600, 900)->Apply(apply);

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest;  // Google Benchmark's own flags, without ours
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--threads=", 10) == 0) all_threads = std::atoi(argv[i] + 10);
    else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) all_threads = std::atoi(argv[++i]);
    else rest.push_back(argv[i]);
  }
  int n = int(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
