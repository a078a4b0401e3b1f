// libFuzzer hands a target bytes, the project's loaders read files: each input is written to one
// file in a private temporary folder (so an OBJ's relative mtllib finds nothing else), under the
// name whose extension picks the loader (.tex, .png).
#pragma once
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace ro::fuzz {

inline std::string input_file(const std::uint8_t* data, std::size_t size, const char* name) {
  static const std::filesystem::path dir = [] {
    const std::string pattern = (std::filesystem::temp_directory_path() / "raster-fuzz-XXXXXX").string();
    std::string buffer = pattern;
    if (!mkdtemp(buffer.data())) std::abort();
    static std::filesystem::path made = buffer;
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(made, ignored);
    });
    return made;
  }();
  const std::string path = (dir / name).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) std::abort();
  return path;
}

}  // namespace ro::fuzz
