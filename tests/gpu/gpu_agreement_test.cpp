// CPU vs GPU on the bundled and shared scenes, in every mode, at several angles and sizes.
#include <gtest/gtest.h>

#include <functional>
#include <span>

#include "../test_support.h"
#include "gpu_test_util.h"
#include "scene.h"

namespace ro::test {
namespace {

struct SceneCase {
  const char* name;
  std::function<Scene()> make;
};

Scene with_mesh(const std::string& mesh, const std::string& texture = "") {
  Scene s = default_scene();
  s.objects[0].mesh = mesh;
  s.objects[0].texture = texture;  // "" = the mesh's .mtl texture, else none
  return s;
}

const SceneCase SCENES[] = {
    // 8192 triangles, half of them back-facing: the cull counters and many shared edges.
    {"default", [] { return default_scene(); }},
    // 12 triangles whose faces cover most of the frame: many tiles per triangle (binning).
    {"cube", [] { return with_mesh(asset_dir() + "/meshes/cube.obj", asset_dir() + "/textures/checker.tex"); }},
    // Two objects with their own transforms and draw order: global indices across objects,
    // depth ties between objects, per-object texture and colour (and a non-textured object).
    {"multi_object", [] { return load_scene_file(multi_object_scene_path()); }},
    // 40k tiny triangles, a few pixels each, with a PNG texture.
    {"ogre", [] { return with_mesh(shared_asset_dir() + "/meshes/ogre.obj", shared_asset_dir() + "/textures/ogre.png"); }},
    // UVs slightly outside [0,1] (clamp to edge), texture from the .mtl.
    {"spot", [] { return with_mesh(shared_asset_dir() + "/meshes/spot.obj"); }},
    {"blub", [] { return with_mesh(shared_asset_dir() + "/meshes/blub.obj", shared_asset_dir() + "/textures/blub.png"); }},
    // Thin, long triangles (table legs and decorations).
    {"table", [] { return with_mesh(shared_asset_dir() + "/meshes/table_long_decorated_C.obj"); }},
};

class Agreement : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(Agreement, IdsDepthCountsAndColourMatch) {
  const SceneCase& c = SCENES[std::get<0>(GetParam())];
  const Mode mode = static_cast<Mode>(std::get<1>(GetParam()));
  Scene scene = c.make();
  // 333x217: odd sizes (no tile or SIMD multiple, aspect not a nice ratio); 160x90: small and
  // fast; several angles so edges fall at different subpixel positions.
  const struct { int w, h; float angle; } VIEWS[] = {{333, 217, 0.0f}, {160, 90, 37.5f}, {160, 90, 211.0f}};
  // Under the sanitizers the last view only (test_support.h, SANITIZED).
  for (const auto& v : std::span(VIEWS).subspan(test::SANITIZED ? std::size(VIEWS) - 1 : 0)) {
    scene.width = v.w, scene.height = v.h;
    const LoadedScene loaded = load_scene(scene);
    expect_agreement(loaded, mode, v.angle);
  }
}

std::string case_name(const ::testing::TestParamInfo<std::tuple<int, int>>& info) {
  std::string mode(mode_name(static_cast<Mode>(std::get<1>(info.param))));
  for (char& ch : mode)
    if (ch == '-') ch = '_';
  return std::string(SCENES[std::get<0>(info.param)].name) + "_" + mode;
}

INSTANTIATE_TEST_SUITE_P(AllScenesAllModes, Agreement,
                         ::testing::Combine(::testing::Range(0, int(std::size(SCENES))), ::testing::Range(0, MODE_COUNT)),
                         case_name);

// The full seed size, where the cube's faces cover hundreds of thousands of pixels each and
// need thousands of work items: the big-triangle path at scale, in the modes that use it most.
TEST(AgreementFullSize, CubeAndOgreAt1600x900) {
  for (const char* mesh : {"cube", "ogre"}) {
    Scene scene = std::string(mesh) == "cube"
                      ? with_mesh(asset_dir() + "/meshes/cube.obj", asset_dir() + "/textures/checker.tex")
                      : with_mesh(shared_asset_dir() + "/meshes/ogre.obj", shared_asset_dir() + "/textures/ogre.png");
    const LoadedScene loaded = load_scene(scene);
    for (Mode mode : {Mode::wireframe, Mode::depth, Mode::texture_smooth}) expect_agreement(loaded, mode, 30.0f);
  }
}

// A one-item work buffer overflows on the first try: the host must read the counter, grow the
// buffer and re-run binning, and still give exactly the CPU's image (nothing dropped).
TEST(WorkBufferOverflow, GrowsAndRetries) {
  GpuOptions options;
  options.validation = true;
  options.initial_work_items = 1;
  GpuRenderer renderer(options);
  Scene scene = with_mesh(asset_dir() + "/meshes/cube.obj", asset_dir() + "/textures/checker.tex");
  scene.width = 333, scene.height = 217;
  const LoadedScene loaded = load_scene(scene);
  const RenderResult gpu = renderer.render(loaded, Mode::texture_smooth, 30.0f);
  EXPECT_GE(renderer.last_work_regrows(), 1u);
  EXPECT_GT(renderer.work_capacity(), 1u);
  const ro::test::Agreement a = compare(render_cpu(loaded, Mode::texture_smooth, 30.0f), gpu);
  EXPECT_TRUE(a.counts_equal);
  EXPECT_EQ(a.id_differ, 0u) << a.where;
  EXPECT_EQ(a.depth_differ, 0u) << a.where;
  EXPECT_EQ(a.colour_differ, 0u) << a.where;
  // The next frame fits the grown buffer at once.
  renderer.render(loaded, Mode::texture_smooth, 30.0f);
  EXPECT_EQ(renderer.last_work_regrows(), 0u);
}

// The same with split tiles, whose single-cover objects' items fill the buffer from its end: from
// one item, the two ends first overlap (the frame runs again) and then meet exactly.
TEST(WorkBufferOverflow, SplitTilesBothEndsGrowAndRetry) {
  GpuOptions options;
  options.validation = true;
  options.initial_work_items = 1;
  GpuRenderer renderer(options);
  Scene scene = load_scene_file(multi_object_scene_path());
  scene.width = 320, scene.height = 180;
  const LoadedScene loaded = load_scene(scene);
  for (Mode mode : {Mode::depth, Mode::texture_smooth}) {
    const RenderResult gpu = renderer.render(loaded, mode, 30.0f, {FrameOutputs::colour_only(), false});
    EXPECT_TRUE(has_left_out(gpu.stats, "depth test and resolve of tiles one object covers once")) << mode_name(mode);
    if (mode == Mode::depth) {
      EXPECT_GE(renderer.last_work_regrows(), 1u);
    }
    // The buffer grew with room for the keyed raster's copies between the two ends.
    EXPECT_TRUE(has_left_out(gpu.stats, "keyed raster over the single-cover objects' items")) << mode_name(mode);
    const RenderResult cpu = render_cpu(loaded, mode, 30.0f, {FrameOutputs::all(), true});
    EXPECT_EQ(differing(cpu.framebuffer.colour, gpu.framebuffer.colour), 0u) << mode_name(mode);
  }
}

// Where the device's range leaves no room for the keyed copies, split tiles' keyed raster runs
// over both ends instead, and the frame is the same. The cap is one item under what the frame
// with copies grew to (from one item, the growth is exactly what the counters asked for).
TEST(WorkBufferOverflow, SplitTilesWithoutRoomForCopiesRunOverBothEnds) {
  Scene scene = load_scene_file(multi_object_scene_path());
  scene.width = 320, scene.height = 180;
  const LoadedScene loaded = load_scene(scene);
  GpuOptions options;
  options.validation = true;
  options.initial_work_items = 1;
  std::uint64_t with_copies = 0;
  {
    GpuRenderer renderer(options);
    const RenderResult gpu = renderer.render(loaded, Mode::depth, 30.0f, {FrameOutputs::colour_only(), false});
    ASSERT_TRUE(has_left_out(gpu.stats, "keyed raster over the single-cover objects' items"));
    with_copies = renderer.work_capacity();
  }
  options.max_work_items = with_copies - 1;
  GpuRenderer renderer(options);
  for (Mode mode : {Mode::depth, Mode::texture_smooth}) {
    const RenderResult gpu = renderer.render(loaded, mode, 30.0f, {FrameOutputs::colour_only(), false});
    EXPECT_TRUE(has_left_out(gpu.stats, "depth test and resolve of tiles one object covers once")) << mode_name(mode);
    EXPECT_FALSE(has_left_out(gpu.stats, "keyed raster over the single-cover objects' items")) << mode_name(mode);
    EXPECT_LT(renderer.work_capacity(), with_copies);
    const RenderResult cpu = render_cpu(loaded, mode, 30.0f, {FrameOutputs::all(), true});
    EXPECT_EQ(differing(cpu.framebuffer.colour, gpu.framebuffer.colour), 0u) << mode_name(mode);
  }
}

// Stage timestamps are reported for the stats JSON: five stages in the whole pipeline, four where
// the plan bins in setup (no binning pass, so no binning time).
TEST(GpuStats, StageTimesPresent) {
  Scene scene = default_scene();
  scene.width = 160, scene.height = 90;
  const LoadedScene loaded = load_scene(scene);
  FrameRequest full;
  full.full = true;
  const RenderResult whole = gpu_renderer().render(loaded, Mode::smooth, 0.0f, full);
  const RenderResult planned = gpu_renderer().render(loaded, Mode::smooth, 0.0f);
  ASSERT_EQ(whole.stats.stage_ms.size(), 5u);
  ASSERT_EQ(planned.stats.stage_ms.size(), 4u);
  for (const RenderResult* r : {&whole, &planned})
    for (const auto& [stage, ms] : r->stats.stage_ms) EXPECT_GE(ms, 0.0) << stage;
  EXPECT_EQ(whole.stats.stage_ms[2].first, "binning");
  for (const auto& [stage, ms] : planned.stats.stage_ms) EXPECT_NE(stage, "binning");
}

}  // namespace
}  // namespace ro::test
