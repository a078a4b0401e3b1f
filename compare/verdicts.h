// Verdicts (DESIGN.md, "Verdicts"; docs/verdicts.md): every differing pixel of a case judged
// from the case's own geometry, allowed by a rule or an error under one, with the figure that
// decides it. Never from limits or from statistics of the backend under test.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "diff.h"
#include "frame_geometry.h"
#include "verdict_rules.h"

namespace ro {

struct PixelVerdict {
  int x = 0, y = 0;  // y up
  DiffClass cls = DiffClass::same;
  RuleId rule = RuleId::contract_exact;
  double figure = 0.0;  // what the rule's `figure` says (subpixels, r units, LSB, texels, pixels)
};

inline PixelVerdict make_verdict(RuleId rule, double figure) {
  PixelVerdict v;
  v.rule = rule, v.figure = figure;
  return v;
}

inline constexpr std::size_t VERDICT_PIXELS_LISTED = 1000;

struct CaseVerdicts {
  RuleSet rules = RuleSet::contract;
  bool judged = false;
  std::string not_judged;  // why there are no verdicts ("" when judged)
  RuleParameters parameters;
  std::size_t errors = 0, allowed = 0;
  std::array<std::size_t, RULE_COUNT> by_rule{};
  std::vector<PixelVerdict> pixels;    // the first VERDICT_PIXELS_LISTED judged pixels, in row order
  // Per pixel, dropped once the images are written (the mask and the magnifier read them):
  std::vector<std::uint8_t> rule_at;   // 0 same, else RuleId + 1
  std::vector<float> figure_at;        // the rule's figure, NaN where the pixel is the same
  // "differing N: errors E, allowed A (by rule coverage.snapping 3, ...)"
  std::string summary(std::size_t differing) const;
};

CaseVerdicts unjudged_case(const std::string& why);

// Judges every pixel `diff` found differing. `reference` and `test` are the frames diff was
// taken from; `geometry` the case's frame after the vertex stage. `classes` (bit 1 << DiffClass):
// only those classes are judged (the study judges its wrong pixels alone); the others are left
// without a verdict and out of the counts.
inline constexpr unsigned ALL_CLASSES = ~0u;
CaseVerdicts judge_case(const PairDiff& diff, const FrameData& reference, const FrameData& test,
                        const FrameGeometry& geometry, RuleSet rules, const RuleParameters& parameters,
                        unsigned classes = ALL_CLASSES);

}  // namespace ro
