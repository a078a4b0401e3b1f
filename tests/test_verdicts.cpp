// Verdicts (docs/verdicts.md): deliberate bugs must be errors under the rule that names them,
// and the rules' allowances must hold at their edges. The "test" frames are the cpu's own
// renders of a changed scene, or its frames changed by hand, so each bug is known exactly.
#include <gtest/gtest.h>

#include <algorithm>

#include "diff.h"
#include "frame_data.h"
#include "test_support.h"
#include "numeric_variant.h"
#include "variant_renderer.h"
#include "verdict_input.h"
#include "verdicts.h"

namespace ro {
namespace {

using test::window_units_scene;

CaseVerdicts judge(const LoadedScene& scene, Mode mode, const FrameData& ref, const FrameData& test,
                   const RuleParameters& p = {}, float angle = 0.0f) {
  const PairDiff d = compare_frames(ref, test);
  const FrameGeometry g = build_frame_geometry(scene, mode, angle);
  const CaseVerdicts v = judge_case(d, ref, test, g, RuleSet::vulkan, p);
  EXPECT_EQ(v.errors + v.allowed, d.differing());
  // The per-pixel rule and figure (the mask's and the magnifier's) agree with the listed pixels.
  EXPECT_EQ(v.rule_at.size(), d.classes.size());
  EXPECT_EQ(v.figure_at.size(), d.classes.size());
  for (const PixelVerdict& pv : v.pixels) {
    const size_t i = size_t(pv.y) * size_t(d.width) + size_t(pv.x);
    EXPECT_EQ(v.rule_at[i], int(pv.rule) + 1);
    EXPECT_EQ(v.figure_at[i], float(pv.figure));
  }
  return v;
}

FrameData render(const LoadedScene& s, Mode mode, float angle = 0.0f) { return frame_from_render(render_cpu(s, mode, angle)); }

std::size_t count(const CaseVerdicts& v, RuleId r) { return v.by_rule[size_t(r)]; }

LoadedScene default_at(int w, int h) {
  Scene s = default_scene();
  s.width = w, s.height = h;
  return load_scene(s);
}

// The same frame, every differing pixel judged: nothing differs, nothing judged.
TEST(Verdicts, IdenticalFramesHaveNoVerdicts) {
  const LoadedScene s = default_at(160, 90);
  const FrameData f = render(s, Mode::smooth);
  const CaseVerdicts v = judge(s, Mode::smooth, f, f);
  EXPECT_EQ(v.errors, 0u);
  EXPECT_EQ(v.allowed, 0u);
}

// Every object 1 % larger: silhouettes move by about 1 % of the model's size (~0.5 px at this
// size, 128 subpixels), far beyond the snapping's 1/256 px: coverage errors.
TEST(Verdicts, ScaledByOnePercentIsACoverageError) {
  LoadedScene s = default_at(320, 180);
  const FrameData ref = render(s, Mode::faceted);
  LoadedScene big = s;
  big.objects[0].desc.scale *= 1.01f;
  const FrameData test = render(big, Mode::faceted);
  const CaseVerdicts v = judge(s, Mode::faceted, ref, test);
  EXPECT_GT(count(v, RuleId::coverage_outside), 20u);
  EXPECT_GT(v.errors, v.allowed);
}

// One object pushed back by 1e-3 in window depth (0.004 units along the view, the ortho depth
// range being 4): where the knot and the cube meet, the test's winner is clearly behind.
TEST(Verdicts, DepthBiasIsADepthOrderError) {
  Scene scene = load_scene_file(test::asset("scenes/multi_object.json"));
  scene.width = 320, scene.height = 180;
  const LoadedScene s = load_scene(scene);
  const FrameData ref = render(s, Mode::depth);
  LoadedScene biased = s;
  biased.objects[1].desc.translation.z -= 0.004f;
  const FrameData test = render(biased, Mode::depth);
  const CaseVerdicts v = judge(s, Mode::depth, ref, test);
  EXPECT_GT(count(v, RuleId::visibility_depth_order), 0u);
  EXPECT_EQ(count(v, RuleId::coverage_outside), 0u);  // x and y unchanged: coverage is not what broke
}

// Texture coordinates shifted by half a texel: the sampled texel moves by one wherever the
// coordinate was more than 2^-8 texel from a boundary.
TEST(Verdicts, HalfTexelShiftIsAWrongTexel) {
  const LoadedScene s = default_at(320, 180);
  const FrameData ref = render(s, Mode::texture);
  LoadedScene shifted = s;
  auto mesh = std::make_shared<Mesh>(*s.objects[0].mesh);
  const float half = 0.5f / float(s.objects[0].texture->width);
  for (glm::vec2& uv : mesh->uvs) uv.x += half;
  shifted.objects[0].mesh = mesh;
  const FrameData test = render(shifted, Mode::texture);
  const CaseVerdicts v = judge(s, Mode::texture, ref, test);
  EXPECT_GT(count(v, RuleId::texel_wrong), 100u);
  EXPECT_GT(count(v, RuleId::texel_wrong), 10 * count(v, RuleId::texel_subtexel));
}

// The whole image one row up: every silhouette row moves by a pixel (256 subpixels).
TEST(Verdicts, RowsOffByOneAreCoverageErrors) {
  const LoadedScene s = default_at(160, 90);
  const FrameData ref = render(s, Mode::faceted);
  FrameData test = ref;
  const std::size_t w = std::size_t(ref.width);
  for (std::size_t y = std::size_t(ref.height) - 1; y > 0; --y)
    for (std::size_t x = 0; x < w; ++x) {
      const std::size_t i = y * w + x, below = i - w;
      test.colour[i] = ref.colour[below], test.depth[i] = ref.depth[below], test.winner[i] = ref.winner[below];
      test.texel[i] = ref.texel[below];
    }
  const CaseVerdicts v = judge(s, Mode::faceted, ref, test);
  EXPECT_GT(count(v, RuleId::coverage_outside) + count(v, RuleId::coverage_missed), 20u);
  // Only where a silhouette passes within the snapping of a centre in both rows.
  EXPECT_GT(v.errors, 10 * v.allowed);
}

// An adapter that writes no ids (colour only): each pixel is judged by the colours the
// triangles that can reach it (or the clear colour, where none surely covers it) may give. A
// 4-bit rasterizer is still legal there; a 1 % larger model still is not.
TEST(Verdicts, WithoutIdsColoursAreJudgedByWhatCanBeThere) {
  const LoadedScene s = default_at(320, 180);
  const FrameData ref = render(s, Mode::faceted);
  auto colour_only = [](FrameData f) {
    f.winner.clear(), f.texel.clear(), f.depth.clear();
    return f;
  };
  RenderResult coarse;
  render_cpu_numeric(s, Mode::faceted, 0.0f, *parse_numeric("fixed4"), coarse);
  RuleParameters four;
  four.subpixel_bits = 4;
  const CaseVerdicts legal = judge(s, Mode::faceted, ref, colour_only(frame_from_render(coarse)), four);
  EXPECT_GT(legal.allowed, 0u);
  EXPECT_EQ(legal.errors, 0u);
  LoadedScene big = s;
  big.objects[0].desc.scale *= 1.01f;
  const CaseVerdicts scaled = judge(s, Mode::faceted, ref, colour_only(render(big, Mode::faceted)));
  EXPECT_GT(count(scaled, RuleId::shading_beyond), 20u);
}

// A grid of squares, each cut by its diagonal, every vertex on a pixel centre, so the shared
// diagonals and the shared square sides run through pixel centres: exact ties that the snapping
// cannot move. A rasterizer that gives every edge to neither side (the top-left rule turned into
// "strictly inside") leaves holes along every shared edge.
LoadedScene tie_grid(int n, int cell) {
  std::vector<std::array<glm::vec3, 3>> tris;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x0 = 4.5f + float(i * cell), y0 = 4.5f + float(j * cell), x1 = x0 + float(cell), y1 = y0 + float(cell);
      tris.push_back({glm::vec3(x0, y0, 0), glm::vec3(x1, y0, 0), glm::vec3(x1, y1, 0)});
      tris.push_back({glm::vec3(x0, y0, 0), glm::vec3(x1, y1, 0), glm::vec3(x0, y1, 0)});
    }
  return window_units_scene(tris, 2 * 4 + n * cell + 1, 2 * 4 + n * cell + 1);
}

TEST(Verdicts, EdgesGivenToNeitherSideAreHoles) {
  const LoadedScene s = tie_grid(4, 8);
  const FrameData ref = render(s, Mode::depth);
  FrameData test = ref;
  // Remove every covered pixel whose centre lies on a grid line or a diagonal (interior edges).
  std::size_t removed = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      const int gx = x - 4, gy = y - 4;
      if (gx <= 0 || gy <= 0 || gx >= 32 || gy >= 32) continue;  // the grid's outline: not shared
      if (gx % 8 != 0 && gy % 8 != 0 && gx % 8 != gy % 8) continue;
      const std::size_t i = std::size_t(y) * std::size_t(ref.width) + std::size_t(x);
      test.colour[i] = 0xff000000u, test.winner[i] = -1, test.depth[i] = 1.0f, test.texel[i] = -1;
      ++removed;
    }
  const CaseVerdicts v = judge(s, Mode::depth, ref, test);
  ASSERT_GT(removed, 100u);
  // Pixels on a diagonal or a side away from the vertices are holes; at a grid vertex more than
  // two triangles meet, where the pair rule does not reach (docs/verdicts.md): at most those.
  EXPECT_GE(count(v, RuleId::coverage_hole), removed - 3 * 3);
  EXPECT_EQ(count(v, RuleId::coverage_missed), 0u);  // every removed pixel is an exact tie
}

// The same ties given consistently to the other side (the top-left rule mirrored, still one
// owner per shared edge) is what Vulkan allows: any tie rule, consistent. Drawn here as the
// grid mirrored in x and y twice (an exact mapping of the grid onto itself with the ties' owners
// swapped) is not available from the cpu, so the mirrored owners are set by hand on the diagonals.
TEST(Verdicts, TiesGivenToTheOtherSideAreAllowed) {
  const LoadedScene s = tie_grid(2, 8);
  const FrameData ref = render(s, Mode::depth);
  FrameData test = ref;
  std::size_t swapped = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      const int gx = x - 4, gy = y - 4;
      if (gx <= 0 || gy <= 0 || gx >= 16 || gy >= 16 || gx % 8 == 0 || gx % 8 != gy % 8) continue;
      const std::size_t i = std::size_t(y) * std::size_t(ref.width) + std::size_t(x);
      test.winner[i] ^= 1;  // the square's other triangle (2k <-> 2k+1)
      ++swapped;
    }
  const CaseVerdicts v = judge(s, Mode::depth, ref, test);
  ASSERT_GT(swapped, 20u);
  EXPECT_EQ(v.errors, 0u);
  EXPECT_EQ(v.allowed, swapped);
}

}  // namespace
}  // namespace ro
