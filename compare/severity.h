// The worst class of disagreement in a case, for the HTML matrix and the magnifier's region:
// coverage, then visibility (integer decisions), then texel, larger shading, 1-LSB shading.
#pragma once
#include "diff.h"

namespace ro {

inline constexpr DiffClass SEVERITY_ORDER[] = {DiffClass::coverage, DiffClass::visibility, DiffClass::texel,
                                               DiffClass::shading_more, DiffClass::shading_1lsb};

// DiffClass::same when the two frames agree on every pixel.
inline DiffClass worst_class(const PairDiff& d) {
  for (DiffClass c : SEVERITY_ORDER)
    if (d.per_class[size_t(c)].pixels) return c;
  return DiffClass::same;
}

}  // namespace ro
