#include "texture.h"

#include <stb_image.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "errors.h"
#include "image_io.h"

namespace ro {
namespace {

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) input_error(path, "cannot open file");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::int32_t read_int32_le(const std::uint8_t* p) {
  std::uint32_t u = std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
                    std::uint32_t(p[3]) << 24;
  return std::int32_t(u);
}

Texture load_tex(const std::string& path) {
  std::vector<std::uint8_t> bytes = read_file(path);
  if (bytes.size() < 12) input_error(path, "truncated .tex header (" + std::to_string(bytes.size()) + " of 12 bytes)");
  const std::int64_t width = read_int32_le(&bytes[0]);
  const std::int64_t height = read_int32_le(&bytes[4]);
  const std::int64_t texel_bytes = read_int32_le(&bytes[8]);
  if (width <= 0 || height <= 0)
    input_error(path, "width and height must be positive, header says " + std::to_string(width) + "x" + std::to_string(height));
  if (texel_bytes != 1 && texel_bytes != 3 && texel_bytes != 4)
    input_error(path, "bytes per texel must be 1, 3 or 4, header says " + std::to_string(texel_bytes));
  // In 64 bits the product cannot overflow (both factors are below 2^31).
  const std::int64_t texels = width * height;
  if (texels > MAX_TEXELS)
    input_error(path, "width*height = " + std::to_string(texels) + " overflows the texel limit of 2^28");
  const std::int64_t needed = texels * texel_bytes;
  const std::int64_t held = std::int64_t(bytes.size()) - 12;
  if (held < needed)
    input_error(path, "header claims " + std::to_string(width) + "x" + std::to_string(height) + "x" +
                          std::to_string(texel_bytes) + " = " + std::to_string(needed) +
                          " texel bytes but the file holds " + std::to_string(held));
  Texture t{path, int(width), int(height), std::vector<std::uint8_t>(size_t(texels) * 3)};
  for (std::int64_t i = 0; i < texels; ++i) {
    const std::uint8_t* src = &bytes[size_t(12 + i * texel_bytes)];
    for (int c = 0; c < 3; ++c) t.rgb[size_t(i * 3 + c)] = texel_bytes == 1 ? src[0] : src[c];
  }
  return t;
}

Texture load_png(const std::string& path) {
  check_png(path, MAX_TEXELS);
  int width = 0, height = 0, channels = 0;
  std::uint8_t* pixels = stbi_load(path.c_str(), &width, &height, &channels, 3);
  if (!pixels) input_error(path, std::string("cannot read image: ") + stbi_failure_reason());
  if (std::int64_t(width) * height > MAX_TEXELS) {
    stbi_image_free(pixels);
    input_error(path, "image is larger than the texel limit of 2^28");
  }
  Texture t{path, width, height, std::vector<std::uint8_t>(size_t(width) * height * 3)};
  const size_t row = size_t(width) * 3;
  for (int y = 0; y < height; ++y)  // stb gives the top row first; flip to bottom-first
    std::memcpy(&t.rgb[size_t(y) * row], pixels + size_t(height - 1 - y) * row, row);
  stbi_image_free(pixels);
  return t;
}

}  // namespace

Texture load_texture(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) input_error(path, "no such file");
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".tex") return load_tex(path);
  return load_png(path);
}

void write_tex(const std::string& path, const Texture& texture) {
  std::ofstream out(path, std::ios::binary);
  auto put32 = [&](std::int32_t v) {
    std::uint32_t u = std::uint32_t(v);
    for (int i = 0; i < 4; ++i) out.put(char((u >> (8 * i)) & 0xff));
  };
  put32(texture.width), put32(texture.height), put32(3);
  out.write(reinterpret_cast<const char*>(texture.rgb.data()), std::streamsize(texture.rgb.size()));
  if (!out) input_error(path, "cannot write file");
}

}  // namespace ro
