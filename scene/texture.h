// Textures: the seed's .tex format and PNG (read by stb_image), stored as RGB8 with
// the bottom row first, so texel T=0 is the bottom row as in DESIGN.md.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ro {

// Largest texture accepted, in texels (16384 x 16384).
inline constexpr int64_t MAX_TEXELS = int64_t(1) << 28;

struct Texture {
  std::string path;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width*height*3, bottom row first
};

// Chooses the reader by extension: ".tex" is the seed format (12-byte header of three
// little-endian int32: width, height, bytes per texel 1/3/4; then texels, bottom row first);
// anything else must be a PNG (image_io.h's check_png, then stb_image). Alpha is ignored.
// Throws InputError on any problem.
Texture load_texture(const std::string& path);

// Writes the seed format with 3 bytes per texel (used to generate the project's own assets).
void write_tex(const std::string& path, const Texture& texture);

}  // namespace ro
