// Meshes generated in memory from their name, "procedural:KIND:PARAMETERS", so a scene can draw a
// million triangles without a 50 MB OBJ in the repository (docs/formats.md).
#pragma once
#include <string>

#include "mesh.h"

namespace ro {

inline constexpr const char* PROCEDURAL_PREFIX = "procedural:";

// True when a scene's mesh names a procedural mesh rather than a file.
bool is_procedural_mesh(const std::string& name);

// "procedural:grid:WxH": a flat grid of W x H square cells in the z = 0 plane, two
// counter-clockwise triangles a cell (2*W*H triangles, cell (i, j) holds triangles 2*(j*W + i)
// and 2*(j*W + i) + 1), normals +z, texture coordinates running 0..1 across it, already
// normalised (the longer side spans [-0.6, 0.6]).
// "procedural:fan:N": N triangles around the origin forming the disc of radius 0.6 in z = 0,
// vertices at angles 2 pi i / N (not dyadic: floating-point edge functions round on them).
// Throws InputError naming the mesh for an
// unknown kind, malformed parameters, or more than MAX_TRIANGLES triangles.
Mesh make_procedural_mesh(const std::string& name);

}  // namespace ro
