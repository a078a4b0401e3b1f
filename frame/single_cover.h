// Whether no pixel can be covered twice by a mesh's front-facing triangles in this frame, so the
// depth test cannot change the result (docs/numerics.md, "Leaving out: the depth test").
#pragma once
#include <string>

#include <glm/glm.hpp>

#include "fixed_grid.h"
#include "mesh.h"

namespace ro {

// Decided exactly on the snapped window positions the rasterizer will use: the boundary of
// the front-facing triangles (their directed edges, opposite pairs cancelled) must be one
// convex counter-clockwise loop that turns once. Its winding number, 1 inside and 0 outside,
// is then the number of front-facing triangles covering every sample (with the top-left rule,
// a consistent infinitesimal shift of the sample). Returns "" when that holds, else why not.
// Snapped to `grid`, as the frame's triangle setup snaps.
std::string fronts_cover_once(const Mesh& mesh, const glm::mat4& model_to_window, const FixedGrid& grid = {});

}  // namespace ro
