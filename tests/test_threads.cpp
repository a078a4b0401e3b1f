// The CPU reference on several threads (cpu/renderer.cpp, cpu/parallel.h): every buffer and count
// is the same bits for any thread count. 1, 2, 3 and 7 threads cut a 180-row frame into 6, 12, 18
// and 36 bands, so band edges fall on different rows of every case; 7 threads on 2 cores also
// interleave the bands in a different order each run. (Independent of the bands: the cpu-gpu
// strict compares and test_numeric_variants' generic fixed-point path.)
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <thread>

#include "frame_plan_scenes.h"
#include "parallel.h"
#include "renderer.h"
#include "test_support.h"

namespace ro {
namespace {

void expect_same(const RenderResult& a, const RenderResult& b, const std::string& what) {
  EXPECT_EQ(test::differing(a.framebuffer.colour, b.framebuffer.colour), 0u) << what << ": colour";
  EXPECT_EQ(test::differing(a.framebuffer.depth, b.framebuffer.depth), 0u) << what << ": depth bits";
  EXPECT_EQ(test::differing(a.framebuffer.id, b.framebuffer.id), 0u) << what << ": ids";
  EXPECT_EQ(test::differing(a.framebuffer.texel, b.framebuffer.texel), 0u) << what << ": texels";
  EXPECT_TRUE(a.stats.same_counts(b.stats)) << what << ": counts " << a.stats.counts() << " vs " << b.stats.counts();
}

// FNV-1a over every buffer: one number per frame for the stress test.
std::uint64_t frame_hash(const RenderResult& r) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](const auto& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    for (size_t i = 0; i < v.size() * sizeof(v[0]); ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  add(r.framebuffer.colour), add(r.framebuffer.depth), add(r.framebuffer.id), add(r.framebuffer.texel);
  return h;
}

TEST(Threads, EveryCaseEveryModeIsBitIdenticalOnOneTwoThreeAndSevenThreads) {
  size_t frames = 0, drawn = 0;
  for (const test::PlanCase& c : test::sweep_cases()) {
    const LoadedScene loaded = load_scene(c.scene);
    const bool heavy = loaded.objects[0].mesh->triangles.size() > 100000;
    for (int m = 0; m < MODE_COUNT; ++m) {
      const Mode mode = Mode(m);
      for (float angle : heavy ? std::vector<float>{0.0f} : test::sweep_angles({0.0f, 151.0f}))
        for (bool full : {false, true}) {
          if (heavy && full) continue;
          const std::string what = c.name + " " + std::string(mode_name(mode)) + " " + std::to_string(angle) + (full ? " full" : "");
          const RenderResult one = render_cpu(loaded, mode, angle, {FrameOutputs::all(), full, 1});
          for (int threads : test::SANITIZED ? std::vector<int>{7} : std::vector<int>{2, 3, 7}) {
            const RenderResult many = render_cpu(loaded, mode, angle, {FrameOutputs::all(), full, threads});
            expect_same(one, many, what + " on " + std::to_string(threads) + " threads");
          }
          ++frames;
          for (std::uint32_t id : one.framebuffer.id) drawn += id != ID_NONE;
        }
    }
  }
  EXPECT_GT(frames, test::SANITIZED ? 150u : 300u);
  EXPECT_GT(drawn, 1000000u) << "the sweep draws pixels";
}

// Buffers reused from a frame at another size and thread count must not leak into the next.
TEST(Threads, ReusedBuffersGiveTheSameFrame) {
  const LoadedScene knot = load_scene(test::one_object_scene(test::asset("meshes/torus_knot.obj"), "", 203, 111));
  const RenderResult fresh = render_cpu(knot, Mode::smooth, 40.0f, {FrameOutputs::all(), false, 1});
  RenderResult reused = render_cpu(knot, Mode::texture_smooth, 10.0f, {FrameOutputs::all(), false, 3});
  render_cpu(knot, Mode::smooth, 40.0f, reused, {FrameOutputs::all(), false, 5});
  expect_same(fresh, reused, "reused");
}

// The same frame 50 times on twice as many threads as cores, so the bands are handed out in a
// different order each time: one hash.
TEST(Threads, FiftyRendersOnAllThreadsGiveOneHash) {
  const int threads = 2 * resolve_threads(0);
  const LoadedScene ogre = load_scene(test::one_object_scene(test::shared_asset("meshes/ogre.obj"),
                                                             test::shared_asset("textures/ogre.png")));
  std::set<std::uint64_t> hashes;
  RenderResult r;
  for (int k = 0; k < 50; ++k) {
    render_cpu(ogre, Mode::texture_smooth, 33.0f, r, {FrameOutputs::all(), false, threads});
    hashes.insert(frame_hash(r));
  }
  EXPECT_EQ(hashes.size(), 1u);
  EXPECT_EQ(*hashes.begin(), frame_hash(render_cpu(ogre, Mode::texture_smooth, 33.0f, {FrameOutputs::all(), false, 1})));
}

TEST(Threads, ParallelForRunsEveryJobOnce) {
  for (int threads : {1, 2, 7}) {
    std::vector<int> runs(1000, 0);
    parallel_for(threads, int(runs.size()), [&](int k) { ++runs[size_t(k)]; });  // each job its own slot
    for (int n : runs) ASSERT_EQ(n, 1);
  }
  EXPECT_THROW(parallel_for(3, 10, [](int k) { if (k == 4) throw std::runtime_error("job 4"); }), std::runtime_error);
  EXPECT_EQ(resolve_threads(5), 5);
  EXPECT_GE(resolve_threads(0), 1);
}

}  // namespace
}  // namespace ro
