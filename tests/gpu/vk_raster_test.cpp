// vk-raster (the driver's own rasterizer) against the cpu reference, every differing pixel
// judged under the Vulkan rules (docs/verdicts.md) with no error; the top-left mapping on
// hand-made triangles whose edges run through pixel centres; and a deliberately wrong mapping
// (y not flipped) that compare must catch.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <span>
#include <cstdio>
#include <memory>

#include "diff.h"
#include "frame_data.h"
#include "renderer.h"
#include "scene.h"
#include "../test_support.h"
#include "verdict_input.h"
#include "verdicts.h"
#include "vk_raster.h"

namespace ro::test {
namespace {

VkRasterRenderer& vk() {
  static std::unique_ptr<VkRasterRenderer> renderer = [] {
    VkRasterOptions options;
    options.validation = true;
    return std::make_unique<VkRasterRenderer>(options);
  }();
  return *renderer;
}

PairDiff classify(const RenderResult& cpu, const RenderResult& test) {
  return compare_frames(frame_from_render(cpu), frame_from_render(test));
}

std::size_t pixels_of(const PairDiff& d, DiffClass c) { return d.per_class[int(c)].pixels; }

// Every differing pixel judged under the Vulkan rules with the driver's own precision
// (docs/verdicts.md): none may be an error. No limits measured on the driver under test.
void expect_no_errors(const LoadedScene& scene, Mode mode, float angle) {
  const RenderResult cpu = render_cpu(scene, mode, angle);
  const RenderResult v = vk().render(scene, mode, angle);
  const FrameData a = frame_from_render(cpu), b = frame_from_render(v);
  const PairDiff d = compare_frames(a, b);
  RuleParameters p;
  p.subpixel_bits = int(vk().sub_pixel_precision_bits()), p.subtexel_bits = int(vk().sub_texel_precision_bits());
  const CaseVerdicts verdicts = judge_case(d, a, b, build_frame_geometry(scene, mode, angle), RuleSet::vulkan, p);
  const std::string what = cpu.stats.model + " " + std::string(mode_name(mode)) + " at " + std::to_string(angle);
  EXPECT_TRUE(cpu.stats.same_counts(v.stats)) << what << ": " << cpu.stats.counts() << " vs " << v.stats.counts();
  EXPECT_EQ(verdicts.errors, 0u) << what << ": " << verdicts.summary(d.differing());
  EXPECT_EQ(verdicts.errors + verdicts.allowed, d.differing()) << what;
  EXPECT_EQ(v.stats.backend, "vk-raster");
  EXPECT_EQ(v.objects.size(), cpu.objects.size());
}

Scene with_mesh(const std::string& mesh, const std::string& texture = "") {
  Scene s = default_scene();
  s.objects[0].mesh = mesh;
  s.objects[0].texture = texture;
  return s;
}

const std::pair<const char*, std::function<Scene()>> SCENES[] = {
    {"default", [] { return default_scene(); }},
    {"cube", [] { return with_mesh(asset_dir() + "/meshes/cube.obj", asset_dir() + "/textures/checker.tex"); }},
    {"multi_object", [] { return load_scene_file(multi_object_scene_path()); }},
    {"ogre", [] { return with_mesh(shared_asset_dir() + "/meshes/ogre.obj", shared_asset_dir() + "/textures/ogre.png"); }},
};

class VkRasterAgreement : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(VkRasterAgreement, NoErrorUnderTheVulkanRules) {
  Scene scene = SCENES[std::get<0>(GetParam())].second();
  const Mode mode = static_cast<Mode>(std::get<1>(GetParam()));
  const struct { int w, h; float angle; } VIEWS[] = {{333, 217, 0.0f}, {160, 90, 37.5f}};
  // Under the sanitizers the last view only (test_support.h, SANITIZED).
  for (const auto& v : std::span(VIEWS).subspan(test::SANITIZED ? std::size(VIEWS) - 1 : 0)) {
    scene.width = v.w, scene.height = v.h;
    expect_no_errors(load_scene(scene), mode, v.angle);
  }
}

std::string case_name(const ::testing::TestParamInfo<std::tuple<int, int>>& info) {
  std::string mode(mode_name(static_cast<Mode>(std::get<1>(info.param))));
  for (char& ch : mode)
    if (ch == '-') ch = '_';
  return std::string(SCENES[std::get<0>(info.param)].first) + "_" + mode;
}

INSTANTIATE_TEST_SUITE_P(Scenes, VkRasterAgreement,
                         ::testing::Combine(::testing::Range(0, int(std::size(SCENES))), ::testing::Range(0, MODE_COUNT)),
                         case_name);

// ---- The top-left mapping ----------------------------------------------------------------
constexpr int SIDE = 64;

// A 64x64 frame whose camera maps model units to pixels (as gpu_edge_cases_test.cpp), one
// object of the given counter-clockwise triangles, triangle i at model z = dz * i (larger z is
// nearer), so that where a centre were covered twice the later or the earlier would win.
LoadedScene hand_scene(const std::vector<std::array<glm::vec2, 3>>& tris, float dz) {
  std::vector<std::array<glm::vec3, 3>> placed;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const float z = dz * float(i);
    placed.push_back({glm::vec3(tris[i][0], z), glm::vec3(tris[i][1], z), glm::vec3(tris[i][2], z)});
  }
  return test::window_units_scene(placed, SIDE, SIDE, true);
}

// The square [8.5, 40.5]^2 cut into four quadrants at x = 24.5 and y = 24.5, each split by its
// diagonal: the shared vertical and horizontal edges and the outer edges all run through pixel
// centres, so every centre on them is decided by the top-left rule alone. Triangles 0-3 are the
// lower quadrants (y < 24.5): 0, 1 left, 2, 3 right; 4-7 the upper ones, 4, 5 left, 6, 7 right.
std::vector<std::array<glm::vec2, 3>> quadrants() {
  std::vector<std::array<glm::vec2, 3>> t;
  const float c[3] = {8.5f, 24.5f, 40.5f};
  for (int qy = 0; qy < 2; ++qy)
    for (int qx = 0; qx < 2; ++qx) {
      const glm::vec2 p0(c[qx], c[qy]), p1(c[qx + 1], c[qy]), p2(c[qx + 1], c[qy + 1]), p3(c[qx], c[qy + 1]);
      t.push_back({p0, p1, p2});
      t.push_back({p0, p2, p3});
    }
  return t;
}

// Contract (DESIGN.md): y up; a left edge (runs downwards) and a top edge (horizontal, interior
// below) own their centres. So the centres covered are x + 0.5 in [8.5, 40.5), y + 0.5 in
// (8.5, 40.5]; column x = 24 (centres on the vertical shared edge) goes to the right quadrants,
// whose left edge it is, and row y = 24 to the lower quadrants, whose top edge it is.
void expect_contract_owners(const Framebuffer& fb, const std::string& what) {
  std::size_t wrong = 0;
  for (int y = 0; y < SIDE; ++y)
    for (int x = 0; x < SIDE; ++x) {
      const std::uint32_t id = fb.id[fb.index(x, y)];
      const bool inside = x >= 8 && x <= 39 && y >= 9 && y <= 40;
      bool ok = inside ? id != ID_NONE : id == ID_NONE;
      if (ok && x == 24 && inside) ok = id % 4 >= 2;  // a right quadrant
      if (ok && y == 24 && inside) ok = id < 4;       // a lower quadrant
      if (!ok && wrong++ < 5) ADD_FAILURE() << what << ": pixel (" << x << "," << y << ") has triangle " << id;
    }
  EXPECT_EQ(wrong, 0u) << what;
}

TEST(VkRasterMapping, TopLeftRuleLandsOnTheContracts) {
  for (float dz : {0.01f, -0.01f}) {  // later nearer, then earlier nearer: a double cover would show
    const LoadedScene s = hand_scene(quadrants(), dz);
    const RenderResult cpu = render_cpu(s, Mode::smooth, 0.0f);
    const RenderResult v = vk().render(s, Mode::smooth, 0.0f);
    expect_contract_owners(cpu.framebuffer, "cpu dz " + std::to_string(dz));
    expect_contract_owners(v.framebuffer, "vk-raster dz " + std::to_string(dz));
    const PairDiff d = classify(cpu, v);
    EXPECT_EQ(pixels_of(d, DiffClass::coverage), 0u);
    EXPECT_EQ(pixels_of(d, DiffClass::visibility), 0u);
  }
  EXPECT_EQ(vk().last_flip_corrections(), 0u);  // 64 - y is exact for these y
}

// Without the y flip (front face reversed, rows not reversed) the image is the same except that
// the driver's top-left rule, applied in its y-down frame, lands on the contract's bottom-left:
// the rows on the horizontal edges move. compare must see it as coverage.
TEST(VkRasterMapping, WrongMappingIsCaughtByCompare) {
  VkRasterOptions options;
  options.validation = true;
  options.wrong_mapping_no_flip = true;
  VkRasterRenderer wrong(options);
  const LoadedScene s = hand_scene(quadrants(), 0.01f);
  const RenderResult cpu = render_cpu(s, Mode::smooth, 0.0f);
  const PairDiff d = classify(cpu, wrong.render(s, Mode::smooth, 0.0f));
  // Row 40 (the top edge) is lost and row 8 (the bottom edge) gained: 32 pixels each.
  EXPECT_EQ(pixels_of(d, DiffClass::coverage), 64u);
  EXPECT_GT(pixels_of(d, DiffClass::visibility), 0u);  // row 24 goes to the upper quadrants
}

// The device's subpixel precision, reported (8 on lavapipe, as the contract's).
TEST(VkRasterDevice, ReportsSubPixelPrecisionBits) {
  EXPECT_GE(vk().sub_pixel_precision_bits(), 4u);  // Vulkan's minimum
  ::testing::Test::RecordProperty("subPixelPrecisionBits", int(vk().sub_pixel_precision_bits()));
  EXPECT_NE(vk().describe().find("subPixelPrecisionBits"), std::string::npos);
}

}  // namespace
}  // namespace ro::test
