// A texture as the shaders read it: one uint32 a texel, r | g << 8 | b << 16 (gpu_shared.h's
// texel fetch), row after row as in Texture::rgb. The compute backend and vk-raster pack the
// same way.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "texture.h"

namespace ro::gpu {

inline void append_packed_texels(const Texture& t, std::vector<std::uint32_t>& out) {
  const std::size_t n = std::size_t(t.width) * std::size_t(t.height);
  out.reserve(out.size() + n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint8_t* c = &t.rgb[3 * k];
    out.push_back(std::uint32_t(c[0]) | std::uint32_t(c[1]) << 8 | std::uint32_t(c[2]) << 16);
  }
}

}  // namespace ro::gpu
