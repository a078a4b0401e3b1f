// Leaving out (frame/frame_plan.h): ms per frame of every mode with the whole pipeline (--full)
// and with the frame plan, colour only (what `raster render --out` asks), side by side in one run,
// cpu and gpu, on the ogre, the cube and the multi-object scene at 1600x900 and 3840x2160, with
// the clear of the cpu's buffers as the floor; the cpu on one thread. docs/benchmarks.md has the
// table.
//   build/release/bench/bench_leave_out --benchmark_min_time=0.2 [--benchmark_filter=cpu]
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "gpu_renderer.h"
#include "renderer.h"
#include "scene.h"

namespace {

struct Size {
  int width, height;
};
constexpr Size SIZES[] = {{1600, 900}, {3840, 2160}};
const char* const SCENES[] = {"ogre", "cube", "multi"};

const ro::LoadedScene& scene(int which, int size) {
  static std::map<std::pair<int, int>, ro::LoadedScene> cache;
  auto it = cache.find({which, size});
  if (it != cache.end()) return it->second;
  ro::Scene s = which == 2 ? ro::load_scene_file(ro::multi_object_scene_path()) : ro::default_scene();
  s.width = SIZES[size].width, s.height = SIZES[size].height;
  if (which == 0) {
    s.objects[0].mesh = ro::shared_asset_dir() + "/meshes/ogre.obj";
    s.objects[0].texture = ro::shared_asset_dir() + "/textures/ogre.png";
  } else if (which == 1) {
    s.objects[0].mesh = ro::asset_dir() + "/meshes/cube.obj";
    s.objects[0].texture = ro::asset_dir() + "/textures/checker.tex";
  }
  return cache.emplace(std::pair{which, size}, ro::load_scene(s)).first->second;
}

ro::GpuRenderer& gpu() {
  static ro::GpuRenderer renderer;
  return renderer;
}

// range(0): scene, range(1): size, range(2): mode, range(3): 1 = whole pipeline.
void BM_Frame(benchmark::State& state, bool on_gpu) {
  const ro::LoadedScene& s = scene(int(state.range(0)), int(state.range(1)));
  const ro::Mode mode = ro::Mode(state.range(2));
  const bool full = state.range(3) != 0;
  // One cpu thread: the rows measure what leaving out buys, not the threads (bench_cpu has those).
  ro::FrameRequest request{full ? ro::FrameOutputs::all() : ro::FrameOutputs::colour_only(), full};
  request.threads = 1;
  ro::RenderResult r;
  std::map<std::string, double> stage_ms;  // gpu: device time per stage, summed
  for (auto _ : state) {
    if (on_gpu) gpu().render(s, mode, 30.0f, r, request);
    else ro::render_cpu(s, mode, 30.0f, r, request);
    benchmark::DoNotOptimize(r.framebuffer.colour.data());
    for (const auto& [stage, ms] : r.stats.stage_ms) stage_ms[stage] += ms;
  }
  for (const auto& [stage, ms] : stage_ms) state.counters[stage] = ms / double(state.iterations());
  const Size& size = SIZES[state.range(1)];
  state.SetLabel(std::string(SCENES[state.range(0)]) + " " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                 " " + std::string(ro::mode_name(mode)) + (full ? " full" : " plan"));
}

void BM_Clear(benchmark::State& state) {
  const Size& size = SIZES[state.range(0)];
  ro::Framebuffer fb(size.width, size.height);
  for (auto _ : state) {
    fb.clear(0xff000000u);
    benchmark::DoNotOptimize(fb.colour.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel("clear of the 4 buffers " + std::to_string(size.width) + "x" + std::to_string(size.height));
}

void register_all() {
  benchmark::RegisterBenchmark("clear", BM_Clear)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);
  for (bool on_gpu : {false, true})
    for (int size = 0; size < 2; ++size)
      for (int which = 0; which < 3; ++which)
        for (int mode = 0; mode < ro::MODE_COUNT; ++mode)
          for (int full : {1, 0})
            benchmark::RegisterBenchmark(on_gpu ? "gpu" : "cpu", BM_Frame, on_gpu)
                ->Args({which, size, mode, full})
                ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
