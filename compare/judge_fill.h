// The `vulkan` rules for filled triangles (docs/verdicts.md): coverage, visibility, shading and
// texel verdicts for one differing pixel from the triangles that can reach its sample.
#pragma once
#include <unordered_set>

#include "diff.h"
#include "geometry_bins.h"
#include "verdicts.h"

namespace ro {

class FillJudge {
 public:
  FillJudge(const FrameGeometry& g, const RuleParameters& p);
  // Pixel (x, y), index i, of class `cls` between `ref` and `test`.
  PixelVerdict judge(DiffClass cls, const FrameData& ref, const FrameData& test, std::size_t i, int x, int y) const;

 private:
  const FrameGeometry& g_;
  RuleParameters p_;
  GeometryBins bins_;
  std::unordered_set<std::int64_t> winners_;
};

}  // namespace ro
