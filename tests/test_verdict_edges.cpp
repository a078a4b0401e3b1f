// Every allowance of the `vulkan` rules at its edge (docs/verdicts.md): a case exactly at the
// tolerance, one just inside and one just outside, on hand-made geometry whose figures are
// worked out here, independently of the renderers. Each judged pixel is the one pixel the
// "test" frame changes.
#include <gtest/gtest.h>

#include <cmath>

#include "diff.h"
#include "verdicts.h"

namespace ro {
namespace {

constexpr int W = 32, H = 32;
constexpr double GRID = 1.0 / 256.0;  // one subpixel at 8 bits

FrameData empty_frame() {
  FrameData f;
  f.width = W, f.height = H;
  f.colour.assign(W * H, 0xff000000u), f.depth.assign(W * H, 1.0f), f.winner.assign(W * H, -1), f.texel.assign(W * H, -1);
  return f;
}

GeometryTriangle triangle(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, double z, std::int64_t winner) {
  GeometryTriangle t;
  t.winner = winner;
  t.p[0] = a, t.p[1] = b, t.p[2] = c;
  for (int k = 0; k < 3; ++k) t.q[k] = glm::dvec3(k == 0, k == 1, k == 2);
  t.z = glm::dvec3(z);
  return t;
}

// The one pixel (x, y) differs between ref and test: its verdict.
PixelVerdict judge_one(const FrameGeometry& g, const FrameData& ref, const FrameData& test, const RuleParameters& p = {}) {
  const PairDiff d = compare_frames(ref, test);
  EXPECT_EQ(d.differing(), 1u);
  const CaseVerdicts v = judge_case(d, ref, test, g, RuleSet::vulkan, p);
  EXPECT_EQ(v.pixels.size(), 1u);
  return v.pixels.empty() ? PixelVerdict{} : v.pixels[0];
}

// A triangle whose left edge is the vertical line x = e (from y 2 to 30), reaching far right:
// the test claims pixel (10, 16), centre x 10.5, which the reference leaves uncovered for any e
// above 10.5. Snapping may move e by one subpixel (1/256) and the viewport's float32 rounding by
// two ulps (2^-19 at 10.5); beyond that the pixel is outside under every snapping.
PixelVerdict left_edge_at(double e) {
  FrameGeometry g;
  g.width = W, g.height = H, g.mode = Mode::faceted;
  g.triangles.push_back(triangle({e, 2.0}, {30.0, 16.0}, {e, 30.0}, 0.5, 0));
  const FrameData ref = empty_frame();
  FrameData test = ref;
  const std::size_t i = 16 * W + 10;
  test.colour[i] = 0xffffffffu, test.winner[i] = 0, test.depth[i] = 0.5f;
  return judge_one(g, ref, test);
}

TEST(VerdictEdges, CoverageSnapping) {
  EXPECT_EQ(left_edge_at(10.5 + GRID).rule, RuleId::coverage_snapping);                 // at the tolerance: rounds onto the centre
  EXPECT_EQ(left_edge_at(10.5 + GRID - GRID / 16).rule, RuleId::coverage_snapping);     // just inside
  EXPECT_EQ(left_edge_at(10.5 + GRID + 0x1p-20).rule, RuleId::coverage_snapping);       // within the two ulps
  const PixelVerdict out = left_edge_at(10.5 + GRID + GRID / 16);                       // just outside
  EXPECT_EQ(out.rule, RuleId::coverage_outside);
  EXPECT_NEAR(out.figure, 1.0, 0.01);  // one subpixel beyond the centre under the best snapping
}

// Two flat squares over the same pixels, `front` at depth 0.5 (drawn first) and `back` at
// 0.5 + gap: the test shows `back` at pixel (10, 10). Flat planes move nothing under snapping;
// each depth may be off by 2 r (r = 2^-24 at 0.5, D32_SFLOAT), so the two overlap up to a gap of
// 4 r = 2^-22.
PixelVerdict behind_by(double gap) {
  FrameGeometry g;
  g.width = W, g.height = H, g.mode = Mode::depth;
  for (int k = 0; k < 2; ++k) {
    const double z = k == 0 ? 0.5 : 0.5 + gap;
    g.triangles.push_back(triangle({2.0, 2.0}, {30.0, 2.0}, {30.0, 30.0}, z, std::int64_t(2 * k)));
    g.triangles.push_back(triangle({2.0, 2.0}, {30.0, 30.0}, {2.0, 30.0}, z, std::int64_t(2 * k + 1)));
  }
  FrameData ref = empty_frame();
  const std::size_t i = 8 * W + 12;  // below the diagonal: triangles 0 and 2
  ref.colour[i] = 0xff808080u, ref.winner[i] = 0, ref.depth[i] = 0.5f;
  FrameData test = ref;
  test.winner[i] = 2, test.depth[i] = float(0.5 + gap);
  return judge_one(g, ref, test);
}

TEST(VerdictEdges, DepthTie) {
  const double r = 0x1p-24;
  EXPECT_EQ(behind_by(4 * r).rule, RuleId::visibility_depth_tie);  // at the tolerance
  EXPECT_EQ(behind_by(3 * r).rule, RuleId::visibility_depth_tie);  // just inside
  const PixelVerdict out = behind_by(5 * r);                       // just outside
  EXPECT_EQ(out.rule, RuleId::visibility_depth_order);
  EXPECT_NEAR(out.figure, 1.0, 1e-9);  // one r beyond the allowance
}

// A faceted triangle of colour 100.25 / 255: the test's byte may be either nearest value of
// anything within float slack of it, 100 or 101; 102 is beyond.
PixelVerdict faceted_byte(int byte) {
  FrameGeometry g;
  g.width = W, g.height = H, g.mode = Mode::faceted;
  GeometryTriangle t = triangle({2.0, 2.0}, {30.0, 2.0}, {16.0, 30.0}, 0.5, 0);
  t.faceted = glm::vec3(float(100.25 / 255.0));
  g.triangles.push_back(t);
  FrameData ref = empty_frame();
  const std::size_t i = 10 * W + 16;
  ref.colour[i] = 0xff646464u, ref.winner[i] = 0, ref.depth[i] = 0.5f;  // 100: the contract's rounding
  FrameData test = ref;
  test.colour[i] = 0xff000000u | std::uint32_t(byte) * 0x010101u;
  return judge_one(g, ref, test);
}

TEST(VerdictEdges, ShadingPrecision) {
  EXPECT_EQ(faceted_byte(101).rule, RuleId::shading_precision);  // at the tolerance: the upper nearest value
  const PixelVerdict out = faceted_byte(102);                    // just outside
  EXPECT_EQ(out.rule, RuleId::shading_beyond);
  EXPECT_EQ(out.figure, 1.0);  // one LSB beyond
  EXPECT_EQ(faceted_byte(99).rule, RuleId::shading_beyond);
}

// A square textured by a 16-texel-wide texture whose coordinate u W is `c` at the judged pixel's
// centre and changes by 1/64 texel a pixel, so snapping (1/256 px) moves it by 2^-14 texel only.
// With 8 sub-texel bits, rounding either way to 1/256 texel moves c across a texel boundary only
// from within 1/256 below it (plus those 2^-14).
PixelVerdict texel_at_coordinate(double c, int test_texel) {
  static Texture tex = [] {
    Texture t;
    t.width = 16, t.height = 1;
    t.rgb.assign(16 * 3, 0);
    for (int s = 0; s < 16; ++s) t.rgb[size_t(3 * s)] = std::uint8_t(16 * s);
    return t;
  }();
  FrameGeometry g;
  g.width = W, g.height = H, g.mode = Mode::texture;
  // u constant in y, and u W = c at x 10.5: u = (c + (x - 10.5) / 64) / 16.
  for (int k = 0; k < 2; ++k) {
    GeometryTriangle t = k == 0 ? triangle({2.0, 2.0}, {30.0, 2.0}, {30.0, 30.0}, 0.5, 0) : triangle({2.0, 2.0}, {30.0, 30.0}, {2.0, 30.0}, 0.5, 1);
    for (int v = 0; v < 3; ++v) t.uv[v] = glm::vec2(float((c + (t.p[v].x - 10.5) / 64.0) / 16.0), 0.5f);
    t.texture = &tex;
    g.triangles.push_back(t);
  }
  FrameData ref = empty_frame();
  const std::size_t i = 5 * W + 10;  // below the diagonal: triangle 0
  const int s = int(std::floor(c));
  ref.winner[i] = 0, ref.depth[i] = 0.5f, ref.texel[i] = s, ref.colour[i] = 0xff000000u | std::uint32_t(16 * s);
  FrameData test = ref;
  test.texel[i] = test_texel, test.colour[i] = 0xff000000u | std::uint32_t(16 * test_texel);
  return judge_one(g, ref, test);
}

TEST(VerdictEdges, TexelSubtexel) {
  const double q = 1.0 / 256.0;
  EXPECT_EQ(texel_at_coordinate(6.0 - q, 6).rule, RuleId::texel_subtexel);      // at the tolerance: rounds up onto 6
  EXPECT_EQ(texel_at_coordinate(6.0 - q / 2, 6).rule, RuleId::texel_subtexel);  // just inside
  const PixelVerdict out = texel_at_coordinate(6.0 - 2 * q, 6);                 // just outside
  EXPECT_EQ(out.rule, RuleId::texel_wrong);
  EXPECT_EQ(out.figure, 1.0);
  EXPECT_EQ(texel_at_coordinate(5.0 + q / 2, 4).rule, RuleId::texel_wrong);     // above a boundary: never the texel below
}

// A horizontal outline from (4.5, 10.5) to (28.5, 10.5) (ends at pixel centres, far from any
// pixel boundary, so snapping keeps their pixels): its diamond-exit pixels are row 10.
// A lit pixel one row off deviates by one unit (allowed, figure 1 - 1/2 from the line's reach),
// two rows off by two (an error, figure 1.5).
PixelVerdict lit_row(int y) {
  FrameGeometry g;
  g.width = W, g.height = H, g.mode = Mode::wireframe;
  g.segments.push_back({0, {4.5, 10.5}, {28.5, 10.5}, 0xffffffffu});
  FrameData ref = empty_frame();
  FrameData test = ref;
  const std::size_t i = std::size_t(y) * W + 16;
  test.colour[i] = 0xffffffffu, test.winner[i] = 0;
  return judge_one(g, ref, test);
}

TEST(VerdictEdges, LineDeviation) {
  EXPECT_EQ(lit_row(10).rule, RuleId::line_deviation);  // on the line
  const PixelVerdict one = lit_row(11);                  // one unit: at the tolerance
  EXPECT_EQ(one.rule, RuleId::line_deviation);
  EXPECT_DOUBLE_EQ(one.figure, 0.5);
  const PixelVerdict out = lit_row(12);                  // two units: beyond
  EXPECT_EQ(out.rule, RuleId::line_stray);
  EXPECT_DOUBLE_EQ(out.figure, 1.5);
}

// An end: the segment's last pixel is 28; column 29 is one unit past it (allowed), 30 is not.
TEST(VerdictEdges, LineEnds) {
  FrameGeometry g;
  g.width = W, g.height = H, g.mode = Mode::wireframe;
  g.segments.push_back({0, {4.5, 10.5}, {28.5, 10.5}, 0xffffffffu});
  for (int x : {29, 30}) {
    FrameData ref = empty_frame(), test = ref;
    const std::size_t i = 10 * W + std::size_t(x);
    test.colour[i] = 0xffffffffu, test.winner[i] = 0;
    EXPECT_EQ(judge_one(g, ref, test).rule, x == 29 ? RuleId::line_deviation : RuleId::line_stray) << x;
  }
}

}  // namespace
}  // namespace ro
