// raster compare: synthetic pairs with known differences are classed and counted exactly, and
// the command's exit status tells "differs" (1) from "broke" (2).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "count_check.h"
#include "diff.h"
#include "errors.h"
#include "image_io.h"
#include "scene_set.h"
#include "test_support.h"

namespace ro {
namespace {

constexpr int W = 64, H = 48;
constexpr std::uint32_t GREY = 0xff808080u;

// Left half covered by triangle 7 of object 0 (texel = x), right half empty.
FrameData base_frame() {
  FrameData f{W, H, std::vector<std::uint32_t>(W * H, 0xff000000u), std::vector<float>(W * H, 1.0f),
              std::vector<std::int64_t>(W * H, -1), std::vector<std::int64_t>(W * H, -1)};
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W / 2; ++x) {
      const size_t i = size_t(y) * W + x;
      f.colour[i] = GREY, f.depth[i] = 0.5f, f.winner[i] = 7, f.texel[i] = x;
    }
  return f;
}

size_t count(const PairDiff& d, DiffClass c) { return d.per_class[int(c)].pixels; }

// Counts are checked where coverage must be exact: a triangle clipped on one backend and culled
// outside on the other changes no pixel, but is a disagreement all the same.
TEST(CompareCounts, DifferingCountsFailOnlyWhereCoverageMustBeExact) {
  RenderStats a, b;
  a.triangles = b.triangles = 10;
  a.clipped_guard_band = b.clipped_guard_band = 2;
  EXPECT_TRUE(count_failures(a, b, strict_thresholds()).empty());
  b.culled_outside = 1;
  const std::vector<std::string> f = count_failures(a, b, strict_thresholds());
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0].find("0/0/0/2/0 vs 0/0/1/2/0"), std::string::npos) << f[0];
  EXPECT_EQ(count_failures(a, b, default_thresholds()).size(), 1u);  // coverage=0 there too
  Thresholds loose = default_thresholds();
  loose.per_class[int(DiffClass::coverage)].pixels = 5;
  EXPECT_TRUE(count_failures(a, b, loose).empty());
}

TEST(CompareClasses, IdenticalInputsReportZero) {
  const PairDiff d = compare_frames(base_frame(), base_frame());
  EXPECT_EQ(d.differing(), 0u);
  for (int c = 1; c < DIFF_CLASS_COUNT; ++c) EXPECT_EQ(d.per_class[c].pixels, 0u);
  EXPECT_EQ(d.per_class[0].pixels, size_t(W * H));
  EXPECT_TRUE(std::isinf(d.all.psnr_db));
  EXPECT_EQ(d.depth_differing, 0u);
}

TEST(CompareClasses, OneChannelByOneLsbIsShading1Lsb) {
  // Tricky: the smallest possible difference, in one channel of one pixel, same winner: it must
  // be found, located, and not be mistaken for a larger one.
  FrameData b = base_frame();
  b.colour[size_t(5) * W + 3] = 0xff808180u;  // green 0x80 -> 0x81
  const PairDiff d = compare_frames(base_frame(), b);
  EXPECT_EQ(d.differing(), 1u);
  EXPECT_EQ(count(d, DiffClass::shading_1lsb), 1u);
  EXPECT_EQ(count(d, DiffClass::shading_more), 0u);
  const DiffStats& s = d.per_class[int(DiffClass::shading_1lsb)];
  EXPECT_EQ(s.max_abs[0], 0);
  EXPECT_EQ(s.max_abs[1], 1);
  EXPECT_EQ(s.max_at[1][0], 3);
  EXPECT_EQ(s.max_at[1][1], 5);
  EXPECT_NEAR(s.mean_abs, 1.0 / 3.0, 1e-12);
  // Whole frame: MSE = 1 / (3 * W * H).
  EXPECT_NEAR(d.all.psnr_db, 10.0 * std::log10(255.0 * 255.0 * 3.0 * W * H), 1e-9);
}

TEST(CompareClasses, OnePixelLargeDifferenceIsShadingMore) {
  FrameData b = base_frame();
  b.colour[size_t(10) * W + 10] = 0xff80ff80u;
  const PairDiff d = compare_frames(base_frame(), b);
  EXPECT_EQ(d.differing(), 1u);
  EXPECT_EQ(count(d, DiffClass::shading_more), 1u);
  EXPECT_EQ(d.per_class[int(DiffClass::shading_more)].max_abs[1], 0x7f);
  EXPECT_EQ(d.magnitude[size_t(10) * W + 10], 0x7f);
}

TEST(CompareClasses, EdgeShiftedByOnePixelIsCoverage) {
  // Tricky: a whole column changes, but only coverage does: the column is covered by the test
  // alone, and no pixel of the shared area may be counted as anything else.
  FrameData b = base_frame();
  for (int y = 0; y < H; ++y) {
    const size_t i = size_t(y) * W + W / 2;
    b.colour[i] = GREY, b.depth[i] = 0.5f, b.winner[i] = 7, b.texel[i] = W / 2;
  }
  const PairDiff d = compare_frames(base_frame(), b);
  EXPECT_EQ(count(d, DiffClass::coverage), size_t(H));
  EXPECT_EQ(d.differing(), size_t(H));
  EXPECT_EQ(d.depth_differing, size_t(H));
  EXPECT_NEAR(d.per_class[int(DiffClass::coverage)].percent, 100.0 / W, 1e-9);
}

TEST(CompareClasses, SwappedWinnerIsVisibilityEvenWithEqualColour) {
  // Tricky: the winner differs but the colour happens to be equal; a colour-only comparison
  // would see nothing, yet it is a rasterizer disagreement.
  FrameData b = base_frame();
  b.winner[size_t(20) * W + 4] = (std::int64_t(1) << 32) | 7;  // same triangle index, other object
  b.winner[size_t(21) * W + 4] = 8;
  b.colour[size_t(21) * W + 4] = 0xff404040u;
  const PairDiff d = compare_frames(base_frame(), b);
  EXPECT_EQ(count(d, DiffClass::visibility), 2u);
  EXPECT_EQ(d.differing(), 2u);
  ASSERT_EQ(d.examples.size(), 2u);
  EXPECT_EQ(d.examples[0].winner[1], (std::int64_t(1) << 32) | 7);
}

TEST(CompareClasses, TexelBoundaryFlipIsTexel) {
  // Tricky: same winner and a neighbouring texel: the colour jump can be large, but the cause is
  // the texel choice at a boundary, not shading.
  FrameData b = base_frame();
  const size_t i = size_t(30) * W + 9;
  b.texel[i] = 10;
  b.colour[i] = 0xff202020u;
  const PairDiff d = compare_frames(base_frame(), b);
  EXPECT_EQ(count(d, DiffClass::texel), 1u);
  EXPECT_EQ(d.differing(), 1u);
}

TEST(CompareClasses, WithoutIdBuffersOnlyColourIsCompared) {
  FrameData a = base_frame(), b = base_frame();
  a.winner.clear(), b.winner.clear(), a.texel.clear(), b.texel.clear();
  b.colour[W - 1] = 0xff000001u;  // a background pixel, 1 LSB of red
  const PairDiff d = compare_frames(a, b);
  EXPECT_FALSE(d.has_winners);
  EXPECT_EQ(count(d, DiffClass::shading_1lsb), 1u);
}

TEST(CompareThresholds, ParseAndApply) {
  EXPECT_EQ(*parse_threshold("t", "12").pixels, 12.0);
  EXPECT_EQ(*parse_threshold("t", "0.5%").percent, 0.5);
  EXPECT_THROW(parse_threshold("t", "-1"), InputError);
  EXPECT_THROW(parse_threshold("t", "lots"), InputError);
  EXPECT_THROW(parse_class("t", "shade"), InputError);
  DiffStats s;
  s.pixels = 3, s.percent = 0.2;
  EXPECT_TRUE(parse_threshold("t", "3").allows(s));
  EXPECT_FALSE(parse_threshold("t", "2").allows(s));
  EXPECT_FALSE(parse_threshold("t", "0.1%").allows(s));
  const Thresholds d = default_thresholds();
  EXPECT_EQ(*d.per_class[int(DiffClass::coverage)].pixels, 0.0);
  EXPECT_EQ(*d.per_class[int(DiffClass::visibility)].pixels, 0.0);
}

// Files for the command-line tests: a PNG and its depth and id PFMs.
void write_frame(const std::filesystem::path& dir, const std::string& name, const FrameData& f) {
  std::vector<float> ids(size_t(W) * H * 3, -1.0f);
  for (size_t i = 0; i < f.winner.size(); ++i)
    if (f.winner[i] >= 0) ids[3 * i] = float(f.winner[i] >> 32), ids[3 * i + 1] = float(f.winner[i] & 0xffffffff),
                          ids[3 * i + 2] = float(f.texel[i]);
  write_files_atomically({{(dir / (name + ".png")).string(), encode_png(W, H, f.colour)},
                          {(dir / (name + "_depth.pfm")).string(), encode_pfm(W, H, 1, f.depth)},
                          {(dir / (name + "_id.pfm")).string(), encode_pfm(W, H, 3, ids)}});
}

std::string pair_args(const std::filesystem::path& dir, const std::string& a, const std::string& b) {
  auto p = [&](const std::string& n) { return (dir / n).string(); };
  return "compare " + p(a + ".png") + " " + p(b + ".png") + " --depth-a " + p(a + "_depth.pfm") + " --id-a " +
         p(a + "_id.pfm") + " --depth-b " + p(b + "_depth.pfm") + " --id-b " + p(b + "_id.pfm") + " --out " +
         p("report");
}

TEST(CompareCommand, PairModeExitStatusAndReport) {
  const auto dir = test::temp_dir("compare_pair");
  FrameData shifted = base_frame();
  for (int y = 0; y < H; ++y) {
    const size_t i = size_t(y) * W + W / 2;
    shifted.colour[i] = GREY, shifted.depth[i] = 0.5f, shifted.winner[i] = 7, shifted.texel[i] = W / 2;
  }
  FrameData lsb = base_frame();
  lsb.colour[0] = 0xff808081u;
  write_frame(dir, "a", base_frame());
  write_frame(dir, "shifted", shifted);
  write_frame(dir, "lsb", lsb);

  auto same = test::run_raster(pair_args(dir, "a", "a"));
  EXPECT_EQ(same.status, 0) << same.output;

  auto within = test::run_raster(pair_args(dir, "a", "lsb"));
  EXPECT_EQ(within.status, 0) << "one 1-LSB pixel is within the default 1 %: " << within.output;
  auto strict = test::run_raster(pair_args(dir, "a", "lsb") + " --strict");
  EXPECT_EQ(strict.status, 1) << strict.output;

  auto over = test::run_raster(pair_args(dir, "a", "shifted"));
  EXPECT_EQ(over.status, 1) << over.output;
  EXPECT_NE(over.output.find("coverage: 48 pixels"), std::string::npos) << over.output;
  auto allowed = test::run_raster(pair_args(dir, "a", "shifted") + " --threshold coverage=48");
  EXPECT_EQ(allowed.status, 0) << allowed.output;

  std::ifstream in(dir / "report" / "report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["schema"], "raster-oracle/compare-report");
  EXPECT_EQ(j["version"], 1);
  const auto& c = j["cases"][0];
  EXPECT_EQ(c["classes"]["coverage"]["pixels"], 48);
  EXPECT_EQ(c["passed"], true);
  for (const char* f : {"reference", "test", "heatmap", "mask"})
    EXPECT_TRUE(std::filesystem::exists(dir / "report" / c["files"][f].get<std::string>())) << f;
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / "index.html"));
}

TEST(CompareCommand, BrokenInputsExitTwo) {
  // Tricky: each of these must be "broke" (2), never "differs" (1) nor a crash.
  const auto dir = test::temp_dir("compare_broken");
  write_frame(dir, "a", base_frame());
  // A PNG of another size.
  write_files_atomically({{(dir / "small.png").string(), encode_png(8, 8, std::vector<std::uint32_t>(64, GREY))}});
  // A truncated PFM: the header and half the data.
  {
    std::ifstream in(dir / "a_depth.pfm", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir / "cut.pfm", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  std::ofstream(dir / "junk.png") << "not a png";
  // A scene set whose second scene has a malformed size: rejected when the set is read, before
  // the first scene's case is rendered and written.
  std::ofstream(dir / "bad_size.json") << R"({"modes": ["depth"], "size": "64x36", "scenes": [)"
                                       << R"({"name": "fine"}, {"name": "typo", "size": "64x"}]})";
  const std::string a = (dir / "a.png").string();
  const struct { std::string args, expect; } cases[] = {
      {"compare " + a + " " + (dir / "small.png").string(), "differs from"},
      {"compare " + a + " " + (dir / "junk.png").string(), "junk.png"},
      {"compare " + a + " " + (dir / "missing.png").string(), "missing.png"},
      {"compare " + a + " " + a + " --depth-a " + (dir / "cut.pfm").string(), "truncated"},
      {"compare " + a + " " + a + " --id-a " + (dir / "a_depth.pfm").string(), "3-channel"},
      {"compare " + a, "two images"},
      {"compare " + a + " " + a + " --threshold shade=1", "unknown class"},
      {"compare --set " + (dir / "missing.json").string(), "missing.json"},
      {"compare --backends cpu,cpu --set " + (dir / "bad_size.json").string(), "bad_size.json: scenes[1].size"},
      {"compare --backends cpu,warp --set " + test::asset("scenes/sets/default.json"), "warp"},
  };
  for (const auto& c : cases) {
    const auto r = test::run_raster(c.args + " --out " + (dir / "out").string());
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "report.json")) << c.args;
  }
}

TEST(CompareCommand, SceneSetOnOneBackendAgainstItself) {
  // The whole render path of compare, with the CPU against itself: every case must be 0.
  const auto dir = test::temp_dir("compare_set");
  std::ofstream(dir / "set.json") << R"({"modes": ["faceted", "texture-smooth"], "angles": [15], "size": "160x90",
    "scenes": [{"name": "cube", "mesh": "${assets}/meshes/cube.obj"}, {"name": "default"}]})";
  const auto r = test::run_raster("compare --backends cpu,cpu --strict --set " + (dir / "set.json").string() +
                                  " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("4 cases, 0 over the thresholds"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cube/texture-smooth/15"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ro
