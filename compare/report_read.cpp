#include "report_read.h"

#include <nlohmann/json.hpp>

#include <limits>

#include "errors.h"
#include "json_reader.h"
#include "report_json.h"

namespace ro {
namespace {

using nlohmann::json;

DiffStats read_stats(const json& j) {
  DiffStats s;
  s.pixels = j.at("pixels").get<std::size_t>();
  s.percent = j.at("percent").get<double>();
  const char* channels[3] = {"r", "g", "b"};
  for (int c = 0; c < 3; ++c) {
    const json& m = j.at("max_abs").at(channels[c]);
    s.max_abs[size_t(c)] = m.at("value").get<int>();
    s.max_at[size_t(c)] = {m.at("x").get<int>(), m.at("y").get<int>()};
  }
  s.mean_abs = j.at("mean_abs").get<double>();
  s.rms = j.at("rms").get<double>();
  s.psnr_db = j.at("psnr_db").is_null() ? std::numeric_limits<double>::infinity() : j.at("psnr_db").get<double>();
  return s;
}

std::optional<double> optional_number(const json& j, const char* key) {
  return j.contains(key) ? std::optional<double>(j[key].get<double>()) : std::nullopt;
}

DiffClass class_named(const std::string& name) {
  for (int k = 1; k < DIFF_CLASS_COUNT; ++k)
    if (name == DIFF_CLASS_NAMES[size_t(k)]) return DiffClass(k);
  throw std::out_of_range("unknown class " + name);
}

DiffExample read_example(const json& j) {
  DiffExample e;
  e.x = j.at("x").get<int>(), e.y = j.at("y").get<int>();
  e.cls = class_named(j.at("class").get<std::string>());
  const char* sides[2] = {"reference", "test"};
  for (int k = 0; k < 2; ++k) {
    const json& s = j.at(sides[k]);
    const json& rgb = s.at("rgb");
    e.colour[k] = rgb.at(0).get<std::uint32_t>() | rgb.at(1).get<std::uint32_t>() << 8 |
                  rgb.at(2).get<std::uint32_t>() << 16 | 0xff000000u;
    e.depth[k] = s.at("depth").get<float>();
    const json& w = s.at("winner");
    e.winner[k] = w.is_null() ? -1 : (w.at("object").get<std::int64_t>() << 32) | w.at("triangle").get<std::int64_t>();
    e.texel[k] = s.at("texel").is_null() ? -1 : s.at("texel").get<std::int64_t>();
  }
  return e;
}

BackendFigures read_backend(const json& j) {
  BackendFigures b;
  b.backend = j.at("backend").get<std::string>();
  b.rendered = !j.at("ms").is_null();
  if (b.rendered) {
    b.triangles = j.at("triangles").get<std::size_t>(), b.culled = j.at("culled").get<std::size_t>();
    b.ms = j.at("ms").get<double>();
  }
  return b;
}

RuleId rule_named(const std::string& name) {
  for (const Rule& r : all_rules())
    if (name == r.name) return r.id;
  throw std::out_of_range("unknown rule " + name);
}

// A case's verdicts (absent in reports written before them: not judged).
CaseVerdicts read_verdicts(const json& j) {
  if (!j.contains("verdicts")) return unjudged_case("an older report without verdicts");
  const json& v = j["verdicts"];
  if (!v.at("judged").get<bool>()) return unjudged_case(v.at("reason").get<std::string>());
  CaseVerdicts c;
  c.judged = true;
  c.rules = parse_rule_set("verdicts.rules", v.at("rules").get<std::string>());
  const json& q = v.at("parameters");
  c.parameters.subpixel_bits = q.at("subpixel_bits").get<int>(), c.parameters.subtexel_bits = q.at("subtexel_bits").get<int>();
  c.parameters.depth_mantissa_bits = q.at("depth_mantissa_bits").get<int>();
  c.parameters.viewport_ulps = q.at("viewport_ulps").get<double>(), c.parameters.depth_r_units = q.at("depth_r_units").get<double>();
  c.parameters.cut_relative = q.at("cut_relative").get<double>();
  c.parameters.near_relative = q.at("near_relative").get<double>(), c.parameters.divide_r_units = q.at("divide_r_units").get<double>();
  c.errors = v.at("errors").get<std::size_t>(), c.allowed = v.at("allowed").get<std::size_t>();
  for (const auto& [name, n] : v.at("by_rule").items()) c.by_rule[size_t(rule_named(name))] = n.get<std::size_t>();
  for (const json& p : v.at("pixels")) {
    PixelVerdict pv;
    pv.x = p.at("x").get<int>(), pv.y = p.at("y").get<int>();
    pv.cls = class_named(p.at("class").get<std::string>());
    pv.rule = rule_named(p.at("rule").get<std::string>());
    pv.figure = p.at("figure").is_null() ? std::numeric_limits<double>::infinity() : p.at("figure").get<double>();
    c.pixels.push_back(pv);
  }
  return c;
}

CaseReport read_case(const json& j) {
  CaseReport c;
  c.index = j.at("index").get<std::size_t>();
  c.name = j.at("name").get<std::string>(), c.scene = j.at("scene").get<std::string>();
  c.mode = j.at("mode").get<std::string>();
  c.angle_deg = j.at("angle_deg").get<float>();
  c.diff.width = j.at("width").get<int>(), c.diff.height = j.at("height").get<int>();
  c.failures = j.at("failures").get<std::vector<std::string>>();
  c.verdicts = read_verdicts(j);
  c.diff.has_winners = j.at("has_winners").get<bool>();
  c.diff.all = read_stats(j.at("differing"));
  for (int k = 1; k < DIFF_CLASS_COUNT; ++k) c.diff.per_class[size_t(k)] = read_stats(j.at("classes").at(DIFF_CLASS_NAMES[size_t(k)]));
  c.diff.depth_differing = j.at("depth").at("differing").get<std::size_t>();
  c.diff.depth_max_abs = j.at("depth").at("max_abs").get<double>();
  for (const json& e : j.at("examples")) c.diff.examples.push_back(read_example(e));
  const json& b = j.at("backends");
  if (b.size() != 2) throw std::out_of_range("backends: expected 2");
  c.backends = {read_backend(b.at(0)), read_backend(b.at(1))};
  const json& f = j.at("files");
  c.reference_png = f.at("reference").get<std::string>(), c.test_png = f.at("test").get<std::string>();
  c.heatmap_png = f.at("heatmap").get<std::string>(), c.mask_png = f.at("mask").get<std::string>();
  if (f.contains("probe") && !f["probe"].is_null()) c.probe_js = f["probe"].get<std::string>();
  if (c.passed() != j.at("passed").get<bool>()) throw std::out_of_range("passed disagrees with failures");
  return c;
}

}  // namespace

RunReport read_report_json(const std::string& path) {
  const json j = read_json_file(path, "compare report");
  try {
    if (j.at("schema").get<std::string>() != REPORT_SCHEMA || j.at("version").get<int>() != REPORT_SCHEMA_VERSION)
      input_error(path, std::string("not a ") + REPORT_SCHEMA + " version " + std::to_string(REPORT_SCHEMA_VERSION));
    RunReport r;
    r.reference_backend = j.at("reference_backend").get<std::string>();
    r.test_backend = j.at("test_backend").get<std::string>();
    r.scene_set = j.at("scene_set").get<std::string>();
    r.shard.index = j.at("shard").at("index").get<int>(), r.shard.count = j.at("shard").at("count").get<int>();
    for (int k = 1; k < DIFF_CLASS_COUNT; ++k) {
      const json& t = j.at("thresholds").at(DIFF_CLASS_NAMES[size_t(k)]);
      r.thresholds.per_class[size_t(k)] = {optional_number(t, "pixels"), optional_number(t, "percent")};
    }
    r.rules = j.contains("rules") && !j["rules"].is_null() ? j["rules"].get<std::string>() : "";
    for (const json& c : j.at("cases")) r.cases.push_back(read_case(c));
    return r;
  } catch (const json::exception& e) {
    input_error(path, std::string("not a compare report: ") + e.what());
  } catch (const std::out_of_range& e) {
    input_error(path, std::string("not a compare report: ") + e.what());
  }
}

}  // namespace ro
