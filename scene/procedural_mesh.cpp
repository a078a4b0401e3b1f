#include "procedural_mesh.h"

#include <algorithm>
#include <regex>

#include "errors.h"

namespace ro {
namespace {

Mesh grid(const std::string& name, long long w, long long h) {
  Mesh mesh;
  mesh.name = name.substr(std::string(PROCEDURAL_PREFIX).size());
  mesh.path = name;
  mesh.has_uvs = true;
  // Square cells; the longer side spans [-0.6, 0.6] like a normalised OBJ. Positions are
  // computed in double and rounded once, so a vertex does not depend on the order of the loop.
  const double cell = double(NORMALISED_MESH_SIZE) / double(std::max(w, h));
  const size_t vertices = size_t(w + 1) * size_t(h + 1);
  mesh.positions.reserve(vertices), mesh.normals.reserve(vertices), mesh.uvs.reserve(vertices);
  for (long long j = 0; j <= h; ++j)
    for (long long i = 0; i <= w; ++i) {
      mesh.positions.emplace_back(float((double(i) - 0.5 * double(w)) * cell),
                                  float((double(j) - 0.5 * double(h)) * cell), 0.0f);
      mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
      mesh.uvs.emplace_back(float(double(i) / double(w)), float(double(j) / double(h)));
    }
  mesh.file_positions = vertices;
  mesh.triangles.reserve(size_t(2 * w * h));
  auto at = [&](long long i, long long j) { return unsigned(j * (w + 1) + i); };
  for (long long j = 0; j < h; ++j)
    for (long long i = 0; i < w; ++i) {
      mesh.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return mesh;
}

}  // namespace

bool is_procedural_mesh(const std::string& name) { return name.rfind(PROCEDURAL_PREFIX, 0) == 0; }

Mesh make_procedural_mesh(const std::string& name) {
  std::smatch m;
  const std::string rest = name.substr(std::min(name.size(), std::string(PROCEDURAL_PREFIX).size()));
  if (!is_procedural_mesh(name) || !std::regex_match(rest, m, std::regex(R"(([a-z]+):(.*))")))
    input_error(name, "expected procedural:KIND:PARAMETERS, such as procedural:grid:1000x500");
  if (m[1] != "grid") input_error(name, "unknown procedural mesh '" + m[1].str() + "' (known: grid)");
  std::smatch size;
  const std::string parameters = m[2];
  if (!std::regex_match(parameters, size, std::regex(R"((\d{1,8})x(\d{1,8}))")))
    input_error(name, "expected grid:WxH with W and H cells, such as grid:1000x500");
  const long long w = std::stoll(size[1]), h = std::stoll(size[2]);
  if (w < 1 || h < 1) input_error(name, "a grid needs at least 1x1 cells");
  if (2 * w * h > (long long)MAX_TRIANGLES)
    input_error(name, std::to_string(2 * w * h) + " triangles, more than 2^24");
  return grid(name, w, h);
}

}  // namespace ro
