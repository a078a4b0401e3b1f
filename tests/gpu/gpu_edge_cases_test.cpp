// Hand-made triangles in a 64x64 frame whose camera maps model units to pixels exactly
// (left=0, right=64, bottom=0, top=64; model z=0 is window depth 0.5, z=+-2 the near/far
// planes), each case checked CPU vs GPU in every mode. Coordinates are multiples of 1/256, so
// window positions are exact and the cases hit the integer rules precisely.
#include <gtest/gtest.h>

#include <cmath>

#include "backends.h"
#include "gpu_test_util.h"
#include "../test_support.h"
#include "variant_renderer.h"
#include "scene.h"

namespace ro::test {
namespace {

constexpr int SIDE = 64;

struct Tri {
  glm::vec3 a, b, c;
};

// One object made of the given triangles (three vertices each, normal +z unless given, UVs
// from the position unless given), with a 4x4 texture of distinct texels.
LoadedScene hand_scene(const std::vector<Tri>& tris, std::vector<glm::vec2> uvs = {},
                       std::vector<glm::vec3> normals = {}) {
  std::vector<std::array<glm::vec3, 3>> placed;
  for (const Tri& t : tris) placed.push_back({t.a, t.b, t.c});
  LoadedScene s = test::window_units_scene(placed, SIDE, SIDE, true);
  auto mesh = std::make_shared<Mesh>(*s.objects[0].mesh);
  for (size_t i = 0; i < uvs.size(); ++i) mesh->uvs[i] = uvs[i];
  for (size_t i = 0; i < normals.size(); ++i) mesh->normals[i] = normals[i];
  auto texture = std::make_shared<Texture>();
  texture->width = 4, texture->height = 4;
  for (int i = 0; i < 16; ++i)
    for (int k = 0; k < 3; ++k) texture->rgb.push_back(std::uint8_t(i * 16 + k * 5));
  s.objects[0].mesh = mesh;
  s.objects[0].texture = texture;
  return s;
}

void check_all_modes(const LoadedScene& s) {
  for (int m = 0; m < MODE_COUNT; ++m) expect_agreement(s, static_cast<Mode>(m), 0.0f);
}

// Two triangles of a square whose shared diagonal and outer edges run exactly through pixel
// centres: every centre on an edge is decided by the top-left rule alone, and each must go to
// exactly one triangle, identically on both backends.
TEST(EdgeCases, SharedEdgeThroughPixelCentres) {
  const glm::vec3 p0(0.5f, 0.5f, 0), p1(40.5f, 0.5f, 0), p2(40.5f, 40.5f, 0), p3(0.5f, 40.5f, 0);
  check_all_modes(hand_scene({{p0, p1, p2}, {p0, p2, p3}}));
}

// The same triangle twice at the same depth: an exact depth tie on every pixel, which the
// earlier triangle (smaller global index) must win on both backends.
TEST(EdgeCases, ExactDepthTieEarlierWins) {
  const Tri t{{4, 4, 0.25f}, {50, 9, 0.25f}, {20, 60, 0.25f}};
  const LoadedScene s = hand_scene({t, t});
  check_all_modes(s);
  const RenderResult gpu = gpu_renderer().render(s, Mode::depth, 0.0f);
  for (std::uint32_t id : gpu.framebuffer.id) EXPECT_TRUE(id == 0 || id == ID_NONE);
}

// A later, nearer triangle must beat an earlier one: the winner is by depth, not order.
TEST(EdgeCases, NearerLaterTriangleWins) {
  check_all_modes(hand_scene({{{2, 2, -1}, {60, 2, -1}, {30, 60, -1}}, {{2, 30, 1}, {60, 30, 1}, {30, 62, 1}}}));
}

// Culls of each kind: degenerate (collinear, and distinct points that snap to one), back-facing
// (clockwise), and a triangle with a vertex at 3e6 pixels, beyond the guard band: clipped to it
// and drawn, not culled. The device counters must equal the CPU's.
TEST(EdgeCases, CullCounters) {
  const LoadedScene s = hand_scene({{{0, 0, 0}, {3.0e6f, 0, 0}, {0, 10, 0}},
                                    {{1, 1, 0}, {5, 5, 0}, {9, 9, 0}},
                                    {{10, 10, 0}, {10.001f, 10, 0}, {10, 10.001f, 0}},
                                    {{5, 5, 0}, {5, 50, 0}, {50, 5, 0}},
                                    {{5, 5, 0}, {50, 5, 0}, {5, 50, 0}}});
  check_all_modes(s);
  const RenderResult gpu = gpu_renderer().render(s, Mode::depth, 0.0f);
  EXPECT_EQ(gpu.stats.clipped_guard_band, 1u);
  EXPECT_EQ(gpu.stats.culled_outside, 0u);
  EXPECT_EQ(gpu.stats.culled_degenerate, 2u);
  EXPECT_EQ(gpu.stats.culled_back_facing, 1u);
}

// Inside the guard band but far off screen (1e6 pixels): the bounding box is clamped to the
// frame, the edge products are near the int64 bound, and the wireframe lines, a million pixels
// long, are walked only where they are on screen (line_clip_major).
TEST(EdgeCases, HugeTriangleInsideGuardBand) {
  check_all_modes(hand_scene({{{-1.0e6f, -1.0e6f, 0}, {1.0e6f, -5.0e5f, 0}, {30, 1.0e6f, 0}}}));
}

// Depth crosses the near and far planes inside the triangle: fragments are clipped one by
// one (z < 0 or z > 1), and z == 1.0 exactly (model z = -2) never beats the cleared depth.
TEST(EdgeCases, NearFarClippingPerFragment) {
  check_all_modes(hand_scene({{{2, 2, -3}, {62, 2, 3}, {30, 62, 0}}, {{2, 40, -2}, {62, 40, -2}, {30, 62, -2}},
                              {{2, 2, 2}, {30, 2, 2}, {2, 30, 2}}}));
}

// A sliver between pixel centres covers no sample: nothing drawn, no crash, same stats.
TEST(EdgeCases, SliverCoversNoCentre) {
  check_all_modes(hand_scene({{{10.6f, 3, 0}, {10.9f, 3, 0}, {10.7f, 60, 0}}}));
}

// Texture coordinates outside [0,1] and exactly 1.0 (clamp to edge, the last texel), a zero
// normal and a light at a vertex (zero-length l): no NaN, same colours.
TEST(EdgeCases, TextureCoordinatesAndDegenerateLighting) {
  LoadedScene s = hand_scene({{{2, 2, 0}, {62, 2, 0}, {30, 62, 0}}},
                             {{-0.5f, -0.25f}, {1.0f, 1.0f}, {1.5f, 0.5f}},
                             {{0, 0, 0}, {0, 0, 1}, {0.6f, 0, 0.8f}});
  s.scene.light.position = glm::vec3(62, 2, 0);  // model frame = world frame here
  check_all_modes(s);
}

// Triangles beyond the guard band, clipped on both backends by raster_shared.h's one clip: a
// fan of 300 triangles around an on-screen vertex reaching 1e8 pixels out (every shared edge
// clipped twice, depths varying), a screen-covering triangle at 1e30 pixels behind it, and a
// wholly-outside one.
// Same coverage, ids, depth, colours (the parts interpolate the source triangle's attributes),
// wireframe and counts on both sides.
std::vector<Tri> huge_triangles() {
  std::vector<Tri> tris;
  const int N = 300;
  const glm::vec2 c(29.3f, 35.1f);
  for (int i = 0; i < N; ++i) {
    const double a0 = 2.0 * M_PI * i / N, a1 = 2.0 * M_PI * (i + 1) / N;
    tris.push_back({{c.x, c.y, 0.5f},
                    {float(c.x + 1e8 * std::cos(a0)), float(c.y + 1e8 * std::sin(a0)), float(-1.0 + (i % 7) * 0.3)},
                    {float(c.x + 1e8 * std::cos(a1)), float(c.y + 1e8 * std::sin(a1)), float(-1.0 + ((i + 1) % 7) * 0.3)}});
  }
  tris.push_back({{-1e30f, -1e30f, -1.9f}, {1e30f, -1e30f, -1.9f}, {0, 1e30f, -1.9f}});  // behind the fan
  tris.push_back({{3e6f, 1.5e6f, 0}, {3e6f, 3e6f, 0}, {1.5e6f, 3e6f, 0}});
  return tris;
}

TEST(EdgeCases, HugeTrianglesClippedAlike) {
  std::vector<glm::vec2> uvs;
  const std::vector<Tri> tris = huge_triangles();
  for (size_t i = 0; i < 3 * tris.size(); ++i) uvs.push_back({float(i % 5) * 0.25f, float(i % 3) * 0.5f});
  const LoadedScene s = hand_scene(tris, uvs);
  check_all_modes(s);
  const RenderResult gpu = gpu_renderer().render(s, Mode::texture_smooth, 0.0f);
  EXPECT_EQ(gpu.stats.clipped_guard_band, 302u);
  EXPECT_EQ(gpu.stats.culled_outside, 1u);
  for (std::uint32_t id : gpu.framebuffer.id) EXPECT_LT(id, 300u);  // the fan covers the screen, in front
}

// A one-part clip buffer overflows on the first try: the host must read the counter, grow it,
// re-run setup and binning, and still give the CPU's image.
TEST(EdgeCases, ClipBufferGrowsAndRetries) {
  GpuOptions options;
  options.validation = true;
  options.initial_clip_parts = 1;
  GpuRenderer renderer(options);
  const LoadedScene s = hand_scene(huge_triangles());
  const RenderResult gpu = renderer.render(s, Mode::smooth, 0.0f);
  EXPECT_GE(renderer.last_work_regrows(), 1u);
  EXPECT_GE(renderer.clip_capacity(), 300u);
  const Agreement a = compare(render_cpu(s, Mode::smooth, 0.0f), gpu);
  EXPECT_TRUE(a.counts_equal);
  EXPECT_EQ(a.id_differ, 0u) << a.where;
  EXPECT_EQ(a.depth_differ, 0u) << a.where;
  EXPECT_EQ(a.colour_differ, 0u) << a.where;
}

// Frames without a triangle beyond the band run pipelines compiled without clipping; the first
// frame that has one is run again with clipping, and the next ordinary frame goes back. Each
// frame matches the CPU whichever pipelines drew it.
TEST(EdgeCases, ClippingPipelinesOnlyWhenAFrameNeedsThem) {
  GpuOptions options;
  options.validation = true;
  GpuRenderer renderer(options);
  const LoadedScene plain = hand_scene({{{2, 2, 0}, {62, 2, 0}, {30, 62, 0}}});
  const LoadedScene huge = hand_scene(huge_triangles());
  for (const auto& [scene, clipped] : {std::pair{&plain, false}, {&huge, true}, {&huge, true}, {&plain, false}}) {
    const RenderResult gpu = renderer.render(*scene, Mode::texture_smooth, 0.0f);
    EXPECT_EQ(renderer.last_frame_clipped(), clipped);
    const Agreement a = compare(render_cpu(*scene, Mode::texture_smooth, 0.0f), gpu);
    EXPECT_TRUE(a.counts_equal);
    EXPECT_EQ(a.id_differ + a.depth_differ + a.colour_differ, 0u) << a.where;
  }
}

// The study's numeric variants on the device (subpixel bits, 32-bit wrapping edges and float32
// edges are specialization constants, the guard band a push constant): bit for bit the cpu's
// variant renderer, ids, depth, colour and counts, in every mode, on hand-made triangles and on
// the huge ones, which the fixed variants clip at their own bands (2^21, 2^17 and 2^13 pixels),
// where fixed4-i32's 32-bit products wrap, and the float ones step across millions of pixels.
// The modes the numeric variants are drawn in: each reads another part of a variant's arithmetic
// (depth: the interpolated z; smooth: the weights; texture-smooth: the weights on texture
// coordinates and texels; wireframe: the outlines' snapped ends). The other four shade the same
// values otherwise, and each distinct mode is a pipeline lavapipe compiles for every variant
// (most of a cold run's time); under the sanitizers smooth is left out too.
bool variant_mode(Mode m) {
  return m == Mode::depth || m == Mode::texture_smooth || m == Mode::wireframe || (m == Mode::smooth && !test::SANITIZED);
}

TEST(EdgeCases, NumericVariantsMatchTheCpu) {
  GpuOptions options;
  options.validation = true;
  GpuRenderer renderer(options);
  std::vector<Tri> tris = huge_triangles();
  tris.push_back({{2.3f, 2.7f, 0.2f}, {61.1f, 9.9f, -0.4f}, {30.6f, 60.2f, 0.9f}});
  tris.push_back({{0.5f, 0.5f, 0}, {40.5f, 0.5f, 0}, {40.5f, 40.5f, 0}});
  tris.push_back({{-9000.0f, 3.0f, 0.1f}, {9000.0f, 20.0f, 0.1f}, {32.0f, 30000.0f, 0.1f}});  // beyond fixed16's 2^13 band
  const LoadedScene s = hand_scene(tris);
  EXPECT_TRUE(renderer.has_float64()) << "lavapipe has shaderFloat64; without it the float64 variant is refused";
  for (const char* name : {"fixed4", "fixed12", "fixed16", "fixed4-i32", "float32", "float32-incremental", "float64", "homogeneous"}) {
    if (std::string(name) == "float64" && !renderer.has_float64()) continue;
    // Under the sanitizers one variant of each arithmetic (int64, wrapping int32, float32, homogeneous).
    const std::string n = name;
    if (test::SANITIZED && n != "fixed4" && n != "fixed4-i32" && n != "float32" && n != "homogeneous") continue;
    const NumericVariant v = *parse_numeric(name);
    set_gpu_numeric(renderer, v);
    // The whole pipeline (gpu-full); the planned fixed-point frames are GpuLeaveOut's and the study's.
    for (int m = 0; m < MODE_COUNT; ++m) {
      if (!variant_mode(Mode(m))) continue;
      const RenderResult gpu = renderer.render(s, Mode(m), 0.0f, {FrameOutputs::all(), true});
      const Agreement a = compare(render_cpu_numeric(s, Mode(m), 0.0f, v), gpu);
      EXPECT_TRUE(a.counts_equal) << name << " mode " << m;
      EXPECT_EQ(a.id_differ + a.depth_differ + a.colour_differ + a.texel_differ, 0u) << name << " mode " << m << ": " << a.where;
    }
  }
  EXPECT_THROW(renderer.set_numeric(16, 2097152.0f), std::invalid_argument);  // 2^37 fixed units: overflow
}

// Perspective frames (docs/perspective.md) in every variant the gpu runs: the fixed-point ones
// (clip, divide, band, snap), the float ones (clip and divide, float edges on the fan) and
// homogeneous (no clip, no divide), on the knot around the eye and the ground from behind it,
// every mode: the cpu's bits.
TEST(EdgeCases, PerspectiveVariantsMatchTheCpu) {
  GpuOptions options;
  options.validation = true;
  GpuRenderer renderer(options);
  for (const char* file : {"persp_straddle.json", "persp_ground_view.json"}) {
    if (test::SANITIZED && std::string(file) != "persp_straddle.json") continue;  // the near cuts on screen
    Scene scene = load_scene_file(test::asset("scenes/stiff/" + std::string(file)));
    scene.width = 64, scene.height = 36;
    const LoadedScene s = load_scene(scene);
    for (const char* name : {"fixed8", "fixed4", "fixed16", "fixed4-i32", "float32", "float32-incremental", "float64", "homogeneous"}) {
      if (std::string(name) == "float64" && !renderer.has_float64()) continue;
      // Under the sanitizers one variant of each arithmetic: int64, wrapping int32, float32, homogeneous.
      const std::string n = name;
      if (test::SANITIZED && n != "fixed8" && n != "fixed4-i32" && n != "float32" && n != "homogeneous") continue;
      const NumericVariant v = *parse_numeric(name);
      set_gpu_numeric(renderer, v);
      for (int m = 0; m < MODE_COUNT; ++m) {
        if (!variant_mode(Mode(m))) continue;
        const RenderResult gpu = renderer.render(s, Mode(m), 20.0f, {FrameOutputs::all(), true});
        const RenderResult cpu = render_cpu_numeric(s, Mode(m), 20.0f, v);
        const Agreement a = compare(cpu, gpu);
        EXPECT_TRUE(a.counts_equal) << file << " " << name << " mode " << m;
        EXPECT_EQ(a.id_differ + a.depth_differ + a.colour_differ + a.texel_differ, 0u) << file << " " << name << " mode " << m << ": " << a.where;
        size_t covered = 0;
        for (std::uint32_t id : cpu.framebuffer.id) covered += id != ID_NONE;
        EXPECT_GT(covered, 300u) << file << " " << name << " mode " << m;
      }
    }
  }
}

}  // namespace
}  // namespace ro::test
