// Lighting, texel mapping and colour quantisation: the shared equations of raster_shared.h.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "errors.h"
#include "raster_shared.h"
#include "quad_shading.h"
#include "shading.h"
#include "test_support.h"
#include "texture.h"

namespace ro {
namespace {

// The cpu's texel table must be the shared division, bit for bit, for every byte (the gpu
// divides per fragment; a table computed any other way would split them by an ulp).
TEST(Texel, ChannelTableEqualsTheDivisionForEveryByte) {
  volatile float divisor = 255.0f;  // a run-time division, not folded with the table's
  for (unsigned c = 0; c < 256; ++c) {
    EXPECT_EQ(TEXEL_CHANNELS[c], texel_channel(c)) << c;
    EXPECT_EQ(TEXEL_CHANNELS[c], float(c) / divisor) << c;
  }
}

TEST(Lambert, SeedExampleAtSixtyDegrees) {
  // The seed's worked example: I_L = (0.3, 1, 1), D = (0.8, 1, 0.8), 60 degrees between n and l
  // (cos = 0.5) gives (0.12, 0.5, 0.4).
  const vec3 n(0.0f, 0.0f, 1.0f);
  const vec3 l(std::sin(glm::radians(60.0f)), 0.0f, std::cos(glm::radians(60.0f)));
  const vec3 c = lambert(vec3(0.8f, 1.0f, 0.8f), vec3(0.3f, 1.0f, 1.0f), n, l);
  EXPECT_NEAR(c.x, 0.12f, 1e-6f);
  EXPECT_NEAR(c.y, 0.5f, 1e-6f);
  EXPECT_NEAR(c.z, 0.4f, 1e-6f);
}

TEST(Lambert, LightBehindAndLightAtTheSurfacePoint) {
  // Tricky: a light behind the surface must clamp to black, not go negative; a light exactly at
  // the surface point makes l zero-length, where a plain normalize would give NaN.
  const vec3 one(1.0f);
  EXPECT_EQ(lambert(one, one, vec3(0, 0, 1), vec3(0, 0, -1)), vec3(0.0f));
  const vec3 at = lambert_at(one, one, vec3(1, 2, 3), vec3(1, 2, 3), vec3(0, 0, 1));
  EXPECT_EQ(at, vec3(0.0f));
  EXPECT_EQ(safe_normalize(vec3(0.0f)), vec3(0.0f));
  EXPECT_EQ(safe_normalize(vec3(0.0f, 3.0f, 4.0f)), vec3(0.0f, 0.6f, 0.8f));
}

TEST(Lambert, ModelFrameAndWorldFrameAgreeForASimilarity) {
  // The two lighting paths (model frame with the light moved by the inverse model matrix, or
  // world frame with inverse-transpose normals) must give the same colour for a similarity.
  const mat4 model = glm::scale(glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 1, 0))), glm::vec3(2.0f));
  const vec3 light(0, 0, 10), p(0.3f, -0.2f, 0.5f), n = glm::normalize(vec3(0.2f, 0.9f, 0.4f)), one(1.0f);
  const vec3 light_model = vec3(glm::inverse(model) * glm::vec4(light, 1.0f));
  const vec3 model_frame = vertex_lambert(mat4(1.0f), mat4(1.0f), light_model, one, one, p, n);
  const mat4 normal_matrix = mat4(glm::transpose(glm::inverse(glm::mat3(model))));
  const vec3 world_frame = vertex_lambert(model, normal_matrix, light, one, one, p, n);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(model_frame[i], world_frame[i], 1e-5f);
  EXPECT_GT(model_frame.x, 0.1f);
}

TEST(Texel, FloorOfSizeTimesCoordinate) {
  // Tricky: s = 1.0 would give S = w, one past the last texel; s just below 1 must give w-1;
  // values outside [0,1] (spot's UVs reach -0.052 and 1.0007) are clamped to the edge.
  EXPECT_EQ(texel_index(0.0f, 256), 0);
  EXPECT_EQ(texel_index(std::nextafter(1.0f, 0.0f), 256), 255);
  EXPECT_EQ(texel_index(1.0f, 256), 255);
  EXPECT_EQ(texel_index(0.5f, 4), 2);
  EXPECT_EQ(texel_index(0.2499999f, 4), 0);
  EXPECT_EQ(texel_index(0.25f, 4), 1);
  EXPECT_EQ(texel_index(-0.052f, 256), 0);
  EXPECT_EQ(texel_index(1.0007f, 256), 255);
  EXPECT_EQ(texel_index(0.7f, 1), 0);
}

TEST(Texel, BottomRowIsTZeroInTexAndPng) {
  // Tricky: .tex stores the bottom row first, PNG the top row first; both must map T = 0 to the
  // bottom. The project's checker exists in both formats and must load identically.
  const Texture tex = load_texture(test::asset("textures/checker.tex"));
  const Texture png = load_texture(test::asset("textures/checker.png"));
  ASSERT_EQ(tex.width, png.width);
  ASSERT_EQ(tex.height, png.height);
  EXPECT_EQ(tex.rgb, png.rgb);

  const auto dir = test::temp_dir("texel_rows");
  Texture two{"", 2, 2, {10, 0, 0, 20, 0, 0, 30, 0, 0, 40, 0, 0}};  // bottom row: 10 20, top: 30 40
  write_tex((dir / "t.tex").string(), two);
  const Texture back = load_texture((dir / "t.tex").string());
  EXPECT_EQ(sample_texture(back, {0.1f, 0.1f}).x, 10.0f / 255.0f);
  EXPECT_EQ(sample_texture(back, {0.9f, 0.1f}).x, 20.0f / 255.0f);
  EXPECT_EQ(sample_texture(back, {0.1f, 0.9f}).x, 30.0f / 255.0f);
  EXPECT_EQ(sample_texture(back, {1.0f, 1.0f}).x, 40.0f / 255.0f);
}

TEST(Quantise, RoundsHalfUpAndSaturates) {
  EXPECT_EQ(quantize_channel(0.0f), 0u);
  EXPECT_EQ(quantize_channel(1.0f), 255u);
  EXPECT_EQ(quantize_channel(0.5f), 128u);  // 127.5 rounds up
  EXPECT_EQ(quantize_channel(-0.3f), 0u);
  EXPECT_EQ(quantize_channel(7.0f), 255u);
  EXPECT_EQ(pack_rgb(vec3(1.0f, 0.0f, 0.5f)), 0xff8000ffu);
}

// The four-lane shading (quad_shading.h) gives shade()'s packed colour and texel index in every
// lane, every mode. Tricky: weights and colours outside [0, 1] (quantize's clamp), channels at
// the rounding boundary (k + 0.5) / 255, uvs at and beyond 0 and 1 (texel_index's clamp and its
// last texel), an odd-sized texture, no texture, and masks with holes (a lane left out must not
// be sampled).
TEST(QuadShading, QuadShadingEqualsScalar) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(-0.1f, 1.1f);
  Texture tex;
  tex.width = 7, tex.height = 5;
  for (int i = 0; i < tex.width * tex.height * 3; ++i) tex.rgb.push_back(std::uint8_t(i * 37 + 11));
  auto value = [&] {  // now and then a rounding boundary or an end of [0, 1]
    switch (rng() % 7) {
      case 0: {  // within two ulps of a rounding boundary (k + 0.5) / 255
        float c = (float(rng() % 255) + 0.5f) / 255.0f;
        for (int u = int(rng() % 5) - 2; u != 0; u += u > 0 ? -1 : 1) c = std::nextafter(c, u > 0 ? 2.0f : -1.0f);
        return c;
      }
      case 1: return float(rng() % 2);
      default: return unit(rng);
    }
  };
  const Mode modes[] = {Mode::depth, Mode::faceted, Mode::smooth, Mode::texture, Mode::texture_faceted,
                        Mode::texture_smooth, Mode::multi_object};
  int lanes = 0, differing_channels = 0;
  for (int n = 0; n < 20000; ++n) {
    WindowVertex v[3];
    for (WindowVertex& p : v) p.colour = glm::vec3(value(), value(), value()), p.uv = glm::vec2(value(), value());
    const TriangleAttributes a{{&v[0], &v[1], &v[2]}, glm::vec3(value(), value(), value()), n % 9 ? &tex : nullptr};
    FragmentQuad q;
    for (int k = 0; k < 4; ++k) q.w0[k] = value(), q.w1[k] = value(), q.w2[k] = value(), q.z[k] = value();
    const int mask = 1 + n % 15;
    const Mode mode = modes[n % 7];
    std::uint32_t colour[4], texel[4];
    shade_quad(mode, a, q, mask, colour, texel);
    for (int k = 0; k < 4; ++k) {
      if (!(mask >> k & 1)) continue;
      ++lanes;
      std::uint32_t scalar_texel = ID_NONE;
      const std::uint32_t scalar = pack_rgb(shade(mode, a, q.weights(k), q.z[k], scalar_texel));
      ASSERT_EQ(colour[k], scalar) << "case " << n << " lane " << k << " mode " << mode_name(mode);
      ASSERT_EQ(texel[k], scalar_texel) << "case " << n << " lane " << k << " mode " << mode_name(mode);
      differing_channels += (scalar & 0xff) != ((scalar >> 8) & 0xff);
    }
  }
  EXPECT_GT(lanes, 40000);
  EXPECT_GT(differing_channels, 10000) << "colours, not only greys, were compared";
}

}  // namespace
}  // namespace ro
