// Cracks and overlaps between neighbours under a numeric variant: for every pair of triangles
// that share an edge and both face the camera, the pixel centres along that edge that lie in
// their union (decided exactly) but neither covers (a hole), or that both cover (a double hit).
// A watertight rasterizer has neither.
#pragma once
#include <cstddef>

#include "numeric_variant.h"
#include "scene.h"

namespace ro {

struct WatertightCounts {
  std::size_t shared_edges = 0;  // pairs checked: both face the camera, exactly, and keep a
                                 // positive area in the variant's own (snapped) geometry
  std::size_t holes = 0;
  std::size_t double_hits = 0;
};

// Neighbours share an edge when they have two vertices at the same model positions (so seams of
// texture coordinates or normals still count). Edges of more than two triangles are skipped.
WatertightCounts count_cracks(const LoadedScene& scene, float angle_deg, const NumericVariant& variant);

}  // namespace ro
