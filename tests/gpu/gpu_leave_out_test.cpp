// The gpu backend's frame plan (frame/frame_plan.h, plus its 32-bit edge arithmetic for frames of
// small triangles): with and without leaving out, every buffer and count equal to the cpu's
// whole pipeline, on every bundled scene, the cube, the stiff set and the shared meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <set>

#include "../frame_plan_scenes.h"
#include "gpu_test_util.h"
#include "variant_renderer.h"

namespace ro {
namespace {

bool has(const RenderStats& s, const std::string& item) {
  for (const LeftOut& l : s.left_out)
    if (l.item == item) return true;
  return false;
}

// The frame's stats list each of the gpu's items exactly where the choice the stages read is set
// (frame/left_out.h), after the plan's.
void expect_choices_listed(const GpuRenderer& gpu, const RenderStats& s, const std::string& what) {
  const gpu::GpuFrameChoices& c = gpu.last_frame_choices();
  std::set<Omission> listed;
  bool plan_part = true;
  for (const LeftOut& l : s.left_out) {
    const bool gpu_item = gpu::choice_field(c, l.what) != nullptr;
    EXPECT_TRUE(gpu_item || plan_part) << what << ": " << l.item << " after the gpu's items";
    plan_part = plan_part && !gpu_item;
    EXPECT_EQ(l.item, omission(l.what).item) << what;
    listed.insert(l.what);
  }
  for (std::size_t k = 0; k < OMISSION_COUNT; ++k) {
    if (const bool* field = gpu::choice_field(c, Omission(k))) {
      EXPECT_EQ(*field, listed.count(Omission(k)) == 1) << what << ": " << omissions()[k].item;
    }
  }
}

// Every buffer and count of a planned gpu frame equal to the cpu's whole frame, and the colour
// of the colour-only one.
void expect_same_frames(const RenderResult& cpu, const RenderResult& planned, const RenderResult& colour_only,
                        const std::string& what) {
  const Framebuffer &a = cpu.framebuffer, &b = planned.framebuffer;
  EXPECT_EQ(test::differing(a.colour, b.colour), 0u) << what << ": colour";
  EXPECT_EQ(test::differing(a.depth, b.depth), 0u) << what << ": depth";
  EXPECT_EQ(test::differing(a.id, b.id), 0u) << what << ": ids";
  EXPECT_EQ(test::differing(a.texel, b.texel), 0u) << what << ": texels";
  EXPECT_TRUE(cpu.stats.same_counts(planned.stats)) << what;
  EXPECT_EQ(test::differing(a.colour, colour_only.framebuffer.colour), 0u) << what << ": colour only";
}

TEST(GpuLeaveOut, EveryCaseEveryModeEqualsTheCpusWholePipeline) {
  GpuRenderer& gpu = test::gpu_renderer();
  size_t small_edge_frames = 0, depth_tests_left_out = 0, wire_resolves_left_out = 0,
         several_colour_wireframes = 0, resolves_left_out = 0, wide_resolves = 0, narrow_tiled_resolves = 0,
         split_frames = 0, white_split_frames = 0, quad_frames = 0, small_quad_frames = 0,
         light_frame_frames = 0;
  for (const test::PlanCase& c : test::sweep_cases()) {
    // Under the sanitizers the bundled scenes only, which reach every choice (the counts below):
    // compare.leave_out_gpu_stiff checks the gpu's plan on the stiff cases there too.
    if (test::SANITIZED && c.name.rfind("stiff/", 0) == 0) continue;
    if (c.scene.width > 8192 || c.scene.height > 8192) continue;  // fb-16384x16: the stiff compare covers it
    const LoadedScene loaded = load_scene(c.scene);
    for (int m = 0; m < MODE_COUNT; ++m) {
      const Mode mode = Mode(m);
      // The stiff cases at one angle (the stiff compares draw them at 0 in depth).
      const bool stiff = c.name.rfind("stiff/", 0) == 0;
      for (float angle : stiff ? std::vector<float>{37.0f} : test::sweep_angles({0.0f, 37.0f})) {
        const std::string what = c.name + " " + std::string(mode_name(mode)) + " " + std::to_string(angle);
        const RenderResult cpu = render_cpu(loaded, mode, angle, {FrameOutputs::all(), true});
        const RenderResult planned = gpu.render(loaded, mode, angle, {FrameOutputs::all(), false});
        expect_choices_listed(gpu, planned.stats, what);
        const RenderResult colour_only = gpu.render(loaded, mode, angle, {FrameOutputs::colour_only(), false});
        expect_choices_listed(gpu, colour_only.stats, what + " (colour only)");
        expect_same_frames(cpu, planned, colour_only, what);
        EXPECT_FALSE(colour_only.framebuffer.has_depth()) << what;
        // No ids asked for: the outlines are drawn object by object, storing colour, no resolve;
        // scenes whose objects outline in several colours (the multi-object scene) check the order.
        const bool wire_direct = has(colour_only.stats, "wireframe resolve");
        EXPECT_EQ(wire_direct, mode == Mode::wireframe) << what;
        const bool one_colour = std::all_of(loaded.objects.begin(), loaded.objects.end(), [&](const LoadedObject& o) {
          return pack_rgb(o.desc.diffuse) == pack_rgb(loaded.objects[0].desc.diffuse);
        });
        several_colour_wireframes += mode == Mode::wireframe && !one_colour;
        EXPECT_FALSE(has(planned.stats, "wireframe resolve")) << what << ": ids were asked for";
        wire_resolves_left_out += wire_direct;
        // One fragment a pixel (no depth test), colour only: the raster shades and stores the
        // colours, in every filled mode, and in no other frame.
        const bool raster_shades = has(colour_only.stats, "resolve");
        EXPECT_EQ(raster_shades, mode != Mode::wireframe && has(colour_only.stats, "depth test")) << what;
        resolves_left_out += raster_shades;
        EXPECT_FALSE(has(planned.stats, "resolve")) << what << ": ids were asked for";
        small_edge_frames += has(planned.stats, "64-bit edge functions");
        // Lean setup records wherever a planned filled frame interpolates.
        EXPECT_EQ(has(planned.stats, "vertex positions and indices in the setup record"),
                  mode != Mode::wireframe && !has(planned.stats, "barycentrics")) << what;
        // Every planned filled frame walks only each row's covered run.
        EXPECT_EQ(has(planned.stats, "pixels of a row outside its covered run"), mode != Mode::wireframe) << what;
        // The tiled resolve, four pixels an invocation where the width allows, else one.
        const bool tiled = has(planned.stats, "resolve of untouched tiles");
        const bool wide = has(planned.stats, "one resolve invocation a pixel");
        EXPECT_EQ(wide, tiled && c.scene.width % 4 == 0) << what;
        wide_resolves += wide;
        narrow_tiled_resolves += tiled && !wide;
        depth_tests_left_out += has(planned.stats, "depth test") && mode != Mode::wireframe;
        // Split tiles only where colour alone is returned, the frame is depth-tested and has
        // several objects, and some object covers each pixel once.
        const bool split = has(colour_only.stats, "depth test and resolve of tiles one object covers once");
        EXPECT_FALSE(has(planned.stats, "depth test and resolve of tiles one object covers once")) << what << ": ids were asked for";
        const FramePlan plan = plan_frame(loaded, mode, angle, FrameOutputs::colour_only(), false);
        const bool some_single = std::find(plan.covers_once.begin(), plan.covers_once.end(), true) != plan.covers_once.end();
        EXPECT_EQ(split, mode != Mode::wireframe && plan.depth_test && loaded.objects.size() > 1 && some_single) << what;
        split_frames += split;
        // Its keyed raster over the front and the copies (the sweep's buffers have room for them).
        EXPECT_EQ(has(colour_only.stats, "keyed raster over the single-cover objects' items"), split) << what;
        // Quad stores wherever the raster shades, rows are whole groups of four and no near/far
        // test drops a fragment; both edge widths.
        const bool quads = has(colour_only.stats, "one colour store a pixel where the raster shades");
        EXPECT_EQ(quads, (raster_shades || split) && c.scene.width % 4 == 0 && has(colour_only.stats, "near/far test")) << what;
        quad_frames += quads;
        small_quad_frames += quads && has(colour_only.stats, "64-bit edge functions");
        white_split_frames += has(colour_only.stats, "texture sampling in the single-cover tiles");
        // The faceted modes light each face from corners the vertex stage put in the lighting frame.
        const bool light_frame = has(planned.stats, "face lighting from the model positions");
        EXPECT_EQ(light_frame, mode == Mode::faceted || mode == Mode::texture_faceted) << what;
        light_frame_frames += light_frame;
      }
    }
  }
  // Each plan item ran and was checked: counts over every case and both angles in the release
  // build; under the sanitizers, on the bundled scenes, at least once each.
  auto at_least = [](std::size_t n) { return test::SANITIZED ? std::size_t(1) : n; };
  EXPECT_GT(small_edge_frames, at_least(100));     // the 32-bit path ran, and was checked
  EXPECT_GE(depth_tests_left_out, at_least(14));   // the cube, every filled mode, both angles
  EXPECT_GE(wire_resolves_left_out, at_least(20));  // the direct wireframe ran, and was checked
  EXPECT_GE(several_colour_wireframes, at_least(2));  // including outlines of several colours, in order
  EXPECT_GE(resolves_left_out, at_least(14));      // the cube, every filled mode, both angles
  EXPECT_GE(wide_resolves, at_least(14));          // the default scene, every filled mode, both angles
  EXPECT_GE(narrow_tiled_resolves, at_least(14));  // the default scene at 322x181 likewise
  EXPECT_GE(split_frames, at_least(28));           // the multi-object scene and the two cubes, every filled mode, both angles
  EXPECT_GE(white_split_frames, at_least(8));      // the multi-object scene's four texture modes (its cube has no texture)
  EXPECT_GE(quad_frames, at_least(42));            // the cube, the multi-object scene and the two cubes, every filled mode, both angles
  EXPECT_GE(small_quad_frames, at_least(14));      // the two small cubes likewise
  EXPECT_GE(light_frame_frames, at_least(70));     // every case's two faceted modes, both angles (74)
}

// The study's fixed-point variants take the same planned pipelines on their own grid (the
// shaders specialised to their bits, the plan made on their snapped positions and guard band,
// 32-bit edges where the bound for their bits allows): every buffer equal to the cpu's variant.
TEST(GpuLeaveOut, FixedVariantsPlannedEqualTheCpuOnTheirGrid) {
  GpuRenderer& gpu = test::gpu_renderer();
  struct Contract {  // the shared renderer goes back to the contract's grid, whatever fails
    GpuRenderer& gpu;
    ~Contract() { gpu.set_numeric(SUBPIXEL_BITS, GUARD_BAND_PIXELS); }
  } contract{gpu};
  // Scenes that reach each plan item (one object or several, split tiles, clipping, fans), at
  // the bits of each edge width: fixed4 (32-bit edges where triangles are small) and fixed16
  // (64-bit, the smallest guard band); fixed12 takes fixed16's paths (EdgeCases checks it, the
  // study runs it on every case). Each variant's pipelines are compiled for it: under the
  // sanitizers, fixed4 on two scenes.
  struct Run {
    const char* variant;
    std::vector<std::string> scenes;
  };
  const std::vector<Run> runs =
      test::SANITIZED ? std::vector<Run>{{"fixed4", {"two small cubes", "stiff/huge_knot"}}}
                      : std::vector<Run>{{"fixed4", {"default 322x181", "two small cubes", "stiff/huge_knot", "stiff/fan"}},
                                         {"fixed16", {"two small cubes"}}};
  const std::vector<test::PlanCase> all = test::plan_cases(false);
  for (const Run& run : runs) {
    const char* name = run.variant;
    const NumericVariant v = *parse_numeric(name);
    gpu.set_numeric(v.subpixel_bits, v.guard_band_pixels());
    std::vector<test::PlanCase> cases;
    for (const test::PlanCase& c : all)
      if (std::find(run.scenes.begin(), run.scenes.end(), c.name) != run.scenes.end()) cases.push_back(c);
    ASSERT_EQ(cases.size(), run.scenes.size());
    std::size_t planned_frames = 0, small_edge_frames = 0;
    for (const test::PlanCase& c : cases) {
      const LoadedScene loaded = load_scene(c.scene);
      for (int m = 0; m < MODE_COUNT; ++m) {
        const Mode mode = Mode(m);
        const std::string what = std::string(name) + " " + c.name + " " + std::string(mode_name(mode));
        const RenderResult cpu = render_cpu_numeric(loaded, mode, 37.0f, v);
        const RenderResult planned = gpu.render(loaded, mode, 37.0f, {FrameOutputs::all(), false});
        const RenderResult colour_only = gpu.render(loaded, mode, 37.0f, {FrameOutputs::colour_only(), false});
        expect_same_frames(cpu, planned, colour_only, what);
        planned_frames += !planned.stats.left_out.empty();
        small_edge_frames += has(colour_only.stats, "64-bit edge functions");
      }
    }
    EXPECT_EQ(planned_frames, cases.size() * MODE_COUNT) << name;  // every frame took the plan
    // 32-bit edges where the bound for N bits allows: triangles up to 2047 pixels at 4 bits,
    // 127/65536 pixel at 16 (none of these frames).
    if (v.subpixel_bits == 4) EXPECT_GT(small_edge_frames, 0u) << name;
    else EXPECT_EQ(small_edge_frames, 0u) << name;
  }
}

// On lavapipe the device works in host memory, and planned frames write the colour into the
// caller's framebuffer in place. Frame after frame into one result (as the viewer and the
// benchmarks render), across sizes, with a --full frame (which copies, from the renderer's own
// buffer) between planned ones: each equal to the cpu's.
TEST(GpuLeaveOut, ColourWrittenInPlaceFrameAfterFrame) {
  GpuRenderer& gpu = test::gpu_renderer();
  if (gpu.device_name().find("llvmpipe") != std::string::npos) {
    EXPECT_TRUE(gpu.writes_colour_in_place());
  }
  Scene scene = load_scene_file(multi_object_scene_path());
  RenderResult r;
  size_t in_place = 0;
  struct Frame { int width, height; Mode mode; bool full; };
  for (const Frame& f : {Frame{160, 90, Mode::texture_smooth, false}, Frame{160, 90, Mode::depth, false},
                         Frame{160, 90, Mode::faceted, true}, Frame{322, 181, Mode::texture, false},
                         Frame{322, 181, Mode::wireframe, false}, Frame{160, 90, Mode::smooth, true},
                         Frame{160, 90, Mode::multi_object, false}}) {
    scene.width = f.width, scene.height = f.height;
    const LoadedScene loaded = load_scene(scene);
    const std::string what = std::string(mode_name(f.mode)) + " " + std::to_string(f.width) + (f.full ? " --full" : "");
    gpu.render(loaded, f.mode, 25.0f, r, {FrameOutputs::colour_only(), f.full});
    const RenderResult cpu = render_cpu(loaded, f.mode, 25.0f, {FrameOutputs::all(), true});
    EXPECT_EQ(test::differing(cpu.framebuffer.colour, r.framebuffer.colour), 0u) << what;
    const bool imported = has(r.stats, "colour read-back copy");
    EXPECT_EQ(imported, gpu.writes_colour_in_place() && !f.full) << what;
    in_place += imported;
  }
  EXPECT_EQ(in_place, gpu.writes_colour_in_place() ? 5u : 0u);
}

TEST(GpuLeaveOut, FullLeavesNothingOut) {
  const LoadedScene loaded = load_scene(test::one_object_scene(test::asset("meshes/cube.obj")));
  const RenderResult r = test::gpu_renderer().render(loaded, Mode::faceted, 30.0f, {FrameOutputs::all(), true});
  EXPECT_TRUE(r.stats.left_out.empty());
}

}  // namespace
}  // namespace ro
