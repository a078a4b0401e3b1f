// Helpers shared by the tests: building small scenes, running the `raster` binary.
#pragma once
#include <algorithm>
#include <array>
#include <cstring>
#include <memory>
#include <vector>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "renderer.h"

namespace ro::test {

// The sanitizer build (RASTER_SANITIZE; CMake defines RASTER_SANITIZED) runs every test, but
// the sweeps that compare many frames bit for bit draw a part of them there: the release build
// draws them all, and what ASan and UBSan add (memory and undefined-behaviour checks along each
// code path) the part already takes through the same paths (docs/decisions.md, "Test time").
#ifdef RASTER_SANITIZED
inline constexpr bool SANITIZED = true;
#else
inline constexpr bool SANITIZED = false;
#endif

// A random sweep's count: n, or a quarter of it under the sanitizers.
inline constexpr int sweep_count(int n) { return SANITIZED ? n / 4 : n; }

// A sweep's angles: all of them, or under the sanitizers the last one only.
inline std::vector<float> sweep_angles(std::vector<float> angles) {
  if (SANITIZED && angles.size() > 1) angles.erase(angles.begin(), angles.end() - 1);
  return angles;
}

// Elements whose bytes differ (bit patterns, so -0.0 against +0.0 and NaNs count); a size
// mismatch counts as more than either size.
template <class T>
size_t differing(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return std::max(a.size(), b.size()) + 1;
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof(T)) != 0;
  return n;
}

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

// One object of the given triangles in window units: the camera maps model (x, y) to pixels
// exactly (left=0, right=width, bottom=0, top=height) and model z 0 to window depth 0.5, z = +-2
// to the near and far planes; normals +z, scale 1; texture coordinates 0, or with
// `uvs_from_position` (x / width, y / height), so that a texture spans the frame.
inline LoadedScene window_units_scene(const std::vector<std::array<glm::vec3, 3>>& tris, int width, int height,
                                      bool uvs_from_position = false) {
  LoadedScene s;
  s.scene.width = width, s.scene.height = height;
  s.scene.camera.left = 0.0f, s.scene.camera.right = float(width);
  s.scene.camera.bottom = 0.0f, s.scene.camera.top = float(height);
  auto mesh = std::make_shared<Mesh>();
  mesh->name = "window-units";
  for (const auto& t : tris) {
    const std::uint32_t base = std::uint32_t(mesh->positions.size());
    for (const glm::vec3& p : t) {
      mesh->positions.push_back(p);
      mesh->normals.push_back(glm::vec3(0, 0, 1));
      mesh->uvs.push_back(uvs_from_position ? glm::vec2(p.x / float(width), p.y / float(height)) : glm::vec2(0.0f));
    }
    mesh->triangles.push_back(glm::uvec3(base, base + 1, base + 2));
  }
  mesh->file_positions = mesh->positions.size();
  mesh->has_uvs = uvs_from_position;
  LoadedObject o;
  o.desc.scale = glm::vec3(1.0f);
  o.mesh = mesh;
  s.objects.push_back(o);
  s.scene.objects.push_back(o.desc);
  return s;
}

// (Appended rather than `std::string(A) + "/" + b`, on which GCC 12 -O2 reports a bogus -Warray-bounds.)
inline std::string asset(const std::string& relative) {
  std::string path = RASTER_ASSET_DIR;
  path += '/';
  path += relative;
  return path;
}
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

// Whether the frame plan (or a backend) left `item` out of the frame (RenderStats::left_out).
inline bool has_left_out(const RenderStats& s, const std::string& item) {
  return std::any_of(s.left_out.begin(), s.left_out.end(), [&](const LeftOut& l) { return l.item == item; });
}

}  // namespace ro::test
