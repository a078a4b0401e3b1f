#include "verdicts.h"

#include <cstdio>
#include <limits>
#include <memory>

#include "judge_fill.h"
#include "judge_lines.h"

namespace ro {

std::string CaseVerdicts::summary(std::size_t differing) const {
  if (!judged) return "differing " + std::to_string(differing) + ": no verdicts (" + not_judged + ")";
  std::string s = "differing " + std::to_string(differing) + ": errors " + std::to_string(errors) + ", allowed " +
                  std::to_string(allowed);
  std::string allowed_by, errors_by;
  for (const Rule& r : all_rules()) {
    const std::size_t n = by_rule[size_t(r.id)];
    if (!n) continue;
    std::string& list = r.allows ? allowed_by : errors_by;
    list += (list.empty() ? "" : ", ") + std::string(r.name) + " " + std::to_string(n);
  }
  if (!allowed_by.empty()) s += " (by rule " + allowed_by + ")";
  if (!errors_by.empty()) s += "; errors by rule " + errors_by;
  return s;
}

CaseVerdicts unjudged_case(const std::string& why) {
  CaseVerdicts v;
  v.not_judged = why;
  return v;
}

CaseVerdicts judge_case(const PairDiff& diff, const FrameData& reference, const FrameData& test, const FrameGeometry& geometry,
                        RuleSet rules, const RuleParameters& parameters, unsigned classes) {
  CaseVerdicts v;
  v.rules = rules, v.judged = true, v.parameters = parameters;
  v.rule_at.assign(diff.classes.size(), 0);
  v.figure_at.assign(diff.classes.size(), std::numeric_limits<float>::quiet_NaN());
  // The judges (their tile indexes) are built on the first differing pixel only.
  std::unique_ptr<FillJudge> fill;
  std::unique_ptr<LineJudge> lines;
  for (int y = 0; y < diff.height; ++y)
    for (int x = 0; x < diff.width; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(diff.width) + std::size_t(x);
      const DiffClass cls = diff.classes[i];
      if (cls == DiffClass::same || !(classes >> unsigned(cls) & 1u)) continue;
      PixelVerdict p;
      if (rules == RuleSet::contract) {
        p.x = x, p.y = y, p.cls = cls, p.rule = RuleId::contract_exact, p.figure = diff.magnitude[i];
      } else if (geometry.mode == Mode::wireframe) {
        if (!lines) lines = std::make_unique<LineJudge>(geometry, parameters);
        p = lines->judge(cls, reference, test, i, x, y);
      } else {
        if (!fill) fill = std::make_unique<FillJudge>(geometry, parameters);
        p = fill->judge(cls, reference, test, i, x, y);
      }
      const bool allowed = rule(p.rule).allows;
      ++(allowed ? v.allowed : v.errors);
      ++v.by_rule[size_t(p.rule)];
      v.rule_at[i] = std::uint8_t(int(p.rule) + 1);
      v.figure_at[i] = float(p.figure);
      if (v.pixels.size() < VERDICT_PIXELS_LISTED) v.pixels.push_back(p);
    }
  return v;
}

}  // namespace ro
