// Perspective frames (docs/perspective.md): the camera's keys and errors, the near plane at and 1 ulp
// either side of a grid, a ground plane running from behind the eye to the horizon, and
// perspective-correct texture coordinates, each against a value computed here in double from the
// scene's geometry, not by the renderer's functions.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "errors.h"
#include "renderer.h"
#include "scene.h"
#include "stiff_support.h"
#include "test_support.h"
#include "transforms.h"
#include "watertight.h"

namespace ro {
namespace {

std::string camera_error(const std::string& camera_json) {
  const std::string path = (std::filesystem::temp_directory_path() / "raster_perspective_camera.json").string();
  std::ofstream(path) << R"({"objects": [{"mesh": "procedural:grid:1x1"}], "camera": )" << camera_json << "}";
  try {
    load_scene_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Every invalid value is an input error naming its key; valid ones load.
TEST(PerspectiveCamera, BadValuesNameTheirKey) {
  EXPECT_NE(camera_error(R"({"projection": "perspective", "near": 0})").find("camera.near"), std::string::npos);
  EXPECT_NE(camera_error(R"({"projection": "perspective", "near": -1})").find("camera.near"), std::string::npos);
  EXPECT_NE(camera_error(R"({"projection": "perspective", "near": 5, "far": 5})").find("camera.far"), std::string::npos);
  EXPECT_NE(camera_error(R"({"projection": "perspective", "fovy_deg": 0})").find("camera.fovy_deg"), std::string::npos);
  EXPECT_NE(camera_error(R"({"projection": "perspective", "fovy_deg": 180})").find("camera.fovy_deg"), std::string::npos);
  EXPECT_NE(camera_error(R"({"projection": "perspective", "fovy_deg": 1e39})").find("camera.fovy_deg"), std::string::npos);
  EXPECT_NE(camera_error(R"({"fovy_deg": 40})").find("camera.fovy_deg"), std::string::npos);
  EXPECT_NE(camera_error(R"({"projection": "fisheye"})").find("camera.projection"), std::string::npos);
  EXPECT_NE(camera_error(R"({"projection": "perspective", "fovy_deg": 40, "left": -1, "right": 1, "bottom": -1, "top": 1})")
                .find("not both"),
            std::string::npos);
  EXPECT_NE(camera_error(R"({"projection": "perspective", "bottom": -1, "top": 1})").find("all of left"), std::string::npos);
  EXPECT_EQ(camera_error(R"({"projection": "perspective", "fovy_deg": 179.9, "near": 1e-30, "far": 1e30})"), "");
  EXPECT_EQ(camera_error(R"({"projection": "perspective", "left": -1, "right": 1, "bottom": -1, "top": 1})"), "");
}

// The perspective matrix as DESIGN.md's glFrustum convention writes it: clip w is the eye depth,
// and a point on the near plane has window z 0, on the far plane 1.
TEST(PerspectiveCamera, NearPlaneIsWindowDepthZeroAndFarOne) {
  Scene s = test::one_object_scene(test::asset("meshes/cube.obj"));
  s.camera = perspective_camera(s.camera, 60.0f);
  s.camera.near = 2.0f, s.camera.far = 50.0f;
  const FrameTransforms f = frame_transforms(s);
  ASSERT_TRUE(f.perspective);
  for (float d : {2.0f, 50.0f}) {
    const glm::vec4 h = f.view_to_window * glm::vec4(0.0f, 0.0f, 10.0f - d, 1.0f);  // the eye at z = 10
    EXPECT_FLOAT_EQ(h.w, d);
    EXPECT_NEAR(h.z / h.w, d == 2.0f ? 0.0 : 1.0, 1e-6);
    EXPECT_NEAR(h.x / h.w, 160.0, 1e-4);  // the view axis through the window's centre
  }
}

size_t covered(const RenderResult& r) {
  size_t n = 0;
  for (std::uint32_t id : r.framebuffer.id) n += id != ID_NONE;
  return n;
}

// The grid at w = 1 exactly (docs/perspective.md's stiff cases): on the near plane and 1 ulp
// inside it is drawn whole, nothing clipped; 1 ulp behind, nothing is drawn. The covered count is
// the pixel centres inside the grid's square, computed here from the camera.
TEST(PerspectiveNear, GridOnAndOneUlpEitherSide) {
  const Scene on = stiff::stiff_scene("persp_near_on.json");
  const double c = 1.0 / std::tan(30.0 * M_PI / 180.0), aspect = 320.0 / 180.0;
  const double half = 0.3;  // grid:4x4 normalised to 1.2, scale 0.5, at w = 1
  const double x0 = 160.0 * (1.0 - half * c / aspect), x1 = 160.0 * (1.0 + half * c / aspect);
  const double y0 = 90.0 * (1.0 - half * c), y1 = 90.0 * (1.0 + half * c);
  size_t expected = 0;
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 320; ++x) expected += x + 0.5 > x0 && x + 0.5 < x1 && y + 0.5 > y0 && y + 0.5 < y1;
  ASSERT_GT(expected, 8000u);
  for (const char* file : {"persp_near_on.json", "persp_near_inside.json", "persp_near_behind.json"}) {
    const LoadedScene s = load_scene(stiff::stiff_scene(file));
    const RenderResult r = render_cpu(s, Mode::texture, 0.0f);
    const bool behind = std::string(file) == "persp_near_behind.json";
    EXPECT_EQ(covered(r), behind ? 0u : expected) << file;
    EXPECT_EQ(r.stats.clipped_near, behind ? 32u : 0u) << file;
    EXPECT_EQ(r.stats.culled_outside, behind ? 32u : 0u) << file;
  }
}

// The ground plane y = -1 from behind the eye (near 0.1) to ~12000 units ahead, seen level: the
// horizon is the window's middle row line, so every pixel below it is covered and none above
// (the ground's far edge is 0.007 px below the horizon), with no hole and no double hit along
// any shared edge, and the near plane cut every triangle behind the eye.
TEST(PerspectiveGround, CoversEveryPixelBelowTheHorizonOnce) {
  const LoadedScene s = load_scene(stiff::stiff_scene("persp_ground.json"));
  const RenderResult r = render_cpu(s, Mode::depth, 0.0f);
  size_t below = 0, above = 0;
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 320; ++x) {
      const bool hit = r.framebuffer.id[r.framebuffer.index(x, y)] != ID_NONE;
      (y < 90 ? below : above) += y < 90 ? !hit : hit;
    }
  EXPECT_EQ(below, 0u) << "pixels below the horizon not covered";
  EXPECT_EQ(above, 0u) << "pixels above the horizon covered";
  EXPECT_GT(r.stats.clipped_near, 0u);
  const WatertightCounts cracks = count_cracks(s, 0.0f, *parse_numeric("fixed8"));
  EXPECT_GT(cracks.shared_edges, 1000u);
  EXPECT_EQ(cracks.holes, 0u);
  EXPECT_EQ(cracks.double_hits, 0u);
}

// Meshes cut by the near plane on screen (the knot around the eye; the knot close up): neighbours
// get the same cut points (inside-to-outside), so no shared edge has a hole or a double hit.
TEST(PerspectiveNear, CutNeighboursStayWatertight) {
  for (const char* file : {"persp_straddle.json"}) {
    const LoadedScene s = load_scene(stiff::stiff_scene(file));
    EXPECT_GT(render_cpu(s, Mode::depth, 0.0f).stats.clipped_near, 100u) << file;
    const WatertightCounts cracks = count_cracks(s, 0.0f, *parse_numeric("fixed8"));
    EXPECT_GT(cracks.shared_edges, 1000u) << file;
    EXPECT_EQ(cracks.holes, 0u) << file;
    EXPECT_EQ(cracks.double_hits, 0u) << file;
  }
}

// The inside-to-outside rule, at the bits: an edge crossing the near plane gets the same cut point
// in the triangles on both of its sides (which walk it in opposite directions), and a wireframe
// edge the same ends either way. 16 subpixel bits, so a point off by an ulp would show.
TEST(PerspectiveNear, SharedEdgeGetsOneCutPoint) {
  std::uint32_t seed = 12345;
  auto random = [&](float lo, float hi) {
    seed = seed * 1664525u + 1013904223u;
    return lo + (hi - lo) * float(seed >> 8) / float(1u << 24);
  };
  const float near = 0.5f;
  int checked = 0, same = 0;
  for (int i = 0; i < 20000; ++i) {
    const glm::vec4 behind(random(-50, 50), random(-50, 50), random(-5, 5), random(-3.0f, 0.49f));
    const glm::vec4 front(random(-50, 50), random(-50, 50), random(0, 50), random(0.6f, 20.0f));
    const glm::vec4 c(random(-50, 50), random(-50, 50), random(0, 50), random(0.6f, 20.0f));
    const glm::vec4 d(random(-50, 50), random(-50, 50), random(0, 50), random(0.6f, 20.0f));
    const PerspectiveClip p1 = clip_perspective(behind, front, c, near, 8192.0f, 16);
    const PerspectiveClip p2 = clip_perspective(front, behind, d, near, 8192.0f, 16);
    // The cut on edge behind-front, as the segment clip gives it, must be a vertex of both polygons.
    ClipVertex a, b;
    if (!p1.finite || !p2.finite || !clip_segment_perspective(behind, front, near, 8192.0f, a, b)) continue;
    ClipVertex a2, b2;
    ASSERT_TRUE(clip_segment_perspective(front, behind, near, 8192.0f, a2, b2));
    EXPECT_TRUE(a.x == b2.x && a.y == b2.y && b.x == a2.x && b.y == a2.y);
    const i64vec2 cut(snap_bits(a.x, 16), snap_bits(a.y, 16));
    auto has = [&](const ClippedTriangle& t) {
      for (int k = 0; k < t.n; ++k)
        if (t.p[k] == cut) return true;
      return false;
    };
    ++checked;
    same += has(p1.c) && has(p2.c);
  }
  ASSERT_GT(checked, 15000);
  EXPECT_EQ(same, checked);
}

// Perspective-correct texture coordinates: a ground grid of 8x8 cells, 30 units each, textured
// with the 8x8 checker's texels a few units wide, seen from 1 unit above. Each pixel's texel is
// computed here by intersecting the pixel's ray with the plane in double; the renderer must give
// it wherever the point is not within a hair of a texel boundary. Screen-linear (affine)
// interpolation is off by many texels across a triangle this deep.
TEST(PerspectiveTexture, TexelsAreThoseOfTheRayHits) {
  Scene scene = test::one_object_scene("procedural:grid:8x8", test::asset("textures/checker.tex"));
  scene.camera = perspective_camera(scene.camera, 60.0f);
  scene.camera.near = 0.1f, scene.camera.far = 1000.0f;
  ObjectDesc& o = scene.objects[0];
  o.scale = glm::vec3(200.0f), o.rotation_axis = {1.0f, 0.0f, 0.0f}, o.angle_deg = -90.0f;
  o.translation = {0.0f, -1.0f, 0.0f};
  const LoadedScene s = load_scene(scene);
  const Texture& tex = *s.objects[0].texture;
  const RenderResult r = render_cpu(s, Mode::texture, 0.0f);
  const double t = std::tan(30.0 * M_PI / 180.0), aspect = 320.0 / 180.0, size = 1.2 * 200.0;
  size_t checked = 0, equal = 0;
  for (int y = 0; y < 88; ++y)  // below the horizon, a little margin
    for (int x = 0; x < 320; ++x) {
      const double dx = (2.0 * (x + 0.5) / 320.0 - 1.0) * aspect * t, dy = (2.0 * (y + 0.5) / 180.0 - 1.0) * t;
      const double k = -1.0 / dy;  // the ray (dx, dy, -1) from the eye (0, 0, 10) meets y = -1
      const double X = k * dx, Z = 10.0 - k;
      const double u = X / size + 0.5, v = -Z / size + 0.5;  // grid uv from the model's x and -z
      if (u <= 0.0 || u >= 1.0 || v <= 0.0 || v >= 1.0) continue;
      const double fu = u * tex.width, fv = v * tex.height;
      const double margin = 0.02;  // skip points within 2 % of a texel from its boundary
      if (fu - std::floor(fu) < margin || std::ceil(fu) - fu < margin || fv - std::floor(fv) < margin ||
          std::ceil(fv) - fv < margin)
        continue;
      const std::uint32_t want = std::uint32_t(std::floor(fv)) * std::uint32_t(tex.width) + std::uint32_t(std::floor(fu));
      ++checked;
      equal += r.framebuffer.texel[r.framebuffer.index(x, y)] == want;
    }
  ASSERT_GT(checked, 20000u);
  EXPECT_EQ(equal, checked) << (checked - equal) << " of " << checked << " pixels sample another texel";
}

}  // namespace
}  // namespace ro

namespace ro {
namespace {

// The command line's perspective options: bad values exit 2 naming the option and write nothing;
// a good one writes the frame.
TEST(PerspectiveCommand, BadOptionsExitTwoAndWriteNothing) {
  const auto dir = test::temp_dir("perspective_command");
  const std::string out = (dir / "frame.png").string();
  struct Case {
    std::string arguments, names;
  };
  const Case bad[] = {
      {"--projection perspective --fovy 180", "--fovy"},
      {"--projection perspective --fovy 0", "--fovy"},
      {"--fovy 30", "--fovy"},
      {"--projection orthographic --fovy 30", "--fovy"},
      {"--projection fisheye", "--projection"},
      {"--projection perspective --triangles-out " + (dir / "t.json").string(), "--triangles-out"},
  };
  for (const Case& c : bad) {
    const test::CommandResult r = test::run_raster("render --mode depth --size 32x18 --out " + out + " " + c.arguments);
    EXPECT_EQ(r.status, 2) << c.arguments << ": " << r.output;
    EXPECT_NE(r.output.find(c.names), std::string::npos) << c.arguments << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.arguments;
    EXPECT_FALSE(std::filesystem::exists(dir / "t.json")) << c.arguments;
  }
  const test::CommandResult ok = test::run_raster("render --mode depth --size 32x18 --projection perspective --fovy 50 --out " + out);
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_TRUE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace ro
