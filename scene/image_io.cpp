#include "image_io.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "../shaders/raster_shared.h"
#include "errors.h"

namespace ro {

std::vector<std::uint8_t> encode_png(int width, int height, const std::vector<std::uint32_t>& rgba) {
  std::vector<std::uint8_t> rgb(size_t(width) * height * 3);
  for (int y = 0; y < height; ++y)  // PNG rows run top to bottom
    for (int x = 0; x < width; ++x) {
      std::uint32_t p = rgba[size_t(height - 1 - y) * width + x];
      for (int c = 0; c < 3; ++c) rgb[(size_t(y) * width + x) * 3 + c] = std::uint8_t(p >> (8 * c));
    }
  std::vector<std::uint8_t> png;
  auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    out->insert(out->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
  };
  if (!stbi_write_png_to_func(append, &png, width, height, 3, rgb.data(), width * 3))
    throw std::runtime_error("PNG encoding failed");
  return png;
}

std::vector<std::uint8_t> encode_pfm(int width, int height, int channels, const std::vector<float>& values) {
  // A negative scale in the header marks little-endian data.
  std::string header = std::string(channels == 3 ? "PF" : "Pf") + "\n" + std::to_string(width) + " " +
                       std::to_string(height) + "\n-1.0\n";
  std::vector<std::uint8_t> out(header.begin(), header.end());
  const size_t offset = out.size();
  out.resize(offset + values.size() * sizeof(float));
  std::memcpy(out.data() + offset, values.data(), values.size() * sizeof(float));
  return out;
}

namespace {

// stb_image grows its IDAT buffer to the next power of two above a chunk's declared length
// before reading it, so one corrupt length (found by fuzz_png: 0x5300000c in an 82-byte file)
// asks for 2 GiB. Walk the chunks first: each must fit in what is left of the file.
void check_png_chunks(const std::string& path, std::ifstream& in, std::int64_t file_bytes) {
  std::int64_t offset = 8;
  unsigned char header[8];
  while (offset + 8 <= file_bytes && in.read(reinterpret_cast<char*>(header), 8)) {
    const std::int64_t length = std::int64_t(header[0]) << 24 | header[1] << 16 | header[2] << 8 | header[3];
    const std::string type(reinterpret_cast<const char*>(header + 4), 4);
    const std::int64_t left = file_bytes - offset - 12;  // after this chunk's length, type and CRC
    if (length > left)
      input_error(path, "PNG chunk " + type + " at byte " + std::to_string(offset) + " claims " + std::to_string(length) +
                            " bytes but the file has " + std::to_string(left < 0 ? 0 : left) + " left (truncated or corrupt)");
    if (type == "IEND") return;
    offset += 12 + length;
    in.seekg(offset);
  }
}

}  // namespace

void check_png(const std::string& path, std::int64_t max_pixels) {
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  if (!in.read(signature, 8) || std::memcmp(signature, "\x89PNG\r\n\x1a\n", 8) != 0)
    input_error(path, "not a PNG file (no PNG signature); images are read as PNG only");
  const std::int64_t bytes = std::int64_t(std::filesystem::file_size(path));
  check_png_chunks(path, in, bytes);
  int width = 0, height = 0, channels = 0;
  if (!stbi_info(path.c_str(), &width, &height, &channels))
    input_error(path, std::string("cannot read image: ") + stbi_failure_reason());
  const std::int64_t pixels = std::int64_t(width) * height;
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (pixels > max_pixels)
    input_error(path, "image header says " + size + ", more than the limit of " + std::to_string(max_pixels) + " pixels");
  if (pixels > bytes * PNG_MAX_PIXELS_PER_BYTE)
    input_error(path, "image header says " + size + ", more pixels than a file of " + std::to_string(bytes) +
                          " bytes can hold (truncated or corrupt)");
}

DecodedImage read_png(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) input_error(path, "no such file");
  check_png(path, std::int64_t(MAX_FRAMEBUFFER_SIDE) * MAX_FRAMEBUFFER_SIDE);  // a render
  int width = 0, height = 0, channels = 0;
  std::uint8_t* pixels = stbi_load(path.c_str(), &width, &height, &channels, 3);
  if (!pixels) input_error(path, std::string("cannot read image: ") + stbi_failure_reason());
  DecodedImage image{width, height, 3, std::vector<std::uint32_t>(size_t(width) * height), {}};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = pixels + (size_t(height - 1 - y) * width + x) * 3;  // PNG: top row first
      image.rgba[size_t(y) * width + x] = p[0] | p[1] << 8 | p[2] << 16 | 0xff000000u;
    }
  stbi_image_free(pixels);
  return image;
}

DecodedImage read_pfm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) input_error(path, "cannot open file");
  std::string magic;
  long long width = 0, height = 0;
  double scale = 0.0;
  in >> magic >> width >> height >> scale;
  if (!in || (magic != "PF" && magic != "Pf") || scale == 0.0)
    input_error(path, "not a PFM file (expected 'PF' or 'Pf', width, height, scale)");
  if (width < 1 || height < 1 || width > 65536 || height > 65536)
    input_error(path, "PFM size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range");
  in.get();  // the single whitespace character that ends the header
  DecodedImage image{int(width), int(height), magic == "PF" ? 3 : 1, {}, {}};
  image.values.resize(size_t(width) * size_t(height) * size_t(image.channels));
  const std::streamsize bytes = std::streamsize(image.values.size() * sizeof(float));
  in.read(reinterpret_cast<char*>(image.values.data()), bytes);
  if (in.gcount() != bytes)
    input_error(path, "truncated PFM: " + std::to_string(in.gcount()) + " of " + std::to_string(bytes) + " data bytes");
  if (scale > 0.0)  // big-endian data: swap each value's bytes
    for (float& v : image.values) {
      std::uint32_t u;
      std::memcpy(&u, &v, 4);
      u = __builtin_bswap32(u);
      std::memcpy(&v, &u, 4);
    }
  return image;
}

void write_files_atomically(const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& files) {
  std::vector<std::string> written;
  auto remove_written = [&] {
    for (const std::string& t : written) std::filesystem::remove(t);
  };
  for (const auto& [path, bytes] : files) {
    std::string temp = path + ".tmp";
    std::ofstream out(temp, std::ios::binary);
    if (out) written.push_back(temp);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    out.close();
    if (!out) {
      remove_written();
      input_error(path, "cannot write file");
    }
  }
  for (const auto& [path, bytes] : files) {
    std::error_code error;
    std::filesystem::rename(path + ".tmp", path, error);
    if (error) {
      remove_written();
      input_error(path, "cannot write file: " + error.message());
    }
  }
}

}  // namespace ro
