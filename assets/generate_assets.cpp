// Generates the project's own assets, so the default scene needs nothing from outside the repo:
//   meshes/cube.obj        24 vertices with positions, texture coordinates and normals
//   meshes/torus_knot.obj  a (2,3) torus knot tube: curved, self-occluding (needs the depth buffer)
//   textures/checker.tex   the procedural texture in the seed's .tex format ...
//   textures/checker.png   ... and as PNG
// Usage: raster_make_assets OUTPUT_DIR. The committed files are this program's output; a test
// regenerates them and compares byte for byte.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "image_io.h"
#include "texture.h"

namespace {

constexpr float PI = 3.14159265358979f;

struct ObjWriter {
  std::string text;
  void line(const char* format, float a, float b, float c = 0.0f) {
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, format, a, b, c);
    text += buffer;
  }
  void face(int a, int b, int c) {  // 1-based, same index for v, vt and vn
    text += "f " + std::to_string(a) + "/" + std::to_string(a) + "/" + std::to_string(a) + " " +
            std::to_string(b) + "/" + std::to_string(b) + "/" + std::to_string(b) + " " +
            std::to_string(c) + "/" + std::to_string(c) + "/" + std::to_string(c) + "\n";
  }
};

std::string cube_obj() {
  ObjWriter w;
  w.text = "# raster-oracle cube: 24 vertices (4 per face) with positions, texture coordinates, normals\n";
  // Each face: outward normal n, and two in-plane axes u, v with u x v = n (counter-clockwise seen from outside).
  const glm::vec3 faces[6][3] = {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
                                 {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                 {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
  const float corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& f : faces)
    for (const auto& c : corner) {
      glm::vec3 p = f[0] + f[1] * (2 * c[0] - 1) + f[2] * (2 * c[1] - 1);
      w.line("v %.6f %.6f %.6f\n", p.x, p.y, p.z);
    }
  for (int f = 0; f < 6; ++f)
    for (const auto& c : corner) w.line("vt %.6f %.6f\n", c[0], c[1]);
  for (const auto& f : faces)
    for (int i = 0; i < 4; ++i) w.line("vn %.6f %.6f %.6f\n", f[0].x, f[0].y, f[0].z);
  for (int f = 0; f < 6; ++f) {
    const int b = 4 * f + 1;
    w.face(b, b + 1, b + 2);
    w.face(b, b + 2, b + 3);
  }
  return w.text;
}

// Centre line of the (p, q) = (2, 3) torus knot.
glm::vec3 knot(float t) {
  const float r = 2.0f + std::cos(3.0f * t);
  return {r * std::cos(2.0f * t), r * std::sin(2.0f * t), -std::sin(3.0f * t)};
}

std::string torus_knot_obj() {
  const int along = 256, around = 16;
  const float tube = 0.45f;
  ObjWriter w;
  w.text = "# raster-oracle torus knot (2,3): a tube around a knotted curve, with normals and UVs\n";
  std::vector<glm::vec3> normals;
  for (int i = 0; i <= along; ++i) {
    const float t = 2.0f * PI * float(i % along) / float(along);
    const glm::vec3 c = knot(t);
    const glm::vec3 tangent = glm::normalize(knot(t + 1e-3f) - knot(t - 1e-3f));
    // A frame that turns with the curve: the direction to the torus's core circle, made
    // perpendicular to the tangent.
    const glm::vec3 core = glm::vec3(2.0f * std::cos(2.0f * t), 2.0f * std::sin(2.0f * t), 0.0f);
    glm::vec3 n = c - core;
    n = glm::normalize(n - tangent * glm::dot(n, tangent));
    const glm::vec3 b = glm::cross(tangent, n);
    for (int j = 0; j <= around; ++j) {
      const float a = 2.0f * PI * float(j % around) / float(around);
      const glm::vec3 normal = n * std::cos(a) + b * std::sin(a);
      const glm::vec3 p = c + normal * tube;
      w.line("v %.6f %.6f %.6f\n", p.x, p.y, p.z);
      normals.push_back(normal);
    }
  }
  for (int i = 0; i <= along; ++i)
    for (int j = 0; j <= around; ++j) w.line("vt %.6f %.6f\n", float(i) / float(along), float(j) / float(around));
  for (const glm::vec3& n : normals) w.line("vn %.6f %.6f %.6f\n", n.x, n.y, n.z);
  // (t, angle) runs with tangent x normal direction ordering; this order is counter-clockwise
  // seen from outside the tube, checked by the cube-and-knot culling tests.
  auto index = [&](int i, int j) { return i * (around + 1) + j + 1; };
  for (int i = 0; i < along; ++i)
    for (int j = 0; j < around; ++j) {
      w.face(index(i, j), index(i, j + 1), index(i + 1, j + 1));
      w.face(index(i, j), index(i + 1, j + 1), index(i + 1, j));
    }
  return w.text;
}

// 256x256 checker of 8x8 squares, hue running along s, dark squares a darker shade of it.
ro::Texture checker_texture() {
  const int size = 256;
  ro::Texture t{"checker", size, size, std::vector<std::uint8_t>(size * size * 3)};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float h = float(x) / float(size) * 6.0f;
      const glm::vec3 hue = glm::clamp(glm::vec3(std::fabs(h - 3.0f) - 1.0f, 2.0f - std::fabs(h - 2.0f),
                                                 2.0f - std::fabs(h - 4.0f)), 0.0f, 1.0f);
      const bool light = ((x / 32) + (y / 32)) % 2 == 0;
      const glm::vec3 c = light ? 0.35f + 0.65f * hue : 0.25f * hue + 0.08f;
      for (int k = 0; k < 3; ++k) t.rgb[(y * size + x) * 3 + k] = std::uint8_t(c[k] * 255.0f + 0.5f);
    }
  return t;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: raster_make_assets OUTPUT_DIR\n";
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path out = argv[1];
  fs::create_directories(out / "meshes");
  fs::create_directories(out / "textures");
  write_text(out / "meshes" / "cube.obj", cube_obj());
  write_text(out / "meshes" / "torus_knot.obj", torus_knot_obj());
  const ro::Texture checker = checker_texture();
  ro::write_tex((out / "textures" / "checker.tex").string(), checker);
  std::vector<std::uint32_t> rgba(checker.rgb.size() / 3);
  for (size_t i = 0; i < rgba.size(); ++i)
    rgba[i] = checker.rgb[3 * i] | checker.rgb[3 * i + 1] << 8 | checker.rgb[3 * i + 2] << 16 | 0xff000000u;
  ro::write_files_atomically({{(out / "textures" / "checker.png").string(),
                               ro::encode_png(checker.width, checker.height, rgba)}});
  std::cout << "wrote the project's assets to " << out.string() << "\n";
  return 0;
}
