#include "report_json.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace ro {
namespace {

using nlohmann::json;

json stats_json(const DiffStats& s) {
  json max = json::object();
  const char* channels[3] = {"r", "g", "b"};
  for (int c = 0; c < 3; ++c)
    max[channels[c]] = {{"value", s.max_abs[c]}, {"x", s.max_at[c][0]}, {"y", s.max_at[c][1]}};
  return {{"pixels", s.pixels},
          {"percent", s.percent},
          {"max_abs", max},
          {"mean_abs", s.mean_abs},
          {"rms", s.rms},
          {"psnr_db", std::isfinite(s.psnr_db) ? json(s.psnr_db) : json(nullptr)}};  // null: identical
}

json threshold_json(const Threshold& t) {
  json j = json::object();
  if (t.pixels) j["pixels"] = *t.pixels;
  if (t.percent) j["percent"] = *t.percent;
  return j;
}

json example_json(const DiffExample& e) {
  auto side = [&](int k) {
    const json winner = e.winner[k] < 0 ? json(nullptr)
                                        : json{{"object", e.winner[k] >> 32}, {"triangle", e.winner[k] & 0xffffffff}};
    return json{{"rgb", {e.colour[k] & 0xff, (e.colour[k] >> 8) & 0xff, (e.colour[k] >> 16) & 0xff}},
                {"depth", e.depth[k]},
                {"winner", winner},
                {"texel", e.texel[k] < 0 ? json(nullptr) : json(e.texel[k])}};
  };
  return {{"x", e.x}, {"y", e.y}, {"class", DIFF_CLASS_NAMES[int(e.cls)]}, {"reference", side(0)}, {"test", side(1)}};
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json verdicts_json(const CaseVerdicts& v) {
  if (!v.judged) return {{"rules", nullptr}, {"judged", false}, {"reason", v.not_judged}};
  json by_rule = json::object();
  for (const Rule& r : all_rules())
    if (v.by_rule[size_t(r.id)]) by_rule[r.name] = v.by_rule[size_t(r.id)];
  json pixels = json::array();
  for (const PixelVerdict& p : v.pixels)
    pixels.push_back({{"x", p.x}, {"y", p.y}, {"class", DIFF_CLASS_NAMES[int(p.cls)]},
                      {"verdict", rule(p.rule).allows ? "allowed" : "error"}, {"rule", rule(p.rule).name},
                      {"figure", number_or_null(p.figure)}});
  const RuleParameters& q = v.parameters;
  return {{"rules", RULE_SET_NAMES[int(v.rules)]},
          {"judged", true},
          {"parameters", {{"subpixel_bits", q.subpixel_bits}, {"subtexel_bits", q.subtexel_bits},
                          {"depth_mantissa_bits", q.depth_mantissa_bits}, {"viewport_ulps", q.viewport_ulps},
                          {"depth_r_units", q.depth_r_units}, {"cut_relative", q.cut_relative},
                          {"near_relative", q.near_relative}, {"divide_r_units", q.divide_r_units}}},
          {"errors", v.errors},
          {"allowed", v.allowed},
          {"by_rule", by_rule},
          {"pixels", pixels}};
}

json case_json(const CaseReport& c) {
  json classes = json::object();
  for (int k = 1; k < DIFF_CLASS_COUNT; ++k) classes[DIFF_CLASS_NAMES[k]] = stats_json(c.diff.per_class[k]);
  json examples = json::array();
  for (const DiffExample& e : c.diff.examples) examples.push_back(example_json(e));
  json backends = json::array();
  for (const BackendFigures& b : c.backends)
    backends.push_back(b.rendered ? json{{"backend", b.backend}, {"triangles", b.triangles}, {"culled", b.culled}, {"ms", b.ms}}
                                  : json{{"backend", b.backend}, {"triangles", nullptr}, {"culled", nullptr}, {"ms", nullptr}});
  return {{"index", c.index},
          {"name", c.name},
          {"scene", c.scene},
          {"mode", c.mode},
          {"angle_deg", c.angle_deg},
          {"width", c.diff.width},
          {"height", c.diff.height},
          {"passed", c.passed()},
          {"failures", c.failures},
          {"verdicts", verdicts_json(c.verdicts)},
          {"has_winners", c.diff.has_winners},
          {"differing", stats_json(c.diff.all)},
          {"classes", classes},
          {"depth", {{"differing", c.diff.depth_differing}, {"max_abs", c.diff.depth_max_abs}}},
          {"examples", examples},
          {"backends", backends},
          {"files", {{"reference", c.reference_png}, {"test", c.test_png}, {"heatmap", c.heatmap_png}, {"mask", c.mask_png},
                     {"probe", c.probe_js.empty() ? json(nullptr) : json(c.probe_js)}}}};
}

}  // namespace

std::string report_json(const RunReport& r) {
  json thresholds = json::object();
  for (int k = 1; k < DIFF_CLASS_COUNT; ++k) thresholds[DIFF_CLASS_NAMES[k]] = threshold_json(r.thresholds.per_class[k]);
  const size_t failed = r.failed();
  json cases = json::array();
  for (const CaseReport& c : r.cases) cases.push_back(case_json(c));
  const json j = {{"schema", REPORT_SCHEMA},
                  {"version", REPORT_SCHEMA_VERSION},
                  {"reference_backend", r.reference_backend},
                  {"test_backend", r.test_backend},
                  {"scene_set", r.scene_set},
                  {"shard", {{"index", r.shard.index}, {"count", r.shard.count}}},
                  {"thresholds", thresholds},
                  {"rules", r.rules.empty() ? json(nullptr) : json(r.rules)},
                  {"summary", {{"cases", r.cases.size()}, {"failed", failed}, {"passed", r.cases.size() - failed}}},
                  {"cases", cases}};
  return j.dump(2) + "\n";
}

}  // namespace ro
