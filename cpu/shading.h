// Fragment shading for each mode, from barycentric weights and the triangle's attributes.
#pragma once
#include <array>

#include "mode.h"
#include "raster_shared.h"
#include "texture.h"
#include "vertex_stage.h"

namespace ro {

struct TriangleAttributes {
  const WindowVertex* v[3];
  glm::vec3 faceted;  // Lambert at the centroid
  const Texture* texture;  // null, or the mesh has no UVs: texels are white
  bool perspective = false;  // the weights are b / w: shade renormalises them (raster_shared.h)
};

// Linear index T*width + S of the point-sampled texel at (s, t); T = 0 is the bottom row.
inline std::uint32_t texel_at(const Texture& tex, glm::vec2 uv) {
  return std::uint32_t(texel_index(uv.y, tex.height)) * std::uint32_t(tex.width) +
         std::uint32_t(texel_index(uv.x, tex.width));
}

// texel_channel(c) for every byte, by the same division at compile time (IEEE division rounds
// the same there): a lookup instead of three divisions per textured fragment (test_shading).
inline constexpr std::array<float, 256> TEXEL_CHANNELS = [] {
  std::array<float, 256> t{};
  for (int c = 0; c < 256; ++c) t[size_t(c)] = float(c) / 255.0f;
  return t;
}();

inline glm::vec3 texel_colour(const Texture& tex, std::uint32_t index) {
  const std::uint8_t* texel = &tex.rgb[size_t(index) * 3];
  return {TEXEL_CHANNELS[texel[0]], TEXEL_CHANNELS[texel[1]], TEXEL_CHANNELS[texel[2]]};
}

inline glm::vec3 sample_texture(const Texture& tex, glm::vec2 uv) { return texel_colour(tex, texel_at(tex, uv)); }

// The fragment's colour; `texel` gets the sampled texel's index, or stays ID_NONE.
inline glm::vec3 shade(Mode mode, const TriangleAttributes& a, glm::vec3 w, float z, std::uint32_t& texel_index_out) {
  if (a.perspective) w = perspective_weights(w);
  auto texel = [&] {
    if (!a.texture) return glm::vec3(1.0f);
    texel_index_out = texel_at(*a.texture, glm::vec2(interpolate(a.v[0]->uv.x, a.v[1]->uv.x, a.v[2]->uv.x, w),
                                                     interpolate(a.v[0]->uv.y, a.v[1]->uv.y, a.v[2]->uv.y, w)));
    return texel_colour(*a.texture, texel_index_out);
  };
  auto gouraud = [&] { return interpolate3(a.v[0]->colour, a.v[1]->colour, a.v[2]->colour, w); };
  switch (mode) {
    case Mode::depth: return glm::vec3(z);
    case Mode::faceted: return a.faceted;
    case Mode::smooth: return gouraud();
    case Mode::texture: return texel();
    case Mode::texture_faceted: return modulate(texel(), a.faceted);
    case Mode::texture_smooth:
    case Mode::multi_object: return modulate(texel(), gouraud());
    case Mode::wireframe: break;
  }
  return glm::vec3(1.0f);
}

}  // namespace ro
