// The frame plan (frame/frame_plan.h): what it leaves out, and that leaving out never changes a
// bit. Every bundled scene, the cube, every stiff case and the shared meshes render in every
// mode with and without the plan, and every buffer, count and colour must be equal.
#include <gtest/gtest.h>

#include <cstring>

#include "frame_plan.h"
#include "frame_plan_scenes.h"
#include "mesh_shape.h"
#include "renderer.h"
#include "single_cover.h"
#include "test_support.h"
#include "transforms.h"

namespace ro {
namespace {

bool left_out(const FramePlan& p, const std::string& item) {
  for (const LeftOut& l : p.left_out)
    if (l.item == item) return true;
  return false;
}

void expect_same_frame(const RenderResult& full, const RenderResult& planned, bool all_buffers, const std::string& what) {
  const Framebuffer &a = full.framebuffer, &b = planned.framebuffer;
  EXPECT_EQ(test::differing(a.colour, b.colour), 0u) << what << ": colour";
  if (all_buffers) {
    EXPECT_EQ(test::differing(a.depth, b.depth), 0u) << what << ": depth bits";
    EXPECT_EQ(test::differing(a.id, b.id), 0u) << what << ": ids";
    EXPECT_EQ(test::differing(a.texel, b.texel), 0u) << what << ": texels";
  }
  EXPECT_TRUE(full.stats.same_counts(planned.stats)) << what << ": counts " << full.stats.counts() << " vs "
                                                     << planned.stats.counts();
}

TEST(FramePlan, EveryCaseEveryModeIsBitIdenticalWithAndWithoutLeavingOut) {
  size_t frames = 0, depth_tests_left_out = 0, near_far_left_out = 0;
  for (const test::PlanCase& c : test::sweep_cases()) {
    const LoadedScene loaded = load_scene(c.scene);
    const bool heavy = loaded.objects[0].mesh->triangles.size() > 100000;
    for (int m = 0; m < MODE_COUNT; ++m) {
      const Mode mode = Mode(m);
      for (float angle : heavy ? std::vector<float>{0.0f} : test::sweep_angles({0.0f, 37.0f, 151.0f})) {
        const std::string what = c.name + " " + std::string(mode_name(mode)) + " " + std::to_string(angle);
        const RenderResult full = render_cpu(loaded, mode, angle, {FrameOutputs::all(), true});
        EXPECT_TRUE(full.stats.left_out.empty()) << what;
        const RenderResult planned = render_cpu(loaded, mode, angle, {FrameOutputs::all(), false});
        expect_same_frame(full, planned, true, what);
        const RenderResult colour_only = render_cpu(loaded, mode, angle, {FrameOutputs::colour_only(), false});
        expect_same_frame(full, colour_only, false, what + " (colour only)");
        EXPECT_FALSE(colour_only.framebuffer.has_ids()) << what;
        EXPECT_FALSE(colour_only.framebuffer.has_depth()) << what << ": the depth test runs in band buffers";
        const FramePlan plan = plan_frame(loaded, mode, angle, FrameOutputs::all(), false);
        depth_tests_left_out += mode != Mode::wireframe && !plan.depth_test;
        near_far_left_out += mode != Mode::wireframe && !plan.near_far_test;
        ++frames;
      }
    }
  }
  // The sweep must exercise what it checks: the cube leaves its depth test out, most scenes their
  // near/far test.
  EXPECT_GE(depth_tests_left_out, 7u * test::sweep_angles({0.0f, 37.0f, 151.0f}).size());
  EXPECT_GT(near_far_left_out, frames / 2);
}

// The cube turned about many axes: wherever the plan leaves the depth test out, every buffer is
// still the full pipeline's (the snapped outline check is what guarantees it).
TEST(FramePlan, CubeAtManyRotationsLeavesTheDepthTestOutSafely) {
  Scene s = test::one_object_scene(test::asset("meshes/cube.obj"), test::asset("textures/checker.tex"), 257, 143);
  size_t left = 0;
  for (int k = 0; k < 60; ++k) {
    s.objects[0].rotation_axis = glm::normalize(glm::vec3(std::sin(k * 1.7f), std::cos(k * 0.9f), 0.3f + std::sin(k * 0.4f)));
    s.objects[0].scale = glm::vec3(0.5f + 0.05f * float(k));
    const LoadedScene loaded = load_scene(s);
    const float angle = 13.0f * float(k);
    for (Mode mode : {Mode::depth, Mode::faceted, Mode::texture_smooth}) {
      const RenderResult full = render_cpu(loaded, mode, angle, {FrameOutputs::all(), true});
      const RenderResult planned = render_cpu(loaded, mode, angle, {FrameOutputs::all(), false});
      expect_same_frame(full, planned, true, "cube rotation " + std::to_string(k));
      left += !plan_frame(loaded, mode, angle, FrameOutputs::all(), false).depth_test;
    }
  }
  EXPECT_GT(left, 150u);
}

TEST(FramePlan, WhatEachModeLeavesOut) {
  const LoadedScene knot = load_scene(test::one_object_scene(test::asset("meshes/torus_knot.obj")));
  FramePlan p = plan_frame(knot, Mode::smooth, 0.0f, FrameOutputs::colour_only(), false);
  EXPECT_TRUE(p.vertex_lighting && p.depth_test && p.barycentrics);
  EXPECT_FALSE(p.face_lighting || p.texture || p.write_depth || p.write_ids || p.write_texels);
  p = plan_frame(knot, Mode::faceted, 0.0f, FrameOutputs::all(), false);
  EXPECT_TRUE(p.face_lighting && p.write_depth && p.write_ids && p.write_texels);
  EXPECT_FALSE(p.vertex_lighting || p.texture);
  p = plan_frame(knot, Mode::wireframe, 0.0f, FrameOutputs::all(), false);
  EXPECT_FALSE(p.depth_test || p.near_far_test || p.barycentrics);
  p = plan_frame(knot, Mode::texture_smooth, 0.0f, FrameOutputs::all(), true);
  EXPECT_TRUE(p.left_out.empty());
  EXPECT_EQ(explain(p), "left out: nothing (the whole pipeline runs)\n");
  EXPECT_TRUE(left_out(plan_frame(knot, Mode::depth, 0.0f, FrameOutputs::all(), false), "near/far test"));
}

TEST(FramePlan, ClosedAndConvexDecidedAtLoad) {
  const LoadedScene cube = load_scene(test::one_object_scene(test::asset("meshes/cube.obj")));
  EXPECT_TRUE(cube.objects[0].mesh->shape.closed);
  EXPECT_TRUE(cube.objects[0].mesh->shape.convex) << cube.objects[0].mesh->shape.why_not_convex;
  EXPECT_EQ(cube.objects[0].mesh->shape.welded_count, 8u);  // 24 render vertices, 8 corners
  const LoadedScene knot = load_scene(test::one_object_scene(test::asset("meshes/torus_knot.obj")));
  EXPECT_FALSE(knot.objects[0].mesh->shape.convex);
  // A cube missing one triangle is open, so not convex either.
  Mesh open = *cube.objects[0].mesh;
  open.triangles.pop_back();
  analyse_shape(open);
  EXPECT_FALSE(open.shape.closed);
  EXPECT_FALSE(open.shape.convex);
  // One corner pushed inwards past its neighbours' planes: closed, not convex.
  Mesh dented = *cube.objects[0].mesh;
  const glm::vec3 corner = dented.positions[0];
  for (glm::vec3& p : dented.positions)
    if (p == corner) p *= 0.2f;
  analyse_shape(dented);
  EXPECT_TRUE(dented.shape.closed);
  EXPECT_FALSE(dented.shape.convex);
}

TEST(FramePlan, TwoCubesInOneMeshKeepTheDepthTest) {
  const LoadedScene one = load_scene(test::one_object_scene(test::asset("meshes/cube.obj")));
  Mesh two = *one.objects[0].mesh;
  const size_t n = two.positions.size();
  for (size_t i = 0; i < n; ++i) {
    two.positions.push_back(two.positions[i] * 0.5f + glm::vec3(0.1f, 0.1f, -0.5f));
    two.normals.push_back(two.normals[i]);
    two.uvs.push_back(two.uvs[i]);
  }
  for (size_t t = 0, m = two.triangles.size(); t < m; ++t) two.triangles.push_back(two.triangles[t] + glm::uvec3(n));
  analyse_shape(two);
  EXPECT_TRUE(two.shape.closed);
  EXPECT_FALSE(two.shape.convex);
  // Even asked directly, the outline check refuses: two loops, one behind the other.
  const FrameTransforms f = frame_transforms(one.scene);
  const ObjectTransforms t = object_transforms(one.objects[0].desc, 20.0f, f, one.scene.light);
  EXPECT_NE(fronts_cover_once(two, t.model_to_window), "");
  EXPECT_EQ(fronts_cover_once(*one.objects[0].mesh, t.model_to_window), "");
}

TEST(FramePlan, NearFarKeptWhereDepthsReachThePlanes) {
  for (const char* file : {"straddle.json", "depth_range_1.0001.json"}) {  // both reach past a plane
    const LoadedScene s = load_scene(load_scene_file(test::asset(std::string("scenes/stiff/") + file)));
    EXPECT_TRUE(plan_frame(s, Mode::depth, 0.0f, FrameOutputs::all(), false).near_far_test) << file;
  }
  const LoadedScene huge = load_scene(load_scene_file(test::asset("scenes/stiff/huge_cover.json")));
  EXPECT_TRUE(plan_frame(huge, Mode::depth, 0.0f, FrameOutputs::all(), false).near_far_test);  // clipped
}

}  // namespace
}  // namespace ro
