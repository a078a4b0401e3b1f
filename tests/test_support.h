// Helpers shared by the tests: building small scenes, running the `raster` binary.
#pragma once
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "renderer.h"

namespace ro::test {

// A scene with one object from the given mesh (the project's assets by default).
inline Scene one_object_scene(const std::string& mesh, const std::string& texture = "", int width = 320, int height = 180) {
  Scene s;
  s.width = width, s.height = height;
  ObjectDesc o;
  o.mesh = mesh;
  o.texture = texture;
  s.objects.push_back(o);
  return s;
}

inline std::string asset(const std::string& relative) { return std::string(RASTER_ASSET_DIR) + "/" + relative; }
inline std::string shared_asset(const std::string& relative) {
  return ro::shared_asset_dir() + "/" + relative;
}

struct CommandResult {
  int status = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line, capturing its output and exit status.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

inline CommandResult run_raster(const std::string& arguments) {
  return run_command(std::string(RASTER_BINARY) + " " + arguments);
}

// A fresh empty folder under the system temp folder, unique to this test.
inline std::filesystem::path temp_dir(const std::string& name) {
  std::filesystem::path p = std::filesystem::temp_directory_path() /
                            ("raster_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace ro::test
