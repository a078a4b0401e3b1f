// `raster render` end to end: every output file is written, well-formed, and agrees with the
// others (the same frame's PNG, depth, ids and stats).
#include <gtest/gtest.h>
#include <stb_image.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace ro {
namespace {

struct Pfm {
  int width = 0, height = 0, channels = 0;
  std::vector<float> values;
};

Pfm read_pfm(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  float scale = 0;
  Pfm p;
  in >> magic >> p.width >> p.height >> scale;
  in.get();  // the single whitespace after the header
  p.channels = magic == "PF" ? 3 : 1;
  EXPECT_TRUE(magic == "PF" || magic == "Pf") << path;
  EXPECT_LT(scale, 0.0f) << "little-endian";
  p.values.resize(size_t(p.width) * p.height * p.channels);
  in.read(reinterpret_cast<char*>(p.values.data()), std::streamsize(p.values.size() * sizeof(float)));
  EXPECT_TRUE(in) << "PFM holds all its values: " << path;
  return p;
}

TEST(RenderCommand, WritesConsistentPngDepthIdsAndStats) {
  const auto dir = test::temp_dir("render_command");
  const auto r = test::run_raster("render --backend cpu --mode faceted --size 333x217 --angle 25 --out " +
                                  (dir / "f.png").string() + " --depth-out " + (dir / "d.pfm").string() +
                                  " --id-out " + (dir / "i.pfm").string() + " --stats-json " +
                                  (dir / "s.json").string());
  ASSERT_EQ(r.status, 0) << r.output;
  // The summary line: model, vertices, triangles, culled, mode, time.
  EXPECT_NE(r.output.find("torus_knot: 4369 vertices, 8192 triangles"), std::string::npos) << r.output;

  int w = 0, h = 0, n = 0;
  unsigned char* png = stbi_load((dir / "f.png").c_str(), &w, &h, &n, 3);
  ASSERT_NE(png, nullptr);
  EXPECT_EQ(w, 333);
  EXPECT_EQ(h, 217);

  const Pfm depth = read_pfm(dir / "d.pfm"), ids = read_pfm(dir / "i.pfm");
  ASSERT_EQ(depth.channels, 1);
  ASSERT_EQ(ids.channels, 3);
  ASSERT_EQ(depth.width, 333);
  ASSERT_EQ(ids.height, 217);
  size_t covered = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;  // PFM rows bottom first
      const float object = ids.values[3 * i], triangle = ids.values[3 * i + 1];
      // PNG rows top first: the same pixel is row h-1-y there.
      const unsigned char* rgb = &png[(size_t(h - 1 - y) * w + x) * 3];
      if (object < 0) {
        EXPECT_EQ(triangle, -1.0f);
        EXPECT_EQ(depth.values[i], 1.0f);
        EXPECT_EQ(rgb[0] + rgb[1] + rgb[2], 0) << "background is black";
        continue;
      }
      ++covered;
      EXPECT_EQ(object, 0.0f);
      EXPECT_GE(triangle, 0.0f);
      EXPECT_LT(triangle, 8192.0f);
      EXPECT_EQ(triangle, std::floor(triangle));
      EXPECT_GE(depth.values[i], 0.0f);
      EXPECT_LT(depth.values[i], 1.0f);
    }
  stbi_image_free(png);
  EXPECT_GT(covered, 3000u);

  std::ifstream in(dir / "s.json");
  const nlohmann::json stats = nlohmann::json::parse(in);
  for (const char* key : {"model", "vertices", "triangles", "culled", "mode", "backend", "ms"})
    EXPECT_TRUE(stats.contains(key)) << key;
  EXPECT_EQ(stats["model"], "torus_knot");
  EXPECT_EQ(stats["vertices"], 4369);
  EXPECT_EQ(stats["triangles"], 8192);
  EXPECT_EQ(stats["mode"], "faceted");
  EXPECT_EQ(stats["backend"], "cpu");
  EXPECT_EQ(stats["culled"].get<int>(), stats["culled_back_facing"].get<int>() + stats["culled_degenerate"].get<int>());
  EXPECT_GT(stats["ms"].get<double>(), 0.0);
}

TEST(RenderCommand, AllModesWritesEightImages) {
  const auto dir = test::temp_dir("render_all");
  const auto r = test::run_raster("render --mode all --size 160x90 --out-dir " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (auto name : MODE_NAMES) EXPECT_TRUE(std::filesystem::exists(dir / (std::string(name) + ".png"))) << name;
  EXPECT_NE(r.output.find("torus_knot+cube"), std::string::npos) << "multi-object renders the two-object scene";
}

// --repeat N: the median and minimum of N frames in the summary line and the stats JSON, and the
// same image as one render (on any thread count).
TEST(RenderCommand, RepeatReportsMedianAndMinimumAndWritesTheSameImage) {
  const auto dir = test::temp_dir("render_repeat");
  const std::string common = "render --mode texture-smooth --size 241x133 --angle 70 ";
  const auto once = test::run_raster(common + "--threads 1 --out " + (dir / "once.png").string());
  ASSERT_EQ(once.status, 0) << once.output;
  EXPECT_EQ(once.output.find("median"), std::string::npos) << once.output;
  const auto repeated = test::run_raster(common + "--threads 3 --repeat 5 --out " + (dir / "repeat.png").string() +
                                         " --stats-json " + (dir / "s.json").string());
  ASSERT_EQ(repeated.status, 0) << repeated.output;
  EXPECT_NE(repeated.output.find(" ms min of 5"), std::string::npos) << repeated.output;
  EXPECT_NE(repeated.output.find(" ms median, "), std::string::npos) << repeated.output;
  std::ifstream a(dir / "once.png", std::ios::binary), b(dir / "repeat.png", std::ios::binary);
  const std::string pa{std::istreambuf_iterator<char>(a), {}}, pb{std::istreambuf_iterator<char>(b), {}};
  EXPECT_FALSE(pa.empty());
  EXPECT_TRUE(pa == pb) << "the repeated render's PNG is the single render's";
  std::ifstream in(dir / "s.json");
  const nlohmann::json stats = nlohmann::json::parse(in);
  EXPECT_EQ(stats["repeat"], 5);
  EXPECT_GT(stats["ms_min"].get<double>(), 0.0);
  EXPECT_LE(stats["ms_min"].get<double>(), stats["ms_median"].get<double>());
  EXPECT_NE(test::run_raster(common + "--repeat 0").status, 0);
  EXPECT_NE(test::run_raster(common + "--threads -1").status, 0);
}

TEST(RenderCommand, HelpListsTheOptions) {
  const auto r = test::run_raster("render --help");
  EXPECT_EQ(r.status, 0);
  for (const char* option : {"--backend", "--mode", "--scene", "--mesh", "--texture", "--size", "--angle", "--out",
                             "--depth-out", "--id-out", "--stats-json", "--threads", "--repeat"})
    EXPECT_NE(r.output.find(option), std::string::npos) << option;
}

}  // namespace
}  // namespace ro
