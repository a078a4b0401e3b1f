// OBJ loading through tinyobjloader, plus the checks it does not make: tinyobjloader reads an
// unparsable number as 0 and does not range-check face indices, so both are checked here.
#include <tiny_obj_loader.h>

#include <array>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "errors.h"
#include "mesh.h"

namespace ro {
namespace {

// A number as tinyobjloader reads it: decimal digits, sign, point and exponent only. strtod alone
// would also accept "nan", "inf" and hex, which tinyobjloader silently reads as 0.
bool parses_as_number(const std::string& token) {
  if (token.empty() || token.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  char* end = nullptr;
  std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

// NaN, infinity, or beyond float32 (where tinyobjloader's value becomes infinite).
bool non_finite_number(const std::string& token) {
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && !(std::fabs(value) <= double(FLT_MAX));
}

// One face corner, "v", "v/vt", "v//vn" or "v/vt/vn", against the v, vt and vn lines read so far
// (`counts`), resolving negative indices relative to them as tinyobjloader does. Returns the
// problem, or "" when it is fine. tinyobjloader itself neither range-checks indices nor rejects
// "3.7" (read as 3), and a relative vt or vn index before the start can resolve to -1, its
// "absent" value, so a bad index would silently drop the file's texture coordinates or normals.
std::string corner_problem(const std::string& corner, const std::array<long long, 3>& counts) {
  static const char* const names[3] = {"positions", "texture coordinates", "normals"};
  std::array<std::string, 3> parts;
  size_t count = 0;
  for (size_t start = 0;; ++count) {
    const size_t slash = corner.find('/', start);
    if (count == 3) return "malformed face corner '" + corner + "'";
    parts[count] = corner.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  for (size_t i = 0; i <= count; ++i) {
    const std::string& p = parts[i];
    if (p.empty() && i == 1 && count == 2) continue;  // v//vn
    const size_t sign = !p.empty() && p[0] == '-' ? 1 : 0;  // 1..18 digits: std::stoll cannot overflow
    if (p.size() <= sign || p.size() > sign + 18 || p.find_first_not_of("0123456789", sign) != std::string::npos)
      return "malformed face corner '" + corner + "'";
    const long long index = std::stoll(p);
    if (index == 0) return "index 0 in face corner '" + corner + "' (OBJ indices start at 1)";
    const long long resolved = index > 0 ? index - 1 : counts[i] + index;
    if (resolved < 0 || resolved >= counts[i])
      return "face index out of range: '" + corner + "' refers to " + names[i] + " " + p + " but " +
             std::to_string(counts[i]) + " are defined before this line";
  }
  return "";
}

// Rejects vertex lines whose numbers do not parse or are not finite, faces with fewer than three
// corners and corners with bad indices, with the line number, before tinyobjloader would read
// them as zeros or out-of-range indices.
void check_obj_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) input_error(path, "cannot open file");
  std::array<long long, 3> counts{0, 0, 0};  // v, vt, vn lines so far
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string keyword, token;
    words >> keyword;
    std::vector<std::string> tokens;
    while (words >> token) tokens.push_back(token);
    const std::string where = path + ":" + std::to_string(number);
    size_t min_count = 0, max_count = 0;
    if (keyword == "v") min_count = 3, max_count = 7, ++counts[0];  // x y z [w] or x y z r g b
    else if (keyword == "vt") min_count = 1, max_count = 3, ++counts[1];
    else if (keyword == "vn") min_count = 3, max_count = 3, ++counts[2];
    else if (keyword == "f") {
      if (tokens.size() < 3) input_error(where, "face with fewer than 3 vertices");
      for (const std::string& corner : tokens)
        if (std::string problem = corner_problem(corner, counts); !problem.empty()) input_error(where, problem);
    }
    if (max_count == 0) continue;
    for (const std::string& t : tokens)
      if (non_finite_number(t)) input_error(where, "value '" + t + "' is NaN, infinite or too large for a 32-bit float");
    bool ok = tokens.size() >= min_count && tokens.size() <= max_count;
    for (const std::string& t : tokens) ok = ok && parses_as_number(t);
    if (!ok) input_error(where, "malformed line '" + line + "'");
  }
}

bool all_finite(const std::vector<tinyobj::real_t>& values) {
  for (float v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

std::string resolve_material_texture(const std::string& obj_path, const std::string& name) {
  if (name.empty()) return "";
  namespace fs = std::filesystem;
  fs::path dir = fs::path(obj_path).parent_path();
  // The shared assets keep textures in ../textures beside meshes/ (SOURCES.md).
  for (const fs::path& candidate : {dir / name, dir / ".." / "textures" / name})
    if (fs::is_regular_file(candidate)) return candidate.lexically_normal().string();
  return "";
}

// v / |v|, or zero for a zero vector. In float32 as the seed's parser does, except where the
// float32 square of the length underflows or overflows (a normal of length 1e-30 or 1e30 in the
// file): there in double, so the normal keeps its direction instead of becoming zero.
glm::vec3 unit_or_zero(glm::vec3 v) {
  const float square = glm::dot(v, v);
  if (square >= FLT_MIN && square <= FLT_MAX) return v / glm::length(v);  // glm::length is sqrt(dot)
  const double exact = glm::length(glm::dvec3(v));
  return exact > 0.0 && std::isfinite(exact) ? glm::vec3(glm::dvec3(v) / exact) : glm::vec3(0.0f);
}

void normalise_positions(Mesh& mesh) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  glm::vec3 extent = hi - lo;
  float largest = std::max(extent.x, std::max(extent.y, extent.z));
  if (!(largest > 0.0f)) input_error(mesh.path, "all vertices are at one point");
  glm::vec3 centre = (lo + hi) * 0.5f;
  float scale = NORMALISED_MESH_SIZE / largest;
  for (glm::vec3& p : mesh.positions) p = (p - centre) * scale;
}

// Averages the unit normals of the faces around each file position (the seed parser's rule).
std::vector<glm::vec3> averaged_position_normals(const tinyobj::attrib_t& attrib,
                                                 const std::vector<tinyobj::index_t>& corners) {
  auto position = [&](int i) {
    return glm::vec3(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
  };
  std::vector<glm::vec3> sums(attrib.vertices.size() / 3, glm::vec3(0.0f));
  for (size_t c = 0; c + 2 < corners.size(); c += 3) {
    int a = corners[c].vertex_index, b = corners[c + 1].vertex_index, d = corners[c + 2].vertex_index;
    const glm::vec3 n = unit_or_zero(glm::cross(position(b) - position(a), position(d) - position(a)));
    sums[a] += n, sums[b] += n, sums[d] += n;  // a degenerate face adds zero: no direction to contribute
  }
  for (glm::vec3& n : sums) n = unit_or_zero(n);
  return sums;
}

}  // namespace

Mesh load_obj(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) input_error(path, "no such file");
  check_obj_lines(path);

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;  // fan triangulation of quads and polygons
  config.vertex_color = false;
  config.mtl_search_path = std::filesystem::path(path).parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config))
    input_error(path, reader.Error().empty() ? "cannot parse" : reader.Error());
  const tinyobj::attrib_t& attrib = reader.GetAttrib();

  Mesh mesh;
  mesh.path = path;
  mesh.name = std::filesystem::path(path).stem().string();
  mesh.file_positions = attrib.vertices.size() / 3;
  if (!all_finite(attrib.vertices)) input_error(path, "a vertex position is NaN or infinite");
  if (!all_finite(attrib.normals)) input_error(path, "a normal is NaN or infinite");
  if (!all_finite(attrib.texcoords)) input_error(path, "a texture coordinate is NaN or infinite");

  std::vector<tinyobj::index_t> corners;
  for (const tinyobj::shape_t& shape : reader.GetShapes())
    corners.insert(corners.end(), shape.mesh.indices.begin(), shape.mesh.indices.end());
  if (corners.empty()) input_error(path, "no faces");
  if (corners.size() % 3 != 0) input_error(path, "faces could not be triangulated");
  if (corners.size() / 3 > MAX_TRIANGLES) input_error(path, "more than 2^24 triangles");

  const int positions = int(attrib.vertices.size() / 3);
  const int normals = int(attrib.normals.size() / 3);
  const int texcoords = int(attrib.texcoords.size() / 2);
  bool every_normal = true, every_uv = true;
  for (const tinyobj::index_t& c : corners) {
    if (c.vertex_index < 0 || c.vertex_index >= positions ||
        c.normal_index >= normals || c.texcoord_index >= texcoords)
      input_error(path, "face index out of range (file has " + std::to_string(positions) +
                            " positions, " + std::to_string(texcoords) + " texture coordinates, " +
                            std::to_string(normals) + " normals)");
    every_normal = every_normal && c.normal_index >= 0;
    every_uv = every_uv && c.texcoord_index >= 0;
  }
  mesh.normals_computed = !every_normal;
  mesh.has_uvs = every_uv;
  std::vector<glm::vec3> computed;
  if (mesh.normals_computed) computed = averaged_position_normals(attrib, corners);

  // One render vertex per distinct corner; with computed normals the normal follows the position.
  std::map<std::tuple<int, int, int>, unsigned> vertex_of_corner;
  std::vector<unsigned> indices;
  indices.reserve(corners.size());
  for (const tinyobj::index_t& c : corners) {
    int n = mesh.normals_computed ? -1 : c.normal_index;
    int t = mesh.has_uvs ? c.texcoord_index : -1;
    auto [it, inserted] = vertex_of_corner.try_emplace({c.vertex_index, t, n}, unsigned(mesh.positions.size()));
    if (inserted) {
      const float* p = &attrib.vertices[3 * c.vertex_index];
      mesh.positions.emplace_back(p[0], p[1], p[2]);
      if (n >= 0) {
        const float* q = &attrib.normals[3 * n];
        mesh.normals.push_back(unit_or_zero(glm::vec3(q[0], q[1], q[2])));
      } else {
        mesh.normals.push_back(computed[c.vertex_index]);
      }
      mesh.uvs.push_back(t >= 0 ? glm::vec2(attrib.texcoords[2 * t], attrib.texcoords[2 * t + 1])
                                : glm::vec2(0.0f));
    }
    indices.push_back(it->second);
  }
  for (size_t i = 0; i < indices.size(); i += 3)
    mesh.triangles.emplace_back(indices[i], indices[i + 1], indices[i + 2]);
  normalise_positions(mesh);

  const auto& materials = reader.GetMaterials();
  if (!materials.empty()) mesh.material_texture = resolve_material_texture(path, materials[0].diffuse_texname);
  return mesh;
}

}  // namespace ro
