// What a mesh's shape allows a frame to leave out, decided once at load: its vertices welded by
// position, whether it is closed, whether it is convex (both exactly), and its bounding box.
// frame/frame_plan.h uses them; see docs/numerics.md, "Leaving out".
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace ro {

struct Mesh;

struct MeshShape {
  bool analysed = false;
  // One id per distinct model position (render vertices that differ only in their normal or
  // texture coordinate share it), per render vertex.
  std::vector<std::uint32_t> welded;
  std::uint32_t welded_count = 0;
  // Closed: every directed edge (by welded ids) appears exactly once and its reverse exactly
  // once, so the surface is a consistently oriented 2-manifold without boundary.
  bool closed = false;
  // Convex: closed, and no welded vertex lies in front of any face's plane (exact sign of the
  // 3x3 determinant, a double filter with GMP rationals where it cannot decide).
  bool convex = false;
  std::string why_not_convex;  // "" when convex
  glm::vec3 lo{0.0f}, hi{0.0f};  // bounding box of the positions
};

// Fills mesh.shape. Meshes with faces x welded vertices above 2^24 are not checked for
// convexity (said in why_not_convex).
void analyse_shape(Mesh& mesh);

}  // namespace ro
