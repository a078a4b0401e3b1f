// A triangle mesh ready to draw: one array per vertex attribute, indexed triangles.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "mesh_shape.h"

namespace ro {

// Meshes are normalised at load so their bounding box's largest side is this long, centred
// at the origin (DESIGN.md seed default).
inline constexpr float NORMALISED_MESH_SIZE = 1.2f;
// More triangles than this cannot be told apart in the exported id buffer (PFM floats hold
// integers exactly only below 2^24).
inline constexpr size_t MAX_TRIANGLES = size_t(1) << 24;

struct Mesh {
  std::string name;  // file name without directory and extension
  std::string path;
  // Render vertices: one per distinct (position, texture coordinate, normal) corner in the file.
  std::vector<glm::vec3> positions;  // normalised model frame
  std::vector<glm::vec3> normals;    // unit length (or zero for a degenerate neighbourhood)
  std::vector<glm::vec2> uvs;        // all (0,0) when the file has none
  std::vector<glm::uvec3> triangles;
  size_t file_positions = 0;     // `v` lines in the file: the vertex count users see
  bool normals_computed = false; // the file had no (or incomplete) normals
  bool has_uvs = false;
  std::string material_texture;  // map_Kd of its .mtl, resolved to a path, "" if none
  MeshShape shape;               // filled by load_scene (analyse_shape); empty: nothing is assumed
};

// Loads an OBJ (quads and polygons fan-triangulated). Throws InputError naming the file and
// the problem: missing, malformed lines, indices out of range, non-finite values, no faces.
Mesh load_obj(const std::string& path);

}  // namespace ro
