// Whole frames of the project's scenes: culling counts, depth, the multi-object scene, defaults.
#include <gtest/gtest.h>

#include <fstream>

#include "errors.h"
#include "renderer.h"
#include "test_support.h"
#include "transforms.h"

namespace ro {
namespace {

RenderResult render_cube(float angle, Mode mode = Mode::faceted) {
  return render_cpu(load_scene(test::one_object_scene(test::asset("meshes/cube.obj"))), mode, angle);
}

size_t covered(const Framebuffer& fb) {
  size_t n = 0;
  for (std::uint32_t id : fb.id) n += id != ID_NONE;
  return n;
}

TEST(Culling, CubeAtKnownAngles) {
  // Tricky: under an orthographic camera the faces parallel to the view direction project to
  // lines; after snapping their area is exactly zero, so they are degenerate, not back-facing.
  // At 0 degrees about y: front 2 triangles drawn, back 2 back-facing, the other 8 edge-on.
  RenderStats s = render_cube(0.0f).stats;
  EXPECT_EQ(s.triangles, 12u);
  EXPECT_EQ(s.culled_back_facing, 2u);
  EXPECT_EQ(s.culled_degenerate, 8u);
  EXPECT_EQ(s.culled(), 10u);
  // At 30 and 45 degrees two side faces are visible, two hidden; top and bottom stay edge-on.
  for (float angle : {30.0f, 45.0f, 120.0f}) {
    s = render_cube(angle).stats;
    EXPECT_EQ(s.culled_back_facing, 4u) << angle;
    EXPECT_EQ(s.culled_degenerate, 4u) << angle;
  }
  // Culling does not depend on the mode.
  for (int m = 0; m < MODE_COUNT; ++m) EXPECT_EQ(render_cube(30.0f, Mode(m)).stats.culled(), 8u) << m;
}

TEST(Culling, TiltedCubeShowsThreeFaces) {
  // About (1,1,0) by 50 degrees no face is edge-on: three faces front, three back.
  Scene s = test::one_object_scene(test::asset("meshes/cube.obj"));
  s.objects[0].rotation_axis = {1, 1, 0};
  s.objects[0].angle_deg = 50.0f;
  const RenderStats stats = render_cpu(load_scene(s), Mode::smooth, 0.0f).stats;
  EXPECT_EQ(stats.culled_back_facing, 6u);
  EXPECT_EQ(stats.culled_degenerate, 0u);
}

TEST(Depth, ValuesInUnitRangeAndGreyMatchesDepth) {
  // Tricky: the knot's tube reaches past neither plane at this scale, but its depth spans a range;
  // each covered pixel's grey must be its own quantised depth, and uncovered pixels keep 1.0.
  const RenderResult r = render_cpu(load_scene(test::one_object_scene(test::asset("meshes/torus_knot.obj"))), Mode::depth, 10.0f);
  const Framebuffer& fb = r.framebuffer;
  float lo = 1.0f, hi = 0.0f;
  for (size_t i = 0; i < fb.depth.size(); ++i) {
    if (fb.id[i] == ID_NONE) {
      EXPECT_EQ(fb.depth[i], 1.0f);
      continue;
    }
    ASSERT_GE(fb.depth[i], 0.0f);
    ASSERT_LE(fb.depth[i], 1.0f);
    lo = std::min(lo, fb.depth[i]), hi = std::max(hi, fb.depth[i]);
    const std::uint32_t q = quantize_channel(fb.depth[i]);
    ASSERT_EQ(fb.colour[i], q | q << 8 | q << 16 | 0xff000000u);
  }
  EXPECT_LT(lo, 0.45f);
  EXPECT_GT(hi, 0.55f);
}

TEST(Depth, NearAndFarPlanesClipPerFragment) {
  // Tricky: a cube pushed half through the near plane keeps only the fragments with z >= 0; the
  // triangles themselves are not culled (it is per-fragment clipping, not per-triangle).
  Scene s = test::one_object_scene(test::asset("meshes/cube.obj"));
  s.objects[0].rotation_axis = {1, 1, 0};
  s.objects[0].angle_deg = 50.0f;
  const size_t whole = covered(render_cpu(load_scene(s), Mode::depth, 0.0f).framebuffer);
  s.objects[0].translation = {0.0f, 0.0f, 2.0f};  // nearest corner now ~0.9 in front of the near plane
  const RenderResult r = render_cpu(load_scene(s), Mode::depth, 0.0f);
  EXPECT_EQ(r.stats.culled(), 6u);
  const size_t clipped = covered(r.framebuffer);
  EXPECT_GT(clipped, 0u);
  for (size_t i = 0; i < r.framebuffer.depth.size(); ++i) {
    if (r.framebuffer.id[i] != ID_NONE) {
      ASSERT_GE(r.framebuffer.depth[i], 0.0f);
    }
  }
  // The cube's silhouette is the same size; clipping removes the near faces and reveals (back-
  // facing, culled) nothing behind, so fewer pixels are covered.
  EXPECT_LT(clipped, whole);
}

Scene multi_object_scene() { return load_scene_file(multi_object_scene_path()); }

TEST(MultiObject, SameImageForEitherDrawOrder) {
  // Tricky: with a strictly-less depth test the earlier triangle wins ties, so a draw order can
  // only matter where depths tie exactly; the scene's objects interpenetrate without ties, so
  // swapping the order must not change a single pixel of colour or depth, nor which triangle wins.
  Scene a = multi_object_scene();
  ASSERT_GE(a.objects.size(), 2u);
  Scene b = a;
  std::swap(b.objects[0].draw_order, b.objects[1].draw_order);
  const RenderResult ra = render_cpu(load_scene(a), Mode::multi_object, 15.0f);
  const RenderResult rb = render_cpu(load_scene(b), Mode::multi_object, 15.0f);
  ASSERT_NE(ra.objects[0].object_id, rb.objects[0].object_id) << "the draw order really changed";
  EXPECT_EQ(ra.framebuffer.colour, rb.framebuffer.colour);
  EXPECT_EQ(ra.framebuffer.depth, rb.framebuffer.depth);
  // Global indices differ with the order; map both back to (object, triangle).
  auto owner = [](const RenderResult& r, std::uint32_t g) {
    const ObjectRange* o = object_of(r.objects, g);
    return o ? std::make_pair(o->object_id, int(g - o->first)) : std::make_pair(-1, -1);
  };
  size_t per_object[2] = {0, 0};
  for (size_t i = 0; i < ra.framebuffer.id.size(); ++i) {
    const auto wa = owner(ra, ra.framebuffer.id[i]);
    ASSERT_EQ(wa, owner(rb, rb.framebuffer.id[i])) << "pixel " << i;
    if (wa.first >= 0) ++per_object[wa.first];
  }
  EXPECT_GT(per_object[0], 1000u) << "both objects are visible";
  EXPECT_GT(per_object[1], 1000u);
}

TEST(MultiObject, PositionsComeFromTheSceneFile) {
  // Moving the cube by 0.5 world units in x in the scene file moves its pixels right by
  // 0.5 * W / (r - l) pixels (orthographic), here 0.5 * 1600 / (2 * 1.5 * 16/9) = 150.
  const std::string original = multi_object_scene_path();
  std::ifstream in(original);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto dir = test::temp_dir("multi_move");
  const std::string moved_text = [&] {
    std::string t = text;
    const std::string from = "\"translation\": [0.75, 0.1, -0.3]";
    const size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << "the bundled scene's cube translation";
    if (at != std::string::npos) t.replace(at, from.size(), "\"translation\": [1.25, 0.1, -0.3]");
    return t;
  }();
  // The moved scene sits in a temp folder, so give it absolute mesh paths.
  std::string absolute = moved_text;
  for (const std::string rel : {"../meshes/", "../textures/"}) {
    size_t at;
    while ((at = absolute.find("\"" + rel)) != std::string::npos)
      absolute.replace(at + 1, rel.size(), test::asset(rel.substr(3)));
  }
  std::ofstream(dir / "moved.json") << absolute;
  auto cube_centre_x = [](const RenderResult& r) {
    double sum = 0;
    size_t n = 0;
    for (int y = 0; y < r.framebuffer.height; ++y)
      for (int x = 0; x < r.framebuffer.width; ++x) {
        const ObjectRange* o = object_of(r.objects, r.framebuffer.id[r.framebuffer.index(x, y)]);
        if (o && o->object_id == 1) sum += x, ++n;
      }
    return n ? sum / double(n) : -1.0;
  };
  Scene before = load_scene_file(original), after = load_scene_file((dir / "moved.json").string());
  const double shift = cube_centre_x(render_cpu(load_scene(after), Mode::multi_object, 0.0f)) -
                       cube_centre_x(render_cpu(load_scene(before), Mode::multi_object, 0.0f));
  // Not exactly 150: the knot hides part of the cube before the move.
  EXPECT_NEAR(shift, 150.0, 25.0);
}

TEST(Defaults, SeedTransforms) {
  // The seed defaults: 1600x900, b=-1.5, t=1.5, l=b*ar, r=t*ar, n=8, f=12, eye at z=10.
  const Scene s = default_scene();
  EXPECT_EQ(s.width, 1600);
  EXPECT_EQ(s.height, 900);
  const FrameTransforms f = frame_transforms(s);
  auto window = [&](glm::vec3 p) { return glm::vec3(f.view_to_window * glm::vec4(p, 1.0f)); };
  const glm::vec3 origin = window({0, 0, 0});
  EXPECT_NEAR(origin.x, 800.0f, 1e-3f);
  EXPECT_NEAR(origin.y, 450.0f, 1e-3f);
  EXPECT_NEAR(origin.z, 0.5f, 1e-6f);  // z = 0 is 10 from the eye, midway between n = 8 and f = 12
  const glm::vec3 corner = window({1.5f * 16.0f / 9.0f, 1.5f, 2.0f});  // top right, on the near plane
  EXPECT_NEAR(corner.x, 1600.0f, 1e-2f);
  EXPECT_NEAR(corner.y, 900.0f, 1e-2f);
  EXPECT_NEAR(corner.z, 0.0f, 1e-6f);
  const ObjectTransforms t = object_transforms(s.objects[0], 0.0f, f, s.light);
  EXPECT_TRUE(t.model_frame_lighting);
  EXPECT_NEAR(t.light_position.z, 5.0f, 1e-5f) << "the light at z=10 is at z=5 in a frame scaled by 2";
}

TEST(Defaults, SceneFileWithOnlyTheObjectEqualsTheBuiltInDefault) {
  // Every default lives in one place: a scene file that names only the object renders the
  // same frame as the built-in default scene.
  const auto dir = test::temp_dir("default_scene");
  std::ofstream(dir / "s.json") << "{\"objects\": [{\"mesh\": \"" << test::asset("meshes/torus_knot.obj")
                                << "\", \"texture\": \"" << test::asset("textures/checker.tex") << "\"}]}";
  Scene from_file = load_scene_file((dir / "s.json").string());
  Scene built_in = default_scene();
  from_file.width = built_in.width = 400, from_file.height = built_in.height = 225;
  const RenderResult a = render_cpu(load_scene(from_file), Mode::texture_smooth, 33.0f);
  const RenderResult b = render_cpu(load_scene(built_in), Mode::texture_smooth, 33.0f);
  EXPECT_EQ(a.framebuffer.colour, b.framebuffer.colour);
  EXPECT_GT(covered(a.framebuffer), 5000u);
}

TEST(Lighting, NonUniformScaleLightsInWorldFrame) {
  // Under a non-uniform scale the model frame's angles are not the world's; the renderer must
  // switch to world-frame lighting with inverse-transpose normals.
  Scene s = test::one_object_scene(test::asset("meshes/cube.obj"));
  s.objects[0].scale = {2.0f, 0.5f, 2.0f};
  const FrameTransforms f = frame_transforms(s);
  EXPECT_FALSE(object_transforms(s.objects[0], 0.0f, f, s.light).model_frame_lighting);
  s.objects[0].scale = {2.0f, 2.0f, 2.0f};
  EXPECT_TRUE(object_transforms(s.objects[0], 0.0f, f, s.light).model_frame_lighting);
}

TEST(Lighting, FacetedUsesTheCentroidNotTheFaceCentre) {
  // Tricky: the front face's triangles have their centroids a third of the way off the face
  // centre, at (+-0.2, -+0.2, 0.6) in the normalised model frame, where the light (z = 10 in the
  // world, 5 in the model frame scaled by 2) is seen at n.l = 4.4 / sqrt(4.4^2 + 0.08), not 1.
  const RenderResult r = render_cube(0.0f, Mode::faceted);
  const Framebuffer& fb = r.framebuffer;
  const std::uint32_t q = quantize_channel(4.4f / std::sqrt(4.4f * 4.4f + 0.08f));
  EXPECT_EQ(q, 254u);
  EXPECT_EQ(fb.colour[fb.index(fb.width / 2, fb.height / 2)], q | q << 8 | q << 16 | 0xff000000u);
}

TEST(GuardBand, FarAwayTrianglesAreClippedAwayAndCounted) {
  // Tricky: 10^6 units to the side is ~10^8 pixels, past the guard band where the int64 edge
  // products could overflow: clipped away (wholly outside the band) and counted, never wrapped
  // into a wrong image.
  Scene s = test::one_object_scene(test::asset("meshes/cube.obj"));
  s.objects[0].translation = {1.0e6f, 0.0f, 0.0f};
  const RenderResult r = render_cpu(load_scene(s), Mode::faceted, 30.0f);
  EXPECT_EQ(r.stats.clipped_guard_band, 12u);
  EXPECT_EQ(r.stats.culled_outside, 12u);
  EXPECT_EQ(covered(r.framebuffer), 0u);
}

TEST(Transforms, ScaleZeroIsAnInputError) {
  Scene s = test::one_object_scene(test::asset("meshes/cube.obj"));
  s.objects[0].scale = {2.0f, 0.0f, 2.0f};
  EXPECT_THROW(render_cpu(load_scene(s), Mode::faceted, 0.0f), InputError);
}

}  // namespace
}  // namespace ro
