// Culling counts in a compare: they are integer decisions like coverage, so where coverage must
// agree exactly (its threshold is 0 pixels, as under --strict and in CI), so must every count.
#pragma once
#include <string>
#include <vector>

#include "frame_result.h"
#include "report.h"

namespace ro {

// One failure line when the counts differ and the coverage threshold is 0 pixels, else none.
inline std::vector<std::string> count_failures(const RenderStats& reference, const RenderStats& test,
                                               const Thresholds& t) {
  const Threshold& coverage = t.per_class[int(DiffClass::coverage)];
  if (!coverage.pixels || *coverage.pixels > 0 || reference.same_counts(test)) return {};
  return {"counts differ (triangles " + std::to_string(reference.triangles) + " vs " + std::to_string(test.triangles) +
          "; back-facing/degenerate/outside/clipped/non-finite " + reference.counts() + " vs " + test.counts() + ")"};
}

}  // namespace ro
