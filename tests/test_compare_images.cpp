// The compare pictures (heatmap, class mask) and the HTML page, on hand-made diffs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "images.h"
#include "magma.h"
#include "pixel_probe.h"
#include "report_html.h"

namespace ro {
namespace {

std::uint32_t rgba(const std::array<std::uint8_t, 3>& c) {
  return std::uint32_t(c[0]) | std::uint32_t(c[1]) << 8 | std::uint32_t(c[2]) << 16 | 0xff000000u;
}
std::uint32_t rgba(int r, int g, int b) { return rgba({std::uint8_t(r), std::uint8_t(g), std::uint8_t(b)}); }

PairDiff blank_diff(int w, int h) {
  PairDiff d;
  d.width = w, d.height = h;
  d.classes.assign(size_t(w) * size_t(h), DiffClass::same);
  d.magnitude.assign(size_t(w) * size_t(h), 0);
  return d;
}

// Frame pixel (x, y), y up, of a picture whose legend strip is below the frame: the strip's rows
// come first in the bottom-first vector.
std::uint32_t frame_pixel(const Image& im, const PairDiff& d, int x, int y) {
  const int legend = im.height - d.height;
  return im.rgba[size_t(legend + y) * size_t(im.width) + size_t(x)];
}

// Tricky: rows are bottom first and the legend rows come before the frame's, so a flipped or
// unshifted row index lands on the wrong pixel; the corner pixels tell them apart.
TEST(Heatmap, MapsZeroAndLargestToTheEndsAtTheRightPixels) {
  PairDiff d = blank_diff(5, 3);
  d.magnitude[0 * 5 + 1] = 37;  // (1, 0): bottom row
  d.magnitude[2 * 5 + 4] = 18;  // (4, 2): top-right corner
  const Image im = heatmap_image(d);
  ASSERT_EQ(im.width, 5);
  ASSERT_GT(im.height, 3);
  ASSERT_EQ(im.rgba.size(), size_t(im.width) * size_t(im.height));
  EXPECT_EQ(frame_pixel(im, d, 1, 0), rgba(MAGMA[255]));
  EXPECT_EQ(frame_pixel(im, d, 0, 0), rgba(MAGMA[0]));
  EXPECT_EQ(frame_pixel(im, d, 4, 0), rgba(MAGMA[0]));
  // Log scale: 255 ln(1 + 18) / ln(1 + 37) = 206.4.
  EXPECT_EQ(frame_pixel(im, d, 4, 2), rgba(MAGMA[206]));
  EXPECT_EQ(frame_pixel(im, d, 1, 2), rgba(MAGMA[0]));
}

// Tricky: the smallest possible difference must still be the top of the map, not entry 1
// (which is indistinguishable from black).
TEST(Heatmap, OneLsbOnlyDiffIsTheTopOfTheMap) {
  PairDiff d = blank_diff(4, 4);
  d.magnitude[1 * 4 + 2] = 1;
  d.magnitude[3 * 4 + 0] = 1;
  const Image im = heatmap_image(d);
  EXPECT_EQ(frame_pixel(im, d, 2, 1), rgba(MAGMA[255]));
  EXPECT_EQ(frame_pixel(im, d, 0, 3), rgba(MAGMA[255]));
  EXPECT_EQ(frame_pixel(im, d, 0, 0), rgba(MAGMA[0]));
}

// Tricky: beside one large difference, 1-LSB noise must not vanish into black (on a linear scale
// 1 of 223 would be magma entry 1); on the log scale it is entry 33, and 2 is brighter than 1.
TEST(Heatmap, SmallDifferencesStayVisibleBesideALargeOne) {
  PairDiff d = blank_diff(3, 1);
  d.magnitude = {223, 1, 2};
  const Image im = heatmap_image(d);
  EXPECT_EQ(frame_pixel(im, d, 0, 0), rgba(MAGMA[255]));
  EXPECT_EQ(frame_pixel(im, d, 1, 0), rgba(MAGMA[33]));
  EXPECT_EQ(frame_pixel(im, d, 2, 0), rgba(MAGMA[52]));  // 255 ln 3 / ln 224 = 51.8
}

// Tricky: with no difference the largest magnitude is 0; the scale must not divide by it.
TEST(Heatmap, NoDifferenceIsAllMagmaZero) {
  PairDiff d = blank_diff(3, 2);
  const Image im = heatmap_image(d);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) EXPECT_EQ(frame_pixel(im, d, x, y), rgba(MAGMA[0]));
}

// Tricky: the legend must fit the smallest and the largest frames the tool writes: the width
// stays the frame's, and the strip is at least 24 rows yet a small part of a large frame.
TEST(Heatmap, SizeIsFramePlusLegendFromSmallToLarge) {
  for (auto [w, h] : {std::pair{160, 90}, std::pair{800, 450}, std::pair{1600, 900}}) {
    PairDiff d = blank_diff(w, h);
    d.magnitude[size_t(h / 2) * size_t(w) + size_t(w / 2)] = 200;
    const Image im = heatmap_image(d);
    EXPECT_EQ(im.width, w);
    const int legend = im.height - h;
    EXPECT_GE(legend, 24) << w << "x" << h;
    EXPECT_LE(legend, std::max(24, h / 8)) << w << "x" << h;
    EXPECT_EQ(im.rgba.size(), size_t(im.width) * size_t(im.height));
    // The frame's pixels sit after the strip's rows, unmoved.
    EXPECT_EQ(frame_pixel(im, d, 0, 0), rgba(MAGMA[0]));
    EXPECT_EQ(frame_pixel(im, d, w / 2, h / 2), rgba(MAGMA[255]));
  }
}

// Tricky: a diff whose per-pixel vectors were dropped (after the images were written) must be
// an error, not an out-of-bounds read.
TEST(Heatmap, DroppedPerPixelDataThrows) {
  PairDiff d = blank_diff(3, 2);
  d.magnitude.clear();
  EXPECT_THROW(heatmap_image(d), std::invalid_argument);
}

// Tricky: every class has its own colour, and `same` pixels are the reference darkened per
// channel (a quarter, rounded down), with the legend rows below it not shifting the frame.
TEST(ClassMask, ColoursEachClassAndDarkensSamePixels) {
  PairDiff d = blank_diff(DIFF_CLASS_COUNT, 2);
  FrameData ref;
  ref.width = DIFF_CLASS_COUNT, ref.height = 2;
  ref.colour.assign(size_t(DIFF_CLASS_COUNT) * 2, rgba(200, 101, 43));
  for (int c = 0; c < DIFF_CLASS_COUNT; ++c) d.classes[size_t(DIFF_CLASS_COUNT + c)] = DiffClass(c);  // top row
  const Image im = class_mask_image(d, ref, {});
  ASSERT_EQ(im.width, DIFF_CLASS_COUNT);
  ASSERT_GT(im.height, 2);
  EXPECT_EQ(frame_pixel(im, d, 0, 1), rgba(50, 25, 10));  // same
  for (int c = 1; c < DIFF_CLASS_COUNT; ++c)
    EXPECT_EQ(frame_pixel(im, d, c, 1), rgba(CLASS_COLOURS[size_t(c)])) << DIFF_CLASS_NAMES[size_t(c)];
  for (int x = 0; x < DIFF_CLASS_COUNT; ++x) EXPECT_EQ(frame_pixel(im, d, x, 0), rgba(50, 25, 10));
}

// Tricky: with verdicts an error and an allowed pixel of the same class must not look alike: the
// error bright, the allowed one 40 % of the colour over the darkened reference (per channel,
// rounded); a pixel without a verdict (rule 0) and a mask without verdicts stay bright.
TEST(ClassMask, ErrorsBrightAllowedDimmed) {
  PairDiff d = blank_diff(4, 1);
  d.classes = {DiffClass::coverage, DiffClass::coverage, DiffClass::shading_1lsb, DiffClass::same};
  FrameData ref;
  ref.width = 4, ref.height = 1;
  ref.colour.assign(4, rgba(200, 101, 43));  // darkened: (50, 25, 10)
  const std::vector<std::uint8_t> rule_at = {std::uint8_t(int(RuleId::coverage_outside) + 1),
                                             std::uint8_t(int(RuleId::coverage_snapping) + 1), 0, 0};
  ASSERT_FALSE(rule(RuleId::coverage_outside).allows);
  ASSERT_TRUE(rule(RuleId::coverage_snapping).allows);
  const Image im = class_mask_image(d, ref, rule_at);
  const auto& red = CLASS_COLOURS[size_t(DiffClass::coverage)];  // (255, 48, 48)
  EXPECT_EQ(frame_pixel(im, d, 0, 0), rgba(red));                 // error: bright
  EXPECT_EQ(frame_pixel(im, d, 1, 0), rgba(132, 34, 25));        // (2 * 255 + 3 * 50 + 2) / 5, ...
  EXPECT_NE(frame_pixel(im, d, 0, 0), frame_pixel(im, d, 1, 0));
  EXPECT_EQ(frame_pixel(im, d, 2, 0), rgba(CLASS_COLOURS[size_t(DiffClass::shading_1lsb)]));  // no verdict
  EXPECT_EQ(frame_pixel(im, d, 3, 0), rgba(50, 25, 10));                                    // same
  // No verdicts at all (image pairs): every differing pixel bright.
  const Image unjudged = class_mask_image(d, ref, {});
  EXPECT_EQ(frame_pixel(unjudged, d, 1, 0), rgba(red));
  // A rule_at of another size would be read out of bounds.
  EXPECT_THROW(class_mask_image(d, ref, std::vector<std::uint8_t>(3, 0)), std::invalid_argument);
}

// Tricky: a reference of another size would be read out of bounds.
TEST(ClassMask, ReferenceOfAnotherSizeThrows) {
  PairDiff d = blank_diff(4, 4);
  FrameData ref;
  ref.width = 4, ref.height = 3;
  ref.colour.assign(12, 0);
  EXPECT_THROW(class_mask_image(d, ref, {}), std::invalid_argument);
}

CaseReport make_case(const std::string& name, const std::string& dir, bool fail) {
  CaseReport c;
  c.name = name;
  c.diff = blank_diff(2, 2);
  c.diff.all.psnr_db = INFINITY;
  if (fail) c.failures.push_back("coverage: 3 pixels > 0 allowed");
  c.reference_png = dir + "/reference.png";
  c.test_png = dir + "/test.png";
  c.heatmap_png = dir + "/heatmap.png";
  c.mask_png = dir + "/mask.png";
  return c;
}

// Tricky: the failing case comes second in the report but must be listed first; its anchor
// (by report index) tells the rows apart even though the header also names failures.
TEST(IndexHtml, ListsFailuresFirst) {
  RunReport r;
  r.reference_backend = "cpu", r.test_backend = "gpu";
  r.cases = {make_case("cube/faceted/0", "c0", false), make_case("cube/smooth/0", "c1", true),
             make_case("cube/depth/0", "c2", false)};
  const std::string html = index_html(r);
  const size_t c0 = html.find("id=\"case-0\""), c1 = html.find("id=\"case-1\""), c2 = html.find("id=\"case-2\"");
  ASSERT_NE(c0, std::string::npos);
  ASSERT_NE(c1, std::string::npos);
  ASSERT_NE(c2, std::string::npos);
  EXPECT_LT(c1, c0);
  EXPECT_LT(c0, c2);  // passes keep the report's order
  EXPECT_NE(html.find("coverage: 3 pixels &gt; 0 allowed"), std::string::npos);
  EXPECT_NE(html.find(">inf<"), std::string::npos);  // infinite PSNR is written, not "nan" or a huge number
}

// The case's verdicts on the page: its row says "errors E, allowed A", its legend lists each rule
// that occurred with its count and verdict and what the mask shows for it; a case without
// verdicts says why; the script gets the rules by RuleId.
TEST(IndexHtml, ListsEachCaseVerdictsByRule) {
  RunReport r;
  r.reference_backend = "cpu", r.test_backend = "vk-raster";
  CaseReport judged = make_case("cube/faceted/0", "c0", true), unjudged = make_case("pair", "c1", false);
  CaseVerdicts& v = judged.verdicts;
  v.judged = true, v.rules = RuleSet::vulkan, v.errors = 3, v.allowed = 5;
  v.by_rule[size_t(RuleId::coverage_outside)] = 3, v.by_rule[size_t(RuleId::coverage_snapping)] = 5;
  unjudged.verdicts = unjudged_case("image pairs <carry> no geometry");
  r.cases = {judged, unjudged};
  const std::string html = index_html(r);
  const size_t c0 = html.find("id=\"case-0\""), c1 = html.find("id=\"case-1\"");
  ASSERT_NE(c0, std::string::npos);
  ASSERT_NE(c1, std::string::npos);
  const std::string row0 = html.substr(c0, html.find("</tbody>", c0) - c0), row1 = html.substr(c1, html.find("</tbody>", c1) - c1);
  EXPECT_NE(row0.find("errors 3</span>, allowed 5"), std::string::npos) << row0;
  EXPECT_NE(row0.find("<td><code>coverage.outside</code></td><td><span class=\"verdict error\">error</span></td><td>3</td>"
                      "<td><span class=\"mask-chip bright\" style=\"background:rgb(255,48,48)\">bright</span></td>"),
            std::string::npos) << row0;
  EXPECT_NE(row0.find("<td><code>coverage.snapping</code></td><td><span class=\"verdict allowed\">allowed</span></td><td>5</td>"
                      "<td><span class=\"mask-chip dim\" style=\"background:rgb(102,19,19)\">dim</span></td>"),
            std::string::npos) << row0;
  EXPECT_LT(row0.find("coverage.outside"), row0.find("coverage.snapping"));  // errors first
  EXPECT_EQ(row0.find("visibility.depth-tie"), std::string::npos);         // only the rules that occurred
  EXPECT_NE(row0.find("bright: error, dim: allowed"), std::string::npos);  // under the mask
  EXPECT_NE(row1.find("no verdicts: image pairs &lt;carry&gt; no geometry"), std::string::npos) << row1;
  EXPECT_EQ(row1.find("errors 0"), std::string::npos);
  // The script's rule table, by RuleId, and the probe's layout.
  const size_t page = html.find("window.RASTER_PAGE = ");
  ASSERT_NE(page, std::string::npos);
  size_t at = page;
  for (const Rule& rl : all_rules()) {
    at = html.find(std::string("{\"allows\":") + (rl.allows ? "true" : "false") + ",\"figure\":", at);
    ASSERT_NE(at, std::string::npos) << rl.name;
    at = html.find(std::string("\"name\":\"") + rl.name + "\"", at);
    ASSERT_NE(at, std::string::npos) << rl.name;
  }
  EXPECT_NE(html.find("\"pixelBytes\":" + std::to_string(PROBE_PIXEL_BYTES), page), std::string::npos);
}

// Tricky: a case name is user text (scene-set entries); a raw '<' would open a tag.
TEST(IndexHtml, EscapesNames) {
  RunReport r;
  r.reference_backend = "cpu", r.test_backend = "gpu<x>";
  r.cases = {make_case("a<b>&\"c\"", "c0", true)};
  const std::string html = index_html(r);
  EXPECT_EQ(html.find("a<b>"), std::string::npos);
  EXPECT_EQ(html.find("gpu<x>"), std::string::npos);
  EXPECT_NE(html.find("a&lt;b&gt;&amp;&quot;c&quot;"), std::string::npos);
  EXPECT_NE(html.find("gpu&lt;x&gt;"), std::string::npos);
}

// Tricky: the page must link the four images by their relative paths (it opens from disk), and
// a path with a space or '#' must still name the file, percent-encoded.
TEST(IndexHtml, ReferencesTheFourImagePaths) {
  RunReport r;
  r.cases = {make_case("cube/faceted/0", "cases/cube_faceted_0", false), make_case("odd", "a b#1", true)};
  const std::string html = index_html(r);
  for (const char* file : {"reference", "test", "heatmap", "mask"}) {
    const std::string path = std::string("cases/cube_faceted_0/") + file + ".png";
    EXPECT_NE(html.find("src=\"" + path + "\""), std::string::npos) << path;
    EXPECT_NE(html.find("href=\"" + path + "\""), std::string::npos) << path;
    EXPECT_NE(html.find(std::string("src=\"a%20b%231/") + file + ".png\""), std::string::npos) << file;
  }
  // One inline script (report_script.h) and nothing fetched from elsewhere.
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_NE(html.find("<script>"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);
  // The magnifier's data and the toggle's two images are named on the reference thumbnail.
  EXPECT_NE(html.find("data-test-src=\"cases/cube_faceted_0/test.png\""), std::string::npos);
}

}  // namespace
}  // namespace ro
