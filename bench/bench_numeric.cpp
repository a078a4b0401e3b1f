// The study's fixed-point variants on the cpu (docs/study.md): ms per frame of fixed4, fixed8
// (the contract), fixed12 and fixed16, one thread, every buffer asked for (as the study asks),
// on the default scene and the ogre at 1600x900, in three modes. They share one renderer and one
// frame plan, so their times should differ only where their arithmetic does. Run (interleaved
// repetitions, so a slow minute hits every variant alike):
//   build/release/bench/bench_numeric --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//     --benchmark_enable_random_interleaving=true   (one line)
// The table is in docs/study.md, "What the times compare".
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "variant_renderer.h"

namespace {

const ro::LoadedScene& scene(const std::string& name) {
  static std::map<std::string, ro::LoadedScene> scenes;
  auto it = scenes.find(name);
  if (it == scenes.end()) {
    ro::Scene s = ro::default_scene();
    if (name == "ogre") {
      const std::string dir = ro::shared_asset_dir();
      s = ro::Scene{};  // seed defaults
      ro::ObjectDesc o;
      o.mesh = dir + "/meshes/ogre.obj", o.texture = dir + "/textures/ogre.png";
      s.objects.push_back(o);
    }
    s.width = 1600, s.height = 900;
    it = scenes.emplace(name, ro::load_scene(s)).first;
  }
  return it->second;
}

// range(0): subpixel bits; range(1): mode.
void bench_fixed(benchmark::State& state, const std::string& name) {
  const ro::NumericVariant v = *ro::parse_numeric("fixed" + std::to_string(state.range(0)));
  const ro::Mode mode = static_cast<ro::Mode>(state.range(1));
  const ro::LoadedScene& s = scene(name);
  ro::RenderResult r;
  const ro::FrameRequest request{ro::FrameOutputs::all(), false, 1};
  for (auto _ : state) {
    ro::render_cpu_numeric(s, mode, 0.0f, v, r, request);
    benchmark::DoNotOptimize(r.framebuffer.colour.data());
  }
  state.SetLabel(v.name + " " + std::string(ro::mode_name(mode)));
}

void apply(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{4, 8, 12, 16}, {int(ro::Mode::depth), int(ro::Mode::faceted), int(ro::Mode::texture_smooth)}})
      ->Unit(benchmark::kMillisecond);
}
BENCHMARK_CAPTURE(bench_fixed, default_1600x900, std::string("default"))->Apply(apply);
BENCHMARK_CAPTURE(bench_fixed, ogre_1600x900, std::string("ogre"))->Apply(apply);

}  // namespace

BENCHMARK_MAIN();
