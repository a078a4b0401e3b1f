// The stiff set's numeric cases (docs/numerics.md, "Stiff and extreme cases"): far from the origin, extreme and
// non-uniform scales, texture coordinates at 0 and 1, lights at and inside the surface, extreme
// normals. Expected values are float64 closed forms written here.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "stiff_support.h"

namespace ro {
namespace {

// The default scene at 160x90: the reference the far and scaled scenes should reproduce.
Scene origin_scene() {
  Scene s = default_scene();
  s.width = 160, s.height = 90;
  return s;
}

// Exact window x, y of the default scene (scale 2, eye at z = 10, b = -1.5, t = 1.5), in double.
std::vector<glm::dvec2> origin_windows(const Mesh& mesh, int width, int height) {
  const double top = 1.5, right = 1.5 * width / height;
  std::vector<glm::dvec2> out;
  for (const glm::vec3& p : mesh.positions)
    out.emplace_back((2.0 * p.x + right) * width / (2 * right), (2.0 * p.y + top) * height / (2 * top));
  return out;
}

double largest_window_error(const LoadedScene& s) {
  const std::vector<glm::vec3> w = stiff::vertex_stage_windows(s);
  const std::vector<glm::dvec2> exact = origin_windows(*s.objects[0].mesh, s.scene.width, s.scene.height);
  double worst = 0.0;
  for (size_t i = 0; i < w.size(); ++i)
    worst = std::max({worst, std::fabs(w[i].x - exact[i].x), std::fabs(w[i].y - exact[i].y)});
  return worst;
}

size_t pixels_differing(const RenderResult& a, const RenderResult& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.framebuffer.colour.size(); ++i)
    n += a.framebuffer.colour[i] != b.framebuffer.colour[i] || a.framebuffer.id[i] != b.framebuffer.id[i];
  return n;
}

TEST(StiffFar, CancellationErrorWithinTheFloat32Bound) {
  // Tricky: model and camera are both ~1e4 or ~1e6 from the origin; the composed model-to-window
  // matrix subtracts two products of size pixels_per_unit * |T|, each rounded to float32, so the
  // image moves by up to a few ulps of that (8 * 2^-24 * 30 px/unit * |T|). Measured: the pixels
  // that differ from the same scene at the origin.
  const RenderResult origin = render_cpu(load_scene(origin_scene()), Mode::texture_smooth, 0.0f);
  for (const char* file : {"far_1e4.json", "far_1e6.json"}) {
    const LoadedScene s = load_scene(stiff::stiff_scene(file));
    const glm::vec3 t = s.objects[0].desc.translation;
    const double bound = 8.0 * std::ldexp(1.0, -24) * 30.0 * std::max({std::fabs(t.x), std::fabs(t.y), std::fabs(t.z)});
    const double error = largest_window_error(s);
    const size_t differing = pixels_differing(origin, render_cpu(s, Mode::texture_smooth, 0.0f));
    std::printf("%s: largest window error %.4g px (bound %.4g), %zu of 14400 pixels differ from the origin\n", file,
                error, bound, differing);
    EXPECT_LE(error, bound) << file;
  }
}

TEST(StiffScale, ScaledScenesReproduceTheDefaultWithinRounding) {
  // Tricky: the whole default scene scaled by 5e-7 or 5e5 (model scale 1e-6 or 1e6, the camera
  // box and planes with it) is the same picture; only float32 rounding of the much smaller or
  // larger matrix entries may move a vertex, by far less than a subpixel (bound 1e-3 px).
  const RenderResult origin = render_cpu(load_scene(origin_scene()), Mode::texture_smooth, 0.0f);
  for (const char* file : {"scale_1e-6.json", "scale_1e6.json"}) {
    const LoadedScene s = load_scene(stiff::stiff_scene(file));
    const double error = largest_window_error(s);
    const size_t differing = pixels_differing(origin, render_cpu(s, Mode::texture_smooth, 0.0f));
    std::printf("%s: largest window error %.3g px, %zu of 14400 pixels differ from the default scene\n", file, error,
                differing);
    EXPECT_LE(error, 1e-3) << file;
  }
}

// Lambert quantised as DESIGN.md writes it, in double: round(255 * max(0, n.l)).
int lambert_byte(glm::dvec3 n, glm::dvec3 l) {
  const double d = std::max(0.0, glm::dot(glm::normalize(n), glm::normalize(l)));
  return int(std::min(d, 1.0) * 255.0 + 0.5);
}

TEST(StiffScale, NonUniformScaleLightsInTheWorldFrame) {
  // Tricky: scale (1, 1e-3, 1e3) then a 60 degree turn: in the model frame the big face's normal
  // is +y and the light almost along it; in the world the normal turns with the face. Each
  // pixel's faceted colour must be the world-frame Lambert of its triangle (float64 here).
  const LoadedScene s = load_scene(stiff::stiff_scene("scale_nonuniform.json"));
  const LoadedObject& o = s.objects[0];
  const glm::dmat4 model = glm::translate(glm::dmat4(1.0), glm::dvec3(o.desc.translation)) *
                           glm::rotate(glm::dmat4(1.0), glm::radians(double(o.desc.angle_deg)), glm::dvec3(o.desc.rotation_axis)) *
                           glm::scale(glm::dmat4(1.0), glm::dvec3(o.desc.scale));
  const glm::dvec3 light(s.scene.light.position);
  const glm::dvec3 light_in_model = glm::dvec3(glm::inverse(model) * glm::dvec4(light, 1.0));
  const RenderResult r = render_cpu(s, Mode::faceted, 0.0f);
  size_t covered = 0, wrong = 0, model_frame_differs = 0;
  for (size_t i = 0; i < r.framebuffer.id.size(); ++i) {
    if (r.framebuffer.id[i] == ID_NONE) continue;
    ++covered;
    const glm::uvec3 tri = o.mesh->triangles[r.framebuffer.id[i]];
    glm::dvec3 p[3], q[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = glm::dvec3(o.mesh->positions[tri[k]]);
      q[k] = glm::dvec3(model * glm::dvec4(p[k], 1.0));
    }
    const int world = lambert_byte(glm::cross(q[1] - q[0], q[2] - q[0]), light - (q[0] + q[1] + q[2]) / 3.0);
    const int in_model = lambert_byte(glm::cross(p[1] - p[0], p[2] - p[0]), light_in_model - (p[0] + p[1] + p[2]) / 3.0);
    wrong += std::abs(int(r.framebuffer.colour[i] & 0xff) - world) > 1;
    model_frame_differs += std::abs(in_model - world) > 2;
  }
  EXPECT_GT(covered, 500u);
  EXPECT_EQ(wrong, 0u) << "pixels more than 1 LSB from the world-frame Lambert";
  EXPECT_GE(model_frame_differs, covered / 4) << "the case's premise: model-frame lighting would look different";
}

// The stiff textures' texel (x, y), as assets/generate_stiff.cpp writes it.
std::uint32_t pattern(int x, int y) {
  return std::uint32_t(x & 255) | std::uint32_t(y & 255) << 8 | std::uint32_t((((x >> 8) << 4) | (y >> 8)) & 255) << 16 |
         0xff000000u;
}

// DESIGN.md: S = floor(w*s), s clamped to [0,1], s = 1 maps to the last texel.
int expected_texel(double s, int size) { return std::min(int(std::floor(size * std::clamp(s, 0.0, 1.0))), size - 1); }

TEST(StiffTextures, CoordinatesAtZeroOneJustBelowOneAndOutside) {
  // Tricky: s = 1 would index one past the last texel, 1 - 2^-24 times 4096 rounds to 4096 in
  // float32 arithmetic, and coordinates outside [0,1] must clamp, not wrap; a 1x1 and an odd
  // 333x217 texture must do the same. Squares 0..6 hold one constant coordinate each.
  const double below_one = 1.0 - std::ldexp(1.0, -24);
  const double uv[7][2] = {{0, 0}, {1, 1}, {below_one, below_one}, {-0.5, 1.5}, {1.5, -0.5}, {0.5, 0.5}, {below_one, 0}};
  for (const auto& [file, w, h] : {std::tuple{"tex_1x1.json", 1, 1}, {"tex_333x217.json", 333, 217}, {"tex_4096.json", 4096, 4096}}) {
    const LoadedScene s = load_scene(stiff::stiff_scene(file));
    ASSERT_EQ(s.objects[0].texture->width, w);
    const RenderResult r = render_cpu(s, Mode::texture, 0.0f);
    const Framebuffer& fb = r.framebuffer;
    size_t constant_half_off = 0;
    for (int q = 0; q < 7; ++q) {
      const int x0 = 4 + 15 * (q % 4), y0 = 8 + 28 * (q / 4);
      const int S = expected_texel(uv[q][0], w), T = expected_texel(uv[q][1], h);
      for (int y = y0; y < y0 + 12; ++y)
        for (int x = x0; x < x0 + 12; ++x) {
          const std::uint32_t texel = fb.texel[fb.index(x, y)];
          ASSERT_NE(texel, ID_NONE) << file << " square " << q;
          ASSERT_EQ(fb.colour[fb.index(x, y)], pattern(int(texel) % w, int(texel) / w)) << file;
          if (q == 5 && texel != std::uint32_t(T * w + S)) {
            // 0.5 interpolated from three equal corners may come out one ulp low: the texel
            // below, never further.
            ++constant_half_off;
            ASSERT_LE(std::abs(int(texel) % w - S), 1) << file;
            ASSERT_LE(std::abs(int(texel) / w - T), 1) << file;
            continue;
          }
          ASSERT_EQ(texel, std::uint32_t(T * w + S)) << file << " square " << q << " at " << x << "," << y;
        }
    }
    std::printf("%s: %zu of 144 pixels of the s = t = 0.5 square sample a neighbouring texel\n", file, constant_half_off);
  }
}

// Every covered pixel black, and the vertex stage's colours finite.
void expect_black_and_finite(const LoadedScene& s) {
  for (Mode mode : {Mode::faceted, Mode::smooth}) {
    const RenderResult r = render_cpu(s, mode, 0.0f);
    size_t covered = 0;
    for (size_t i = 0; i < r.framebuffer.id.size(); ++i)
      if (r.framebuffer.id[i] != ID_NONE) {
        ++covered;
        ASSERT_EQ(r.framebuffer.colour[i], 0xff000000u) << mode_name(mode) << " pixel " << i;
      }
    EXPECT_GT(covered, 100u);
  }
}

TEST(StiffLight, AtACornerAndInsideTheCube) {
  // Tricky: at the corner the light vector has length zero at that vertex (safe_normalize must
  // give zero, not NaN) and lies in the plane of the three faces around it (n.l = 0 exactly);
  // inside the cube every visible face faces away (n.l < 0). Both are black by closed form.
  const LoadedScene corner = load_scene(stiff::stiff_scene("light_at_vertex.json"));
  expect_black_and_finite(corner);
  const FrameTransforms f = frame_transforms(corner.scene);
  const LoadedObject& o = corner.objects[0];
  const ObjectTransforms t = object_transforms(o.desc, 0.0f, f, corner.scene.light);
  const std::vector<WindowVertex> v = run_vertex_stage(*o.mesh, t, o.desc.diffuse, corner.scene.light);
  size_t at_light = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    ASSERT_TRUE(std::isfinite(v[i].colour.r) && std::isfinite(v[i].colour.g) && std::isfinite(v[i].colour.b)) << i;
    if (o.mesh->positions[i] == corner.scene.light.position) {
      ++at_light;
      EXPECT_EQ(v[i].colour, glm::vec3(0.0f));
    }
  }
  EXPECT_EQ(at_light, 3u) << "the corner is a vertex of three faces";
  expect_black_and_finite(load_scene(stiff::stiff_scene("light_inside.json")));
}

// The smallest and largest red of the covered pixels of rectangle q of normals.obj.
std::pair<int, int> red_range(const Framebuffer& fb, int q) {
  int lo = 255, hi = 0;
  for (int y = 21; y < 43; ++y)
    for (int x = 5 + 15 * q; x < 15 + 15 * q; ++x) {
      const int red = int(fb.colour[fb.index(x, y)] & 0xff);
      lo = std::min(lo, red), hi = std::max(hi, red);
    }
  return {lo, hi};
}

TEST(StiffNormals, UnitNormalLitZeroNormalBlack) {
  // Tricky: a zero normal has no direction; it must give no light (black), never NaN. The unit
  // normal under the light at z = 10 gives n.l = 10/sqrt(10^2 + r^2) >= 0.999 (r <= 0.5).
  const RenderResult r = render_cpu(load_scene(stiff::stiff_scene("normals.json")), Mode::smooth, 0.0f);
  EXPECT_GE(red_range(r.framebuffer, 0).first, lambert_byte({0, 0, 1}, {0.5, 0.5, 10}) - 1);
  EXPECT_EQ(red_range(r.framebuffer, 3).second, 0);
}

// scene/obj_loader.cpp once normalised file normals with glm::length in float, whose dot product
// underflows to 0 for length 1e-30 and overflows to infinity for 1e30, so both became zero
// normals and rendered black; it now falls back to double there (unit_or_zero).
TEST(StiffNormals, TinyAndHugeNormalsKeepTheirDirection) {
  // Tricky: a normal's length carries no meaning; 1e-30 and 1e30 are valid floats whose squares
  // are not, so normalising them naively loses the direction.
  const RenderResult r = render_cpu(load_scene(stiff::stiff_scene("normals.json")), Mode::smooth, 0.0f);
  EXPECT_EQ(red_range(r.framebuffer, 1), red_range(r.framebuffer, 0)) << "length 1e-30";
  EXPECT_EQ(red_range(r.framebuffer, 2), red_range(r.framebuffer, 0)) << "length 1e30";
}

}  // namespace
}  // namespace ro
