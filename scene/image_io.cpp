#include "image_io.h"

#include <stb_image_write.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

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
