// Does a numeric variant's triangle cover one pixel centre? The same decision the variant
// renderer (variant_renderer.cpp) makes while it walks the triangle, asked for a single pixel,
// so the study can count cracks and overlaps between neighbours (test_numeric_variants checks
// the two agree on every pixel).
#pragma once
#include <glm/glm.hpp>

#include "numeric_variant.h"

namespace ro {

// w: the triangle's window coordinates, finite, in its drawing order; width x height: the target.
// False for a culled (back-facing, degenerate, outside) triangle.
bool variant_covers(const NumericVariant& v, const glm::vec3 w[3], int width, int height, int px, int py);

}  // namespace ro
