// compare's outputs for CI systems: JUnit XML, report.json read back for --merge, shards, the
// HTML matrix and the magnifier's region. The end-to-end checks (a real run's JUnit against its
// report.json, merged shards against the whole run, the page in Chromium) are in tests/compare/.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "errors.h"
#include "pixel_probe.h"
#include "report_html.h"
#include "report_json.h"
#include "report_junit.h"
#include "report_read.h"
#include "test_support.h"

namespace ro {
namespace {

CaseReport sample_case(const std::string& scene, const std::string& mode, size_t index, size_t coverage) {
  CaseReport c;
  c.index = index;
  c.scene = scene, c.mode = mode, c.angle_deg = 30.0f;
  c.name = scene + "/" + mode + "/30";
  c.diff.width = 4, c.diff.height = 2, c.diff.has_winners = true;
  c.diff.per_class[size_t(DiffClass::coverage)].pixels = coverage;
  c.diff.per_class[size_t(DiffClass::shading_1lsb)].pixels = 2;
  c.diff.per_class[size_t(DiffClass::shading_1lsb)].psnr_db = 48.1;
  c.diff.all.pixels = coverage + 2;
  c.diff.all.max_abs = {255, 1, 0}, c.diff.all.max_at = {{{1, 0}, {2, 1}, {-1, -1}}};
  c.diff.all.psnr_db = INFINITY;
  for (DiffStats& s : c.diff.per_class) s.psnr_db = std::isfinite(s.psnr_db) && s.psnr_db ? s.psnr_db : INFINITY;
  DiffExample e;
  e.x = 1, e.y = 0, e.cls = DiffClass::coverage, e.colour[0] = 0xff0000ffu, e.depth[0] = 0.25f;
  e.winner[0] = (std::int64_t(1) << 32) | 7, e.texel[0] = 12;
  c.diff.examples.push_back(e);
  c.backends = {BackendFigures{"cpu", 10, 2, 1.5}, BackendFigures{"gpu", 10, 2, 2.25}};
  if (coverage) c.failures.push_back("coverage: " + std::to_string(coverage) + " pixels over the limit of 0 pixels");
  c.reference_png = "cases/" + c.name + "/reference.png";
  c.test_png = "cases/" + c.name + "/test.png";
  c.heatmap_png = "cases/" + c.name + "/heatmap.png";
  c.mask_png = "cases/" + c.name + "/mask.png";
  c.probe_js = "cases/" + c.name + "/probe.js";
  return c;
}

RunReport sample_run() {
  RunReport r;
  r.reference_backend = "cpu", r.test_backend = "gpu", r.scene_set = "/sets/ci.json";
  r.shard = {2, 3};
  r.thresholds.per_class[size_t(DiffClass::coverage)].pixels = 0;
  r.thresholds.per_class[size_t(DiffClass::texel)].percent = 0.1;
  r.cases = {sample_case("cube", "faceted", 1, 0), sample_case("ogre <&\"x\x01>", "depth", 4, 3)};
  return r;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("raster_test_compare_ci_" + std::to_string(getpid()) + name);
  std::ofstream(path) << text;
  return path.string();
}

// Tricky: every field of report.json must survive the round trip, including infinite PSNR
// (written as null), absent thresholds, winners packed as object << 32 | triangle, and the shard.
TEST(ReportRead, RoundTripsReportJson) {
  const std::string json = report_json(sample_run());
  const std::string path = write_temp("round.json", json);
  EXPECT_EQ(report_json(read_report_json(path)), json);
  std::filesystem::remove(path);
}

TEST(ReportRead, RefusesOtherFilesWithInputError) {
  const std::string path = write_temp("other.json", R"({"schema": "something-else", "version": 1})");
  EXPECT_THROW(read_report_json(path), InputError);
  const std::string truncated = write_temp("truncated.json", report_json(sample_run()).substr(0, 200));
  EXPECT_THROW(read_report_json(truncated), InputError);
  std::filesystem::remove(path), std::filesystem::remove(truncated);
}

// Tricky: a scene name with markup and a control character must still give well-formed XML.
TEST(Junit, OneTestCasePerCaseAndFailuresWithClassCounts) {
  const std::string x = report_junit(sample_run());
  EXPECT_NE(x.find("<testsuites name=\"raster compare\" tests=\"2\" failures=\"1\""), std::string::npos) << x;
  EXPECT_NE(x.find("<testcase classname=\"ci.cube\" name=\"cube/faceted/30\" time=\"0.004\"/>"), std::string::npos) << x;
  EXPECT_NE(x.find("name=\"ogre &lt;&amp;&quot;x?&gt;/depth/30\""), std::string::npos) << x;
  EXPECT_NE(x.find("message=\"coverage 3, visibility 0, shading_1lsb 2, shading_more 0, texel 0\""), std::string::npos) << x;
  EXPECT_EQ(x.find('\x01'), std::string::npos);
  size_t failures = 0;
  for (size_t at = 0; (at = x.find("<failure ", at)) != std::string::npos; ++at) ++failures;
  EXPECT_EQ(failures, 1u);
}

TEST(Shard, EveryNthCaseFromTheKth) {
  const Shard s{2, 3};
  std::vector<size_t> covered;
  for (size_t i = 0; i < 9; ++i)
    if (s.covers(i)) covered.push_back(i);
  EXPECT_EQ(covered, (std::vector<size_t>{1, 4, 7}));
  EXPECT_TRUE(Shard{}.covers(5));
}

TEST(CompareCommand, BadShardAndMergeAreInputErrors) {
  for (const char* shard : {"0/2", "3/2", "2", "1/0", "a/b", "1/2x"}) {
    const test::CommandResult r = test::run_raster(std::string("compare --backends cpu,cpu --shard ") + shard + " --out /tmp/raster_bad_shard");
    EXPECT_EQ(r.status, 2) << shard << ": " << r.output;
    EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
  }
  const test::CommandResult r = test::run_raster("compare --merge /nonexistent/shard1 --out /tmp/raster_bad_merge");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/shard1/report.json"), std::string::npos) << r.output;
}

// The matrix cell of a scene and mode takes the colour of its worst class and links to its
// failing case; a pair with no differing pixel says "same".
TEST(IndexHtml, MatrixColoursCellsByWorstClass) {
  const std::string html = index_html(sample_run());
  const size_t matrix = html.find("<table class=\"matrix\">");
  ASSERT_NE(matrix, std::string::npos);
  EXPECT_NE(html.find("<td class=\"cell fail\" style=\"background:rgb(255,48,48)\"><a href=\"#case-1\"", matrix), std::string::npos);
  EXPECT_NE(html.find("style=\"background:rgb(64,128,255)\"><a href=\"#case-0\"", matrix), std::string::npos);
}

// Tricky: the region sits around the worst class's first example but stays inside the frame.
TEST(PixelProbe, RegionAroundTheWorstDifferenceInsideTheFrame) {
  const int w = 100, h = 50;
  PairDiff d;
  d.width = w, d.height = h;
  d.classes.assign(size_t(w * h), DiffClass::same);
  d.per_class[size_t(DiffClass::shading_1lsb)].pixels = 1;
  d.per_class[size_t(DiffClass::visibility)].pixels = 1;
  DiffExample lsb, vis;
  lsb.x = 10, lsb.y = 10, lsb.cls = DiffClass::shading_1lsb;
  vis.x = 98, vis.y = 48, vis.cls = DiffClass::visibility;
  d.examples = {lsb, vis};
  FrameData f;
  f.width = w, f.height = h;
  f.colour.assign(size_t(w * h), 0xff000000u);
  const std::string js = probe_script("cases/x/probe.js", d, unjudged_case("none"), f, f);
  EXPECT_EQ(js.rfind("rasterProbe(\"cases/x/probe.js\", ", 0), 0u) << js.substr(0, 60);
  EXPECT_NE(js.find("\"x\":68"), std::string::npos);  // 100 - 32: clamped to the right edge
  EXPECT_NE(js.find("\"y\":18"), std::string::npos);  // 50 - 32
  const size_t data = js.find("\"data\":\"") + 8;
  EXPECT_EQ(js.find('"', data) - data, size_t(PROBE_SIZE * PROBE_SIZE * PROBE_PIXEL_BYTES + 2) / 3 * 4);
}

std::vector<std::uint8_t> unbase64(const std::string& text) {
  static const std::string ALPHABET = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<std::uint8_t> out;
  std::uint32_t bits = 0;
  int n = 0;
  for (char c : text) {
    if (c == '=') break;
    bits = bits << 6 | std::uint32_t(ALPHABET.find(c)), n += 6;
    if (n >= 8) n -= 8, out.push_back(std::uint8_t(bits >> n));
  }
  return out;
}

// The probe's bytes (its "data" decoded) and its region's corner.
struct ProbeData {
  int x = -1, y = -1, w = 0;
  std::vector<std::uint8_t> bytes;
};
ProbeData probe_data(const std::string& js) {
  const nlohmann::json j = nlohmann::json::parse(js.substr(js.find('{'), js.rfind('}') - js.find('{') + 1));
  return {j.at("x").get<int>(), j.at("y").get<int>(), j.at("w").get<int>(), unbase64(j.at("data").get<std::string>())};
}

// Tricky: the rule and figure sit between the class and the two sides; a pixel that is the same,
// or a case without verdicts, carries rule 0 and a NaN figure.
TEST(PixelProbe, CarriesEachPixelsRuleAndFigure) {
  const int w = 8, h = 4;
  PairDiff d;
  d.width = w, d.height = h;
  d.classes.assign(size_t(w * h), DiffClass::same);
  d.classes[2 * w + 3] = DiffClass::coverage, d.classes[1 * w + 5] = DiffClass::coverage;
  d.per_class[size_t(DiffClass::coverage)].pixels = 2;
  CaseVerdicts v;
  v.judged = true, v.rules = RuleSet::vulkan, v.errors = 1, v.allowed = 1;
  v.rule_at.assign(size_t(w * h), 0);
  v.figure_at.assign(size_t(w * h), std::numeric_limits<float>::quiet_NaN());
  v.rule_at[2 * w + 3] = std::uint8_t(int(RuleId::coverage_outside) + 1), v.figure_at[2 * w + 3] = 1.5f;
  v.rule_at[1 * w + 5] = std::uint8_t(int(RuleId::coverage_snapping) + 1), v.figure_at[1 * w + 5] = 0.25f;
  FrameData f;
  f.width = w, f.height = h;
  f.colour.assign(size_t(w * h), 0xff102030u);
  const ProbeData p = probe_data(probe_script("cases/x/probe.js", d, v, f, f));
  ASSERT_EQ(p.x, 0);
  ASSERT_EQ(p.y, 0);
  ASSERT_EQ(p.bytes.size(), size_t(w * h * PROBE_PIXEL_BYTES));
  auto record = [&](int x, int y) { return p.bytes.data() + size_t((y * w + x) * PROBE_PIXEL_BYTES); };
  auto figure = [&](int x, int y) {
    float f32;
    std::memcpy(&f32, record(x, y) + PROBE_FIGURE_OFFSET, 4);
    return f32;
  };
  EXPECT_EQ(record(3, 2)[0], std::uint8_t(DiffClass::coverage));
  EXPECT_EQ(record(3, 2)[PROBE_RULE_OFFSET], int(RuleId::coverage_outside) + 1);
  EXPECT_EQ(figure(3, 2), 1.5f);
  EXPECT_EQ(record(5, 1)[PROBE_RULE_OFFSET], int(RuleId::coverage_snapping) + 1);
  EXPECT_EQ(figure(5, 1), 0.25f);
  EXPECT_EQ(record(0, 0)[PROBE_RULE_OFFSET], 0);
  EXPECT_TRUE(std::isnan(figure(0, 0)));
  EXPECT_EQ(record(3, 2)[PROBE_SIDE_OFFSET], 0x30);  // the reference's red follows the figure
  EXPECT_EQ(record(3, 2)[PROBE_SIDE_OFFSET + PROBE_SIDE_BYTES + 2], 0x10);  // the test's blue
  // Without verdicts: no rule, no figure.
  const ProbeData none = probe_data(probe_script("cases/x/probe.js", d, unjudged_case("none"), f, f));
  EXPECT_EQ(none.bytes[size_t((2 * w + 3) * PROBE_PIXEL_BYTES + PROBE_RULE_OFFSET)], 0);
}

// Tricky: with verdicts the region goes around the worst error, not the worst class: an allowed
// coverage pixel is less worth a look than a shading error far from it.
TEST(PixelProbe, RegionAroundTheWorstError) {
  const int w = 100, h = 50;
  PairDiff d;
  d.width = w, d.height = h;
  d.classes.assign(size_t(w * h), DiffClass::same);
  d.classes[size_t(10 * w + 10)] = DiffClass::coverage, d.classes[size_t(40 * w + 80)] = DiffClass::shading_more;
  d.per_class[size_t(DiffClass::coverage)].pixels = 1, d.per_class[size_t(DiffClass::shading_more)].pixels = 1;
  DiffExample e;
  e.x = 10, e.y = 10, e.cls = DiffClass::coverage;
  d.examples = {e};
  CaseVerdicts v;
  v.judged = true, v.errors = 1, v.allowed = 1;
  v.rule_at.assign(size_t(w * h), 0);
  v.rule_at[size_t(10 * w + 10)] = std::uint8_t(int(RuleId::coverage_snapping) + 1);
  v.rule_at[size_t(40 * w + 80)] = std::uint8_t(int(RuleId::shading_beyond) + 1);
  FrameData f;
  f.width = w, f.height = h;
  f.colour.assign(size_t(w * h), 0xff000000u);
  const ProbeData p = probe_data(probe_script("cases/x/probe.js", d, v, f, f));
  EXPECT_EQ(p.x, 64);  // 80 - 16
  EXPECT_EQ(p.y, 18);  // 40 - 16, clamped to 50 - 32
}

}  // namespace
}  // namespace ro
