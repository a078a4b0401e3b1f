// The `vulkan` rules for wireframe lines (docs/verdicts.md, "lines"): VK_EXT_line_rasterization's
// Bresenham lines allow a fragment one unit from the diamond-exit rule's, so a lit pixel is
// allowed within one unit of a pixel an outline's diamond-exit line could produce (1.5 pixels
// from the line along the minor axis, one past an end), and a missing one where the test lit a
// pixel within one unit of it.
#pragma once
#include "diff.h"
#include "geometry_bins.h"
#include "verdicts.h"

namespace ro {

class LineJudge {
 public:
  LineJudge(const FrameGeometry& g, const RuleParameters& p);
  PixelVerdict judge(DiffClass cls, const FrameData& ref, const FrameData& test, std::size_t i, int x, int y) const;

 private:
  // The smallest deviation (judge_lines.cpp) of (x, y) from an outline that `accept`s.
  template <class Accept>
  double distance(int x, int y, Accept accept) const;
  const FrameGeometry& g_;
  RuleParameters p_;
  GeometryBins bins_;
};

}  // namespace ro
