#include "procedural_mesh.h"

#include <algorithm>
#include <cmath>

#include "errors.h"
#include "text_parse.h"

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

// N counter-clockwise triangles around the origin, the disc of radius 0.6: long shared edges
// through one vertex at every angle, with coordinates that are not dyadic (cos, sin).
Mesh fan(const std::string& name, long long n) {
  Mesh mesh;
  mesh.name = name.substr(std::string(PROCEDURAL_PREFIX).size());
  mesh.path = name;
  mesh.has_uvs = true;
  const double pi = 3.14159265358979323846;
  auto add = [&](double x, double y) {
    mesh.positions.emplace_back(float(x), float(y), 0.0f);
    mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
    mesh.uvs.emplace_back(float(0.5 + x / 1.2), float(0.5 + y / 1.2));
  };
  add(0.0, 0.0);
  for (long long i = 0; i < n; ++i) add(0.6 * std::cos(2.0 * pi * double(i) / double(n)), 0.6 * std::sin(2.0 * pi * double(i) / double(n)));
  for (long long i = 0; i < n; ++i) mesh.triangles.emplace_back(0u, unsigned(1 + i), unsigned(1 + (i + 1) % n));
  mesh.file_positions = mesh.positions.size();
  return mesh;
}

}  // namespace

bool is_procedural_mesh(const std::string& name) { return name.rfind(PROCEDURAL_PREFIX, 0) == 0; }

Mesh make_procedural_mesh(const std::string& name) {
  const std::string_view rest = std::string_view(name).substr(std::min(name.size(), std::string(PROCEDURAL_PREFIX).size()));
  const std::size_t colon = rest.find(':');
  const std::string_view kind = rest.substr(0, colon);
  if (!is_procedural_mesh(name) || colon == std::string_view::npos || kind.empty() ||
      kind.find_first_not_of("abcdefghijklmnopqrstuvwxyz") != std::string_view::npos)
    input_error(name, "expected procedural:KIND:PARAMETERS, such as procedural:grid:1000x500");
  const std::string_view parameters = rest.substr(colon + 1);
  if (kind == "fan") {
    long long n = 0;
    if (!parse_digits(parameters, 8, n)) input_error(name, "expected fan:N with N triangles, such as fan:2000");
    if (n < 3 || n > (long long)MAX_TRIANGLES) input_error(name, "a fan needs 3 to 2^24 triangles");
    return fan(name, n);
  }
  if (kind != "grid") input_error(name, "unknown procedural mesh '" + std::string(kind) + "' (known: grid, fan)");
  long long w = 0, h = 0;
  if (!parse_digits_pair(parameters, 'x', 8, w, h))
    input_error(name, "expected grid:WxH with W and H cells, such as grid:1000x500");
  if (w < 1 || h < 1) input_error(name, "a grid needs at least 1x1 cells");
  if (2 * w * h > (long long)MAX_TRIANGLES)
    input_error(name, std::to_string(2 * w * h) + " triangles, more than 2^24");
  return grid(name, w, h);
}

}  // namespace ro
