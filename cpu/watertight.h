// Cracks and overlaps between neighbours under a numeric variant: for every pair of triangles
// that share an edge and both face the camera, the pixel centres along that edge that lie in
// their union (decided exactly) but neither covers (a hole), or that both cover (a double hit).
// A watertight rasterizer has neither.
#pragma once
#include <cstddef>

#include "numeric_variant.h"
#include "scene.h"
#include "watertight_counts.h"

namespace ro {

// Neighbours share an edge when they have two vertices at the same model positions (so seams of
// texture coordinates or normals still count). Edges of more than two triangles are skipped.
WatertightCounts count_cracks(const LoadedScene& scene, float angle_deg, const NumericVariant& variant);
// Whether count_cracks can judge the variant on the scene's camera: every variant orthographic;
// perspective, the fixed kinds (their polygons and fan parts; exact's are not counted).
bool cracks_counted(const NumericVariant& variant, const Scene& scene);

}  // namespace ro
