// The stiff set's depth cases (docs/numerics.md, "Stiff and extreme cases"): coplanar and 1-ulp-apart surfaces, a model
// through both clipping planes, extreme far/near ratios. Expected values are closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_set.h"
#include "stiff_support.h"

namespace ro {
namespace {

// Which object (index in the scene file) won each pixel of the 64x64 two-square scenes: -1 none.
std::vector<int> winners(const Scene& scene) {
  const RenderResult r = render_cpu(load_scene(scene), Mode::multi_object, 0.0f);
  std::vector<int> out;
  for (std::uint32_t id : r.framebuffer.id) {
    const ObjectRange* o = object_of(r.objects, id);
    out.push_back(o ? o->object_id : -1);
  }
  return out;
}

// Square 0 covers pixels 16..47, square 1 (moved by 8 px) 24..55: the overlap is 24..47.
void expect_overlap_goes_to(const std::vector<int>& w, int object) {
  size_t wrong = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool a = x >= 16 && x < 48 && y >= 16 && y < 48, b = x >= 24 && x < 56 && y >= 24 && y < 56;
      const int expected = a && b ? object : a ? 0 : b ? 1 : -1;
      wrong += w[size_t(y) * 64 + size_t(x)] != expected;
    }
  EXPECT_EQ(wrong, 0u) << "pixels whose winner is not the expected object";
}

TEST(StiffDepth, CoplanarTieGoesToTheEarlierObject) {
  // Tricky: both squares lie at z = 0, so every overlap pixel is an exact depth tie; with a
  // strictly-less test the one drawn first must win, whichever it is, at every pixel.
  Scene s = stiff::stiff_scene("zfight.json");
  expect_overlap_goes_to(winners(s), 0);
  std::swap(s.objects[0].draw_order, s.objects[1].draw_order);
  expect_overlap_goes_to(winners(s), 1);
}

TEST(StiffDepth, OneUlpNearerWinsInEitherOrder) {
  // Tricky: square 1 is at window depth 0.5 - 2^-25, the float just below square 0's 0.5; it
  // must win the overlap whether it is drawn first or second.
  Scene s = stiff::stiff_scene("depth_1ulp.json");
  const std::vector<glm::vec3> near = stiff::vertex_stage_windows(load_scene(s), 1);
  EXPECT_EQ(near[0].z, std::nextafter(0.5f, 0.0f)) << "the case's premise: one ulp below 0.5";
  expect_overlap_goes_to(winners(s), 1);
  std::swap(s.objects[0].draw_order, s.objects[1].draw_order);
  expect_overlap_goes_to(winners(s), 1);
}

TEST(StiffDepth, StraddlingModelKeepsOnlyDepthsInTheUnitRange) {
  // Tricky: the cube's vertices reach window depth below 0 and above 1; only fragments with z in
  // [0,1] may appear, and no triangle may be dropped whole for having a vertex outside.
  const LoadedScene s = load_scene(stiff::stiff_scene("straddle.json"));
  const std::vector<glm::vec3> w = stiff::vertex_stage_windows(s);
  float lo = 1.0f, hi = 0.0f;
  for (const glm::vec3& p : w) lo = std::min(lo, p.z), hi = std::max(hi, p.z);
  ASSERT_LT(lo, 0.0f) << "the case's premise: through the near plane";
  ASSERT_GT(hi, 1.0f) << "and through the far plane";
  for (Mode mode : {Mode::depth, Mode::texture_smooth}) {
    const RenderResult r = render_cpu(s, mode, 0.0f);
    size_t covered = 0;
    for (size_t i = 0; i < r.framebuffer.id.size(); ++i) {
      if (r.framebuffer.id[i] == ID_NONE) {
        ASSERT_EQ(r.framebuffer.depth[i], 1.0f);
        continue;
      }
      ++covered;
      ASSERT_TRUE(r.framebuffer.depth[i] >= 0.0f && r.framebuffer.depth[i] <= 1.0f) << r.framebuffer.depth[i];
    }
    // The exact coverage ignoring depth is the cube's silhouette; clipping must remove some of it.
    const stiff::ExactCoverage c = stiff::exact_coverage(stiff::as_double(w), *s.objects[0].mesh, s.scene.width, s.scene.height);
    size_t silhouette = 0;
    for (int n : c.count) silhouette += n > 0;
    EXPECT_GT(covered, 0u);
    EXPECT_LT(covered, silhouette) << "the clipped parts are gone";
  }
}

// Window z of every vertex against the closed form z_w = (-(z - eye_z) - near) / (far - near)
// in double; returns the largest error.
double depth_error(const LoadedScene& s) {
  const Camera& c = s.scene.camera;
  const std::vector<glm::vec3> w = stiff::vertex_stage_windows(s);
  const Mesh& mesh = *s.objects[0].mesh;
  double worst = 0.0;
  for (size_t i = 0; i < w.size(); ++i) {
    const double z = double(mesh.positions[i].z) * double(s.objects[0].desc.scale.z);
    const double exact = (-(z - double(c.eye.z)) - double(c.near)) / (double(c.far) - double(c.near));
    worst = std::max(worst, std::fabs(double(w[i].z) - exact));
  }
  return worst;
}

TEST(StiffDepth, ExtremeFarNearRatiosStayWithinTheFloat32Bound) {
  // Tricky: with near = 1e4 and far = 1e4 + 1, window depth comes from subtracting numbers near
  // 1e4 (float32 ulp 2^-10), so depth is quantised to ~1e-3; with far/near = 1e6 the model uses
  // a sliver of the range. Either way the error stays within a few roundings of the inputs
  // (8 ulps of the largest term, divided by far - near), and no fragment leaves [0,1].
  for (const char* file : {"depth_range_1.0001.json", "depth_range_1e6.json"}) {
    const LoadedScene s = load_scene(stiff::stiff_scene(file));
    const Camera& c = s.scene.camera;
    const double bound = 8.0 * std::ldexp(1.0, -24) * (std::fabs(c.eye.z) + c.far) / (double(c.far) - c.near);
    const double error = depth_error(s);
    std::printf("%s: largest vertex depth error %.3g (bound %.3g)\n", file, error, bound);
    EXPECT_LE(error, bound) << file;
    const RenderResult r = render_cpu(s, Mode::depth, 0.0f);
    size_t covered = 0;
    for (size_t i = 0; i < r.framebuffer.id.size(); ++i)
      if (r.framebuffer.id[i] != ID_NONE) {
        ++covered;
        ASSERT_TRUE(r.framebuffer.depth[i] >= 0.0f && r.framebuffer.depth[i] <= 1.0f) << file;
      }
    EXPECT_GT(covered, 1000u) << file;
  }
}

TEST(StiffSweep, EveryCaseHasFiniteDepthsValidIdsAndConsistentCounts) {
  // Across every case of the stiff set and every mode it lists: no NaN or infinity reaches the
  // depth buffer, a covered pixel's depth is in [0,1] and an uncovered one keeps 1.0, every id
  // names a triangle of the scene, and the culls never exceed the triangles.
  const SceneSet set = load_scene_set(test::asset("scenes/sets/stiff.json"));
  size_t frames = 0;
  for (const SceneSetEntry& e : set.scenes) {
    Scene scene = e.scene.empty() ? default_scene() : load_scene_file(e.scene);
    if (!e.size.empty()) parse_size("size", e.size, scene.width, scene.height);
    const LoadedScene loaded = load_scene(scene);
    for (Mode mode : e.modes)
      for (float angle : e.angles) {
        const RenderResult r = render_cpu(loaded, mode, angle);
        const Framebuffer& fb = r.framebuffer;
        ++frames;
        size_t bad = 0;
        for (size_t i = 0; i < fb.depth.size(); ++i) {
          const float z = fb.depth[i];
          bad += !std::isfinite(z) || z < 0.0f || z > 1.0f || (fb.id[i] == ID_NONE && z != 1.0f) ||
                 (fb.id[i] != ID_NONE && fb.id[i] >= r.stats.triangles);
        }
        EXPECT_EQ(bad, 0u) << e.name << " " << mode_name(mode);
        EXPECT_LE(r.stats.culled() + r.stats.rejected_non_finite, r.stats.triangles) << e.name;
        EXPECT_LE(r.stats.clipped_guard_band, r.stats.triangles) << e.name;
      }
  }
  EXPECT_GE(frames, 40u);  // the set's 30 cases and their modes were all rendered
}

}  // namespace
}  // namespace ro
