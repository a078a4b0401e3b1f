// The numeric variants (cpu/numeric_variant.h): the production renderer on each fixed variant's
// grid equals the generic fixed-point loop, and `exact` equals an independent exact rasterizer
// written here.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "test_support.h"
#include "variant_coverage.h"
#include "variant_renderer.h"
#include "watertight.h"

namespace ro {
namespace {

using glm::vec3;

bool same_frames(const RenderResult& a, const RenderResult& b, std::string& where) {
  const Framebuffer &x = a.framebuffer, &y = b.framebuffer;
  for (size_t i = 0; i < x.colour.size(); ++i)
    if (x.colour[i] != y.colour[i] || x.id[i] != y.id[i] || x.texel[i] != y.texel[i] ||
        std::memcmp(&x.depth[i], &y.depth[i], 4) != 0) {
      where = "pixel " + std::to_string(i);
      return false;
    }
  return a.stats.same_counts(b.stats);
}

TEST(NumericVariants, ProductionRendererOnEveryGridEqualsTheGenericLoop) {
  // The fixed variants run through render_cpu on their own grid (its frame plan, row fill and
  // threads), and the generic loop is the simple statement of their arithmetic: the two must give
  // the same bits (colour, depth, ids, texels, counts) at every N, also where triangles are
  // clipped to the variant's guard band, planned and whole, on one thread and on three.
  std::vector<Scene> scenes = {test::one_object_scene(test::asset("meshes/torus_knot.obj"), test::asset("textures/checker.tex")),
                               load_scene_file(test::asset("scenes/stiff/huge_knot.json")),
                               load_scene_file(test::asset("scenes/stiff/fan.json")),
                               load_scene_file(multi_object_scene_path())};
  std::size_t clipped = 0;
  for (const Scene& scene : scenes) {
    const LoadedScene loaded = load_scene(scene);
    for (const char* name : {"fixed4", "fixed8", "fixed12", "fixed16"}) {
      const NumericVariant v = *parse_numeric(name);
      for (int m = 0; m < MODE_COUNT; ++m) {
        RenderResult generic, planned, whole;
        render_cpu_fixed_generic(loaded, Mode(m), 20.0f, v.subpixel_bits, generic);
        render_cpu_numeric(loaded, Mode(m), 20.0f, v, planned, {FrameOutputs::all(), false, 1});
        render_cpu_numeric(loaded, Mode(m), 20.0f, v, whole, {FrameOutputs::all(), true, 3});
        const std::string what = scene.path + " " + name + " mode " + std::to_string(m);
        std::string where;
        EXPECT_TRUE(same_frames(planned, generic, where)) << what << " planned, " << where;
        EXPECT_TRUE(same_frames(whole, generic, where)) << what << " whole, " << where;
        EXPECT_EQ(planned.stats.backend, v.is_contract() ? "cpu" : "cpu:" + v.name) << what;
        clipped += generic.stats.clipped_guard_band;
      }
    }
  }
  EXPECT_GT(clipped, 0u);  // the guard band's clipping ran, at some N
}

// The grid changes the pixels: a frame at 4 bits is not the contract's (else the test above
// could pass with every variant drawn at 8 bits).
TEST(NumericVariants, EachGridDrawsItsOwnFrame) {
  const LoadedScene loaded = load_scene(test::one_object_scene(test::asset("meshes/torus_knot.obj")));
  const RenderResult contract = render_cpu(loaded, Mode::depth, 20.0f);
  for (const char* name : {"fixed4", "fixed12", "fixed16"}) {
    const RenderResult r = render_cpu_numeric(loaded, Mode::depth, 20.0f, *parse_numeric(name));
    std::size_t differ = 0;
    for (std::size_t i = 0; i < r.framebuffer.id.size(); ++i) differ += r.framebuffer.id[i] != contract.framebuffer.id[i];
    EXPECT_GT(differ, 0u) << name;
  }
}

// ---- an independent exact rasterizer: dyadic coordinates scaled to integers, __int128 -------

constexpr int SIDE = 64;
constexpr double SCALE = 1024.0;  // every test coordinate is a multiple of 1/1024

struct Exact {
  __int128 x, y;
};
Exact scaled(double x, double y) { return {__int128(x * SCALE), __int128(y * SCALE)}; }
__int128 orient(Exact a, Exact b, Exact p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }
// DESIGN.md's rule, counter-clockwise in the y-up frame: inside, or on a left (b.y < a.y) or top
// (b.y == a.y, b.x < a.x) edge.
bool inside(Exact a, Exact b, Exact p) {
  const __int128 e = orient(a, b, p);
  return e > 0 || (e == 0 && (b.y < a.y || (b.y == a.y && b.x < a.x)));
}

// One triangle in a 64x64 frame whose camera maps model units to pixels exactly.
LoadedScene one_triangle(vec3 a, vec3 b, vec3 c) { return test::window_units_scene({{a, b, c}}, SIDE, SIDE); }

TEST(NumericVariants, ExactEqualsAnIndependentExactRasterizer) {
  // Random triangles, and adversarial ones: vertices on pixel centres, edges through them (half
  // integer coordinates), slivers, collinear and repeated vertices, both windings. Coverage,
  // facing and degeneracy must be exactly the brute force's.
  const NumericVariant exact = *parse_numeric("exact");
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> coord(-4 * 1024, 68 * 1024), half(-8, 136), small(-3, 3);
  size_t covered_total = 0, cases = 0;
  for (int i = 0; i < 3000; ++i) {
    double p[3][2];
    for (auto& q : p)
      for (double& c : q) c = i % 3 == 0 ? half(rng) * 0.5 : coord(rng) / SCALE;
    if (i % 5 == 1) p[2][0] = p[0][0] + (p[1][0] - p[0][0]) * 2, p[2][1] = p[0][1] + (p[1][1] - p[0][1]) * 2;  // collinear
    if (i % 7 == 2) p[1][0] = p[0][0] + small(rng) / SCALE, p[1][1] = p[0][1] + small(rng) / SCALE;           // sliver
    const LoadedScene s = one_triangle(vec3(float(p[0][0]), float(p[0][1]), 0), vec3(float(p[1][0]), float(p[1][1]), 0),
                                       vec3(float(p[2][0]), float(p[2][1]), 0));
    const RenderResult r = render_cpu_numeric(s, Mode::depth, 0.0f, exact);
    const Exact a = scaled(p[0][0], p[0][1]), b = scaled(p[1][0], p[1][1]), c = scaled(p[2][0], p[2][1]);
    const __int128 area = orient(a, b, c);
    ASSERT_EQ(r.stats.culled_degenerate, area == 0 ? 1u : 0u) << i;
    ASSERT_EQ(r.stats.culled_back_facing, area < 0 ? 1u : 0u) << i;
    for (int y = 0; y < SIDE; ++y)
      for (int x = 0; x < SIDE; ++x) {
        const Exact centre = scaled(x + 0.5, y + 0.5);
        const bool expected = area > 0 && inside(b, c, centre) && inside(c, a, centre) && inside(a, b, centre);
        ASSERT_EQ(r.framebuffer.id[r.framebuffer.index(x, y)] != ID_NONE, expected) << "case " << i << " pixel " << x << "," << y;
        covered_total += expected;
      }
    ++cases;
  }
  EXPECT_GT(covered_total, 100000u);  // the cases covered pixels, not only empty frames
}

TEST(NumericVariants, PixelPredicateEqualsTheRenderer) {
  // The study counts cracks and overlaps with variant_covers, one pixel at a time; it must make
  // the renderer's decision at every pixel, for every variant: small and screen-sized triangles,
  // ones large enough to wrap 32-bit edge functions (thousands of pixels at 4 bits), and ones far
  // beyond the guard band (clipped).
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> near(-8.0, 72.0), wide(-6000.0, 6000.0), huge(-3e7, 3e7);
  for (const NumericVariant& v : numeric_variants())
    for (int i = 0; i < 120; ++i) {
      auto pick = [&] { return i % 3 == 0 ? near(rng) : i % 3 == 1 ? wide(rng) : (i % 2 ? huge(rng) : near(rng)); };
      vec3 w[3];
      // Model z = 2 is window depth 0 exactly, so 0 * weight passes the near/far clip even where a
      // broken variant's weights are wild (fixed4-i32 after wrap-around): the id buffer is coverage.
      for (vec3& p : w) p = vec3(float(pick()), float(pick()), 2.0f);
      const LoadedScene s = one_triangle(w[0], w[1], w[2]);
      const RenderResult r = render_cpu_numeric(s, Mode::depth, 0.0f, v);
      size_t differ = 0;
      for (int y = 0; y < SIDE; ++y)
        for (int x = 0; x < SIDE; ++x)
          differ += (r.framebuffer.id[r.framebuffer.index(x, y)] != ID_NONE) != variant_covers(v, w, SIDE, SIDE, x, y);
      ASSERT_EQ(differ, 0u) << v.name << " case " << i;
    }
}

TEST(NumericVariants, CommandLineNamesAndErrors) {
  // --numeric on render and study, cpu:VARIANT in compare: an unknown name, or a variant the gpu
  // does not run, is an input error naming the option (exit 2, nothing written).
  const auto dir = test::temp_dir("numeric_cli");
  const std::string out = (dir / "x.png").string();
  test::CommandResult r = test::run_raster("render --numeric float64 --mode depth --size 32x18 --out " + out);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("cpu:float64"), std::string::npos) << r.output;
  std::filesystem::remove(out);
  r = test::run_raster("render --numeric fixed9 --mode depth --size 32x18 --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--numeric"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fixed4, fixed8"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = test::run_raster("render --backend gpu --numeric exact --mode depth --size 32x18 --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("cpu only"), std::string::npos) << r.output;
  r = test::run_raster("study --numeric float33 --out " + (dir / "s").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("float33"), std::string::npos) << r.output;
}

TEST(NumericVariants, FixedPointIsWatertightOnClosedMeshesAndFans) {
  // Every int64 fixed-point variant, at any subpixel precision, leaves no hole and no double hit
  // along any edge shared by two front-facing neighbours: the closed torus knot and cube, the
  // shared spot and ogre, and a 2000-triangle fan with non-dyadic vertices.
  std::vector<Scene> scenes = {test::one_object_scene(test::asset("meshes/torus_knot.obj"), "", 800, 450),
                               test::one_object_scene(test::asset("meshes/cube.obj"), "", 800, 450),
                               test::one_object_scene(test::shared_asset("meshes/spot.obj"), "", 800, 450),
                               test::one_object_scene(test::shared_asset("meshes/ogre.obj"), "", 800, 450),
                               test::one_object_scene("procedural:fan:2000", "", 800, 450)};
  const float angles[] = {17.0f, 46.0f, 71.0f, 33.0f, 20.0f};  // a different view of each (the fan faces us)
  float angle = 0.0f;
  for (size_t i = 0; i < scenes.size(); ++i) {
    const LoadedScene loaded = load_scene(scenes[i]);
    angle = angles[i];
    for (const char* name : {"fixed4", "fixed8", "fixed12", "fixed16"}) {
      const WatertightCounts c = count_cracks(loaded, angle, *parse_numeric(name));
      EXPECT_GT(c.shared_edges, 0u) << scenes[i].objects[0].mesh;
      EXPECT_EQ(c.holes, 0u) << scenes[i].objects[0].mesh << " " << name << " " << angle;
      EXPECT_EQ(c.double_hits, 0u) << scenes[i].objects[0].mesh << " " << name << " " << angle;
    }
  }
  // The count can fail: the seed's float32 stepping cracks the same fan.
  const WatertightCounts f = count_cracks(load_scene(scenes.back()), angle, *parse_numeric("float32-incremental"));
  EXPECT_GT(f.holes + f.double_hits, 0u);
}

}  // namespace
}  // namespace ro
