// The small study CI runs (tests/CMakeLists.txt, study.ci_run: assets/scenes/sets/study-ci.json
// with --keep-images): its report must equal a recount from the images it kept, the fixed-point
// variants must be watertight, and the float variants' cracks must be reported where they exist.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "diff.h"
#include "frame_data.h"

namespace ro {
namespace {

using nlohmann::json;

std::string study_dir() {
  const char* d = std::getenv("RASTER_STUDY_DIR");
  return d ? d : "";
}

json report() {
  std::ifstream in(study_dir() + "/study.json");
  EXPECT_TRUE(in.good()) << "no study.json in " << study_dir() << " (run the study.ci_run test first)";
  return in.good() ? json::parse(in) : json::object();
}

FrameData kept(const std::string& png) {
  const std::string stem = png.substr(0, png.size() - 4);
  return frame_from_files(study_dir() + "/" + png, "", study_dir() + "/" + stem + ".ids.pfm");
}

TEST(Study, ReportEqualsARecountFromTheKeptImages) {
  // Tricky: the study classifies frames in memory; the recount reads the PNG and id PFM it wrote
  // and classifies them again. Any drift between what was rendered and what was reported fails.
  const json r = report();
  size_t runs = 0;
  for (const json& scene : r["scenes"])
    for (const json& c : scene["cases"]) {
      ASSERT_TRUE(c["exact_image"].is_string());
      const FrameData exact = kept(c["exact_image"]);
      for (const json& v : c["variants"])
        for (const json& run : v["runs"]) {
          if (!run["ran"]) continue;
          const PairDiff d = compare_frames(exact, kept(run["image"]));
          for (int k = 1; k < DIFF_CLASS_COUNT; ++k)
            EXPECT_EQ(run["classes"][DIFF_CLASS_NAMES[k]].get<size_t>(), d.per_class[k].pixels)
                << scene["name"] << " " << c["mode"] << " " << v["numeric"] << " " << run["backend"] << " " << DIFF_CLASS_NAMES[k];
          ++runs;
        }
    }
  EXPECT_GE(runs, 27u);  // 3 cases x 9 variants on the cpu, at least
}

TEST(Study, DriverRowIsARecountToo) {
  // vk-raster beside the variants (lavapipe runs it): each case's driver run is classified
  // against exact like a variant, from the image it kept, and it is a point off the front.
  const json r = report();
  ASSERT_TRUE(r["driver"].is_string());
  EXPECT_NE(r["driver"].get<std::string>().find("subPixelPrecisionBits"), std::string::npos);
  size_t runs = 0, points = 0, heatmaps = 0;
  for (const json& scene : r["scenes"]) {
    for (const json& c : scene["cases"]) {
      const json& d = c["driver"];
      if (d["heatmap"].is_string()) heatmaps += std::ifstream(study_dir() + "/" + d["heatmap"].get<std::string>()).good();
      ASSERT_TRUE(d.is_object()) << scene["name"] << " " << c["mode"];
      ASSERT_TRUE(d["ran"].get<bool>()) << d.dump();
      EXPECT_EQ(d["backend"], "vk-raster");
      EXPECT_EQ(d["path"], "the driver's graphics pipeline");
      const PairDiff diff = compare_frames(kept(c["exact_image"]), kept(d["image"]));
      for (int k = 1; k < DIFF_CLASS_COUNT; ++k)
        EXPECT_EQ(d["classes"][DIFF_CLASS_NAMES[k]].get<size_t>(), diff.per_class[k].pixels) << scene["name"] << " " << DIFF_CLASS_NAMES[k];
      ++runs;
    }
    for (const json& p : scene["points"])
      if (p["backend"] == "vk-raster") {
        EXPECT_EQ(p["numeric"], "driver");
        EXPECT_TRUE(p["holes"].is_null());
        EXPECT_FALSE(p["pareto"].get<bool>());
        ++points;
      }
  }
  EXPECT_EQ(runs, 3u);
  EXPECT_EQ(points, r["scenes"].size());
  EXPECT_EQ(heatmaps, r["scenes"].size());  // each scene's worst driver case (both have wrong pixels)
}

TEST(Study, EveryRunNamesItsPath) {
  // The times compare code paths as well as arithmetic where these differ: each row says which.
  const json r = report();
  size_t production = 0, generic = 0;
  for (const json& scene : r["scenes"])
    for (const json& c : scene["cases"])
      for (const json& v : c["variants"])
        for (const json& run : v["runs"]) {
          if (!run["ran"]) continue;
          const std::string path = run["path"];
          EXPECT_FALSE(path.empty());
          if (run["backend"] != "cpu") continue;
          // Every fixed-point variant on the production renderer (the same path, other arithmetic).
          const std::string name = v["numeric"];
          const bool fixed = name.rfind("fixed", 0) == 0 && name != "fixed4-i32";
          EXPECT_EQ(path.rfind(fixed ? "production renderer" : "generic variant renderer", 0), 0u) << name << ": " << path;
          (fixed ? production : generic) += 1;
        }
  EXPECT_EQ(production, 3u * 4u);
  EXPECT_EQ(generic, 3u * 6u);  // fixed4-i32, three float variants, homogeneous, exact
}

TEST(Study, FixedPointIsWatertightAndFloatIncrementalCracks) {
  // Every fixed-point variant, whatever its subpixel bits, is watertight on the fans (exact
  // integer edge functions and the top-left rule); float32-incremental, whose edge values drift
  // along a row, leaves holes in the wide fan, and the study says so.
  const json r = report();
  size_t incremental_holes = 0;
  for (const json& scene : r["scenes"])
    for (const json& p : scene["points"]) {
      const std::string n = p["numeric"];
      if (n.rfind("fixed", 0) == 0 && n != "fixed4-i32") {
        EXPECT_EQ(p["holes"].get<size_t>(), 0u) << scene["name"] << " " << n;
        EXPECT_EQ(p["double_hits"].get<size_t>(), 0u) << scene["name"] << " " << n;
      }
      if (n == "exact") {
        EXPECT_EQ(p["wrong"].get<size_t>(), 0u) << "exact against itself";
      }
      if (n == "float32-incremental" && scene["name"] == "fan-small") incremental_holes += p["holes"].get<size_t>();
    }
  EXPECT_GT(incremental_holes, 0u);
}

TEST(Study, WrongPixelsSplitByTheVulkanRules) {
  // Every run's wrong pixels are judged (errors + allowed = wrong); the fixed variants are legal
  // Vulkan parameters (their own subpixel bits), so they have no error, and neither has the
  // driver; float32-incremental's cracks in the wide fan are errors (holes under the rules too).
  const json r = report();
  size_t incremental_errors = 0, runs = 0;
  for (const json& scene : r["scenes"])
    for (const json& c : scene["cases"])
      for (const json& v : c["variants"])
        for (const json& run : v["runs"]) {
          if (!run["ran"].get<bool>()) continue;
          ++runs;
          const json& split = run["vulkan"];
          const std::string n = v["numeric"];
          EXPECT_EQ(split["errors"].get<size_t>() + split["allowed"].get<size_t>(), run["wrong"].get<size_t>()) << n;
          if (n.rfind("fixed", 0) == 0 && n != "fixed4-i32") {
            EXPECT_EQ(split["errors"].get<size_t>(), 0u) << scene["name"] << " " << n;
          }
          if (n == "float32-incremental" && scene["name"] == "fan-small") incremental_errors += split["errors"].get<size_t>();
        }
  for (const json& scene : r["scenes"])
    for (const json& c : scene["cases"])
      if (!c["driver"].is_null() && c["driver"]["ran"].get<bool>()) {
        EXPECT_EQ(c["driver"]["vulkan"]["errors"].get<size_t>(), 0u);
      }
  EXPECT_GT(runs, 0u);
  EXPECT_GT(incremental_errors, 0u);
}

TEST(Study, GpuReportsTheCpusNumbers) {
  // The gpu backend runs its variants bit-identical to the cpu on lavapipe, so
  // their rows must carry the same error; the variants it does not run are reported as not run,
  // with the reason.
  const json r = report();
  size_t compared = 0, skipped = 0;
  for (const json& scene : r["scenes"])
    for (const json& c : scene["cases"])
      for (const json& v : c["variants"]) {
        const json* cpu = nullptr;
        for (const json& run : v["runs"])
          if (run["backend"] == "cpu") cpu = &run;
        for (const json& run : v["runs"]) {
          if (run["backend"] != "gpu") continue;
          if (!run["ran"]) {
            ++skipped;
            EXPECT_FALSE(run["skipped"].get<std::string>().empty());
            continue;
          }
          ASSERT_NE(cpu, nullptr);
          EXPECT_EQ(run["classes"], (*cpu)["classes"]) << scene["name"] << " " << v["numeric"];
          ++compared;
        }
      }
  EXPECT_EQ(compared, 3u * 9u);  // every variant but exact, in each of the 3 cases
  EXPECT_EQ(skipped, 3u);        // exact
}

}  // namespace
}  // namespace ro
