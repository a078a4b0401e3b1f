#include "study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "html_text.h"

namespace ro {
namespace {

using nlohmann::json;

std::string fmt(const char* spec, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

json classes_json(const StudyRun& r) {
  json j = json::object();
  for (int c = 1; c < DIFF_CLASS_COUNT; ++c) j[DIFF_CLASS_NAMES[c]] = r.classes[c];
  return j;
}

json run_json(const StudyRun& r, std::size_t pixels) {
  if (!r.ran) return {{"backend", r.backend}, {"ran", false}, {"skipped", r.skipped}};
  json j = {{"backend", r.backend},   {"ran", true},         {"path", r.path},  {"ms_median", r.ms_median},
            {"ms_min", r.ms_min},     {"frames", r.frames},  {"classes", classes_json(r)},
            {"wrong", r.wrong()},     {"wrong_percent", 100.0 * double(r.wrong()) / double(pixels)},
            {"vulkan", {{"errors", r.wrong_errors}, {"allowed", r.wrong_allowed}}}};
  j["heatmap"] = r.heatmap_png.empty() ? json(nullptr) : json(r.heatmap_png);
  j["mask"] = r.mask_png.empty() ? json(nullptr) : json(r.mask_png);
  j["image"] = r.png.empty() ? json(nullptr) : json(r.png);
  return j;
}

// Plot geometry: log10 of ms across, log10(wrong + 1) up.
struct Axes {
  double x0, x1, y1;  // decades shown: [x0, x1] and [0, y1]
  static constexpr double W = 640, H = 380, L = 64, R = 150, T = 28, B = 48;
  double px(double ms) const { return L + (std::log10(ms) - x0) / (x1 - x0) * (W - L - R); }
  double py(double wrong) const { return H - B - std::log10(wrong + 1.0) / y1 * (H - T - B); }
};

Axes axes_for(const std::vector<StudyPoint>& points) {
  double lo = 1e300, hi = -1e300, top = 1.0;
  for (const StudyPoint& p : points) {
    lo = std::min(lo, std::log10(std::max(p.ms, 1e-3)));
    hi = std::max(hi, std::log10(std::max(p.ms, 1e-3)));
    top = std::max(top, std::log10(double(p.wrong) + 1.0));
  }
  if (points.empty()) lo = 0, hi = 1;
  return {std::floor(lo), std::max(std::ceil(hi), std::floor(lo) + 1.0), std::ceil(top + 0.01)};
}

const char* backend_colour(const std::string& backend) {
  return backend == "gpu" ? "#e8590c" : backend == "vk-raster" ? "#7048e8" : backend.rfind("exec:", 0) == 0 ? "#c2255c" : "#1c7ed6";
}

// A point of the project's own variants (the Pareto front is over these), not the driver's or
// an external rasterizer's.
bool is_variant(const StudyPoint& p) { return p.numeric != "driver" && p.numeric != "external"; }

// An exec: backend's program, for labels: the file name of the command's first word, or of its
// second where the first is an interpreter (python3 adapter.py).
std::string program_of(const std::string& backend) {
  std::vector<std::string> words;
  std::size_t start = 5;
  for (std::size_t i = 5; i <= backend.size(); ++i)
    if (i == backend.size() || backend[i] == ' ') {
      if (i > start) words.push_back(backend.substr(start, i - start));
      start = i + 1;
    }
  auto name = [](const std::string& w) { return w.substr(w.rfind('/') == std::string::npos ? 0 : w.rfind('/') + 1); };
  if (words.empty()) return backend;
  const std::string first = name(words[0]);
  const bool interpreter = first.rfind("python", 0) == 0 || first == "sh" || first == "bash" || first == "node";
  return interpreter && words.size() > 1 ? name(words[1]) : first;
}

// Every run of a scene with the point it sums into: (numeric or "driver", backend).
template <class F>
void for_each_run(const StudyScene& scene, F f) {
  for (const StudyCase& c : scene.cases) {
    for (const StudyVariant& v : c.variants)
      for (const StudyRun& r : v.runs) f(v.numeric, r, &v);
    if (c.driver) f(std::string("driver"), *c.driver, static_cast<const StudyVariant*>(nullptr));
    if (c.external) f(std::string("external"), *c.external, static_cast<const StudyVariant*>(nullptr));
  }
}

std::string point_label(const StudyPoint& p) {
  if (p.backend == "vk-raster") return "vk-raster";
  if (p.numeric == "external") return program_of(p.backend);
  return p.numeric + (p.backend == "cpu" ? "" : " (" + p.backend + ")");
}

}  // namespace

std::vector<StudyPoint> study_points(const StudyScene& scene) {
  std::map<std::pair<std::string, std::string>, StudyPoint> sums;
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, bool> complete;
  for_each_run(scene, [&](const std::string& numeric, const StudyRun& r, const StudyVariant* v) {
    const auto key = std::make_pair(numeric, r.backend);
    if (!sums.count(key)) order.push_back(key), sums[key] = {numeric, r.backend}, complete[key] = true;
    if (!r.ran) {
      complete[key] = false;
      return;
    }
    StudyPoint& p = sums[key];
    p.ms += r.ms_median;
    p.wrong += r.wrong();
    p.errors += r.wrong_errors, p.allowed += r.wrong_allowed;
    p.cracks_counted = v != nullptr;
    if (v && v->watertight) p.holes += v->watertight->holes, p.double_hits += v->watertight->double_hits;
  });
  std::vector<StudyPoint> points;
  for (const auto& key : order)
    if (complete[key]) points.push_back(sums[key]);
  // The front is over the variants, the choices this project offers; the driver and an external
  // rasterizer are points to compare with, not among them.
  for (StudyPoint& p : points) {
    p.pareto = is_variant(p);
    for (const StudyPoint& q : points)
      if (&q != &p && is_variant(q) && q.ms <= p.ms && q.wrong <= p.wrong && (q.ms < p.ms || q.wrong < p.wrong))
        p.pareto = false;
  }
  return points;
}

std::string study_json(const StudyReport& report) {
  json scenes = json::array();
  for (const StudyScene& s : report.scenes) {
    const std::size_t pixels = std::size_t(s.width) * std::size_t(s.height);
    json cases = json::array();
    for (const StudyCase& c : s.cases) {
      json variants = json::array();
      for (const StudyVariant& v : c.variants) {
        json runs = json::array();
        for (const StudyRun& r : v.runs) runs.push_back(run_json(r, pixels));
        json w = nullptr;
        if (v.watertight)
          w = {{"shared_edges", v.watertight->shared_edges}, {"holes", v.watertight->holes},
               {"double_hits", v.watertight->double_hits}};
        variants.push_back({{"numeric", v.numeric}, {"watertight", w}, {"runs", runs}});
      }
      cases.push_back({{"mode", c.mode}, {"angle_deg", c.angle_deg}, {"clear_ms", c.clear_ms},
                       {"exact_image", c.exact_png.empty() ? json(nullptr) : json(c.exact_png)}, {"variants", variants},
                       {"driver", c.driver ? run_json(*c.driver, pixels) : json(nullptr)},
                       {"external", c.external ? run_json(*c.external, pixels) : json(nullptr)}});
    }
    json points = json::array();
    for (const StudyPoint& p : study_points(s))
      points.push_back({{"numeric", p.numeric}, {"backend", p.backend}, {"ms", p.ms}, {"wrong", p.wrong},
                        {"vulkan", {{"errors", p.errors}, {"allowed", p.allowed}}},
                        {"holes", p.cracks_counted ? json(p.holes) : json(nullptr)},
                        {"double_hits", p.cracks_counted ? json(p.double_hits) : json(nullptr)}, {"pareto", p.pareto}});
    scenes.push_back({{"name", s.name}, {"comment", s.comment}, {"width", s.width}, {"height", s.height},
                      {"pixels", pixels}, {"cases", cases}, {"points", points}});
  }
  const json j = {{"schema", "raster-oracle-study"}, {"version", STUDY_SCHEMA_VERSION}, {"scene_set", report.scene_set},
                  {"frames", report.frames}, {"numeric", report.numeric}, {"backends", report.backends},
                  {"device", report.device.empty() ? json(nullptr) : json(report.device)},
                  {"driver", report.driver.empty() ? json(nullptr) : json(report.driver)}, {"scenes", scenes}};
  return j.dump(2) + "\n";
}

std::string study_svg(const StudyScene& scene) {
  const std::vector<StudyPoint> points = study_points(scene);
  const Axes a = axes_for(points);
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt("%g", Axes::W) + "\" height=\"" +
                  fmt("%g", Axes::H) + "\" viewBox=\"0 0 " + fmt("%g", Axes::W) + " " + fmt("%g", Axes::H) +
                  "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + fmt("%g", Axes::L) + "\" y=\"16\" font-size=\"13\" font-weight=\"bold\">" + escape(scene.name) + " (" +
       std::to_string(scene.width) + "x" + std::to_string(scene.height) + ")</text>\n";
  const double left = Axes::L, right = Axes::W - Axes::R, top = Axes::T, bottom = Axes::H - Axes::B;
  s += "<rect x=\"" + fmt("%g", left) + "\" y=\"" + fmt("%g", top) + "\" width=\"" + fmt("%g", right - left) + "\" height=\"" +
       fmt("%g", bottom - top) + "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (double d = a.x0; d <= a.x1 + 1e-9; d += 1.0) {  // ms decades
    const double x = a.px(std::pow(10.0, d));
    s += "<line x1=\"" + fmt("%.1f", x) + "\" y1=\"" + fmt("%g", top) + "\" x2=\"" + fmt("%.1f", x) + "\" y2=\"" + fmt("%g", bottom) +
         "\" stroke=\"#eee\"/><text x=\"" + fmt("%.1f", x) + "\" y=\"" + fmt("%g", bottom + 14) + "\" text-anchor=\"middle\">" +
         fmt("%g", std::pow(10.0, d)) + "</text>\n";
  }
  for (double d = 0.0; d <= a.y1 + 1e-9; d += 1.0) {  // wrong-pixel decades (the axis is wrong + 1)
    const double y = a.py(std::pow(10.0, d) - 1.0);
    s += "<line x1=\"" + fmt("%g", left) + "\" y1=\"" + fmt("%.1f", y) + "\" x2=\"" + fmt("%g", right) + "\" y2=\"" + fmt("%.1f", y) +
         "\" stroke=\"#eee\"/><text x=\"" + fmt("%g", left - 6) + "\" y=\"" + fmt("%.1f", y + 4) + "\" text-anchor=\"end\">" +
         (d == 0.0 ? std::string("0") : fmt("%g", std::pow(10.0, d))) + "</text>\n";
  }
  s += "<text x=\"" + fmt("%g", (left + right) / 2) + "\" y=\"" + fmt("%g", Axes::H - 10) +
       "\" text-anchor=\"middle\">ms per frame (log), summed over the scene's cases</text>\n";
  s += "<text transform=\"translate(14," + fmt("%g", (top + bottom) / 2) +
       ") rotate(-90)\" text-anchor=\"middle\">wrong pixels against exact (log, +1)</text>\n";
  std::vector<StudyPoint> front;
  for (const StudyPoint& p : points)
    if (p.pareto) front.push_back(p);
  std::sort(front.begin(), front.end(), [](const StudyPoint& x, const StudyPoint& y) { return x.ms < y.ms; });
  if (front.size() > 1) {
    s += "<polyline fill=\"none\" stroke=\"#2b8a3e\" stroke-width=\"1.5\" stroke-dasharray=\"5,3\" points=\"";
    for (const StudyPoint& p : front) s += fmt("%.1f", a.px(p.ms)) + "," + fmt("%.1f", a.py(double(p.wrong))) + " ";
    s += "\"/>\n";
  }
  struct Placed { double x0, x1, y; };  // a label's extent (about 6.5 px a character) and line
  std::vector<Placed> labels;
  for (const StudyPoint& p : points) {
    const double x = a.px(p.ms), y = a.py(double(p.wrong));
    // Right of the point, or left of it where the text would run past the plot into the legend;
    // on its line, else a line above or below, alternating, wherever no placed label overlaps.
    const std::string label = point_label(p);
    const double width = 6.5 * double(label.size());
    const bool left_of = x + 7 + width > right;
    const double x0 = left_of ? x - 7 - width : x + 7, x1 = x0 + width;
    double ly = y + 4;
    for (int k = 0; k < 12; ++k) {
      const double cand = y + 4 + (k % 2 ? -11.0 : 11.0) * double((k + 1) / 2);
      if (cand < top + 8 || cand > bottom + 2) continue;
      bool clear = true;
      for (const Placed& o : labels) clear = clear && !(o.x0 < x1 && x0 < o.x1 && std::fabs(o.y - cand) < 11);
      if (clear) {
        ly = cand;
        break;
      }
    }
    labels.push_back({x0, x1, ly});
    s += "<circle cx=\"" + fmt("%.1f", x) + "\" cy=\"" + fmt("%.1f", y) + "\" r=\"" + (p.pareto ? "5" : "3.5") + "\" fill=\"" +
         backend_colour(p.backend) + "\"" + (p.pareto ? " stroke=\"#2b8a3e\" stroke-width=\"2\"" : "") + "><title>" +
         escape((p.backend == "vk-raster" ? "vk-raster (" + scene.driver + ")" : p.numeric + " on " + p.backend) + ": " +
                fmt("%.3g", p.ms) + " ms, " + std::to_string(p.wrong) + " wrong") +
         "</title></circle><text x=\"" + fmt("%.1f", left_of ? x - 7 : x + 7) + "\" y=\"" + fmt("%.1f", ly) + "\"" +
         (left_of ? " text-anchor=\"end\"" : "") + ">" + escape(label) + "</text>\n";
  }
  const double lx = right + 14;
  s += "<circle cx=\"" + fmt("%g", lx) + "\" cy=\"40\" r=\"4\" fill=\"" + backend_colour("cpu") + "\"/><text x=\"" + fmt("%g", lx + 8) +
       "\" y=\"44\">cpu</text>\n<circle cx=\"" + fmt("%g", lx) + "\" cy=\"58\" r=\"4\" fill=\"" + backend_colour("gpu") +
       "\"/><text x=\"" + fmt("%g", lx + 8) + "\" y=\"62\">gpu</text>\n<circle cx=\"" + fmt("%g", lx) +
       "\" cy=\"76\" r=\"4\" fill=\"" + backend_colour("vk-raster") + "\"/><text x=\"" + fmt("%g", lx + 8) +
       "\" y=\"80\">vk-raster (driver)</text>\n<line x1=\"" + fmt("%g", lx - 6) + "\" y1=\"94\" x2=\"" +
       fmt("%g", lx + 6) + "\" y2=\"94\" stroke=\"#2b8a3e\" stroke-dasharray=\"5,3\"/><text x=\"" + fmt("%g", lx + 8) +
       "\" y=\"98\">Pareto front</text>\n";
  const auto external = std::find_if(points.begin(), points.end(), [](const StudyPoint& p) { return p.numeric == "external"; });
  // The driver's device under the legend, wrapped at word boundaries to the legend's width.
  double line_y = 116;
  if (external != points.end()) {
    s += "<circle cx=\"" + fmt("%g", lx) + "\" cy=\"112\" r=\"4\" fill=\"" + backend_colour(external->backend) +
         "\"/><text x=\"" + fmt("%g", lx + 8) + "\" y=\"116\">" + escape(program_of(external->backend)) + " (exec)</text>\n";
    line_y = 134;
  }
  std::string line;
  auto flush = [&] {
    s += "<text x=\"" + fmt("%g", lx - 6) + "\" y=\"" + fmt("%g", line_y) + "\" font-size=\"9\">" + escape(line) + "</text>\n";
    line.clear(), line_y += 11;
  };
  if (!scene.driver.empty()) {
    std::string word, text = "vk-raster: " + scene.driver + " ";
    for (char ch : text) {
      if (ch != ' ') {
        word += ch;
        continue;
      }
      if (!line.empty() && line.size() + 1 + word.size() > 26) flush();
      line += (line.empty() ? "" : " ") + word;
      word.clear();
    }
    if (!line.empty()) flush();
  }
  s += "</svg>\n";
  return s;
}

std::string study_html(const StudyReport& report) {
  std::string h = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>raster study</title>\n<style>\n"
                  "body { font-family: sans-serif; margin: 20px; } h2 { margin-top: 32px; }\n"
                  ".scene { display: flex; gap: 24px; align-items: flex-start; flex-wrap: wrap; }\n"
                  "table { border-collapse: collapse; font-size: 13px; } td, th { border: 1px solid #ccc; padding: 3px 7px; }\n"
                  "td.num { text-align: right; } tr.pareto td { background: #ebfbee; } .note { color: #555; max-width: 980px; }\n"
                  "</style></head><body>\n<h1>raster study: error against run time</h1>\n";
  h += "<p class=\"note\">Scene set " + escape(report.scene_set) + ", " + std::to_string(report.frames) +
       " timed frames per case (median). Error: pixels whose coverage, winner or texel differ from the <code>exact</code> "
       "variant; shading-only differences are in the case table of study.json. Holes and double hits: pixel centres along "
       "edges shared by two front-facing neighbours that neither or both cover. Pareto-front rows are green." +
       (report.device.empty() ? std::string() : " GPU: " + escape(report.device) + ".") +
       (report.driver.empty() ? std::string()
                              : " vk-raster, the driver's own rasterizer (not on the Pareto front, which is over the variants): " +
                                    escape(report.driver) + ".") +
       " The path column names the code each run took: where it differs, the times compare paths as well as arithmetic.</p>\n";
  for (const StudyScene& s : report.scenes) {
    h += "<h2>" + escape(s.name) + "</h2>\n";
    if (!s.comment.empty()) h += "<p class=\"note\">" + escape(s.comment) + "</p>\n";
    h += "<div class=\"scene\">" + study_svg(s);
    h += "<table><tr><th>numeric</th><th>backend</th><th>ms</th><th>wrong</th><th>holes</th><th>double hits</th><th>path</th>"
         "<th>worst case</th></tr>\n";
    for (const StudyPoint& p : study_points(s)) {
      std::string link, paths;
      for_each_run(s, [&](const std::string& numeric, const StudyRun& r, const StudyVariant*) {
        if (numeric != p.numeric || r.backend != p.backend) return;
        if (!r.heatmap_png.empty())
          link = "<a href=\"" + href(r.heatmap_png) + "\">heatmap</a> <a href=\"" + href(r.mask_png) + "\">classes</a>";
        if (paths.find(r.path) == std::string::npos) paths += (paths.empty() ? "" : "; ") + r.path;
      });
      const std::string backend = p.backend == "vk-raster" && !s.driver.empty() ? "vk-raster (" + s.driver + ")" : p.backend;
      auto count = [&](std::size_t n) { return p.cracks_counted ? std::to_string(n) : std::string("-"); };
      h += std::string("<tr") + (p.pareto ? " class=\"pareto\"" : "") + "><td>" + escape(p.numeric) + "</td><td>" +
           escape(backend) + "</td><td class=\"num\">" + fmt("%.3g", p.ms) + "</td><td class=\"num\">" + std::to_string(p.wrong) +
           "</td><td class=\"num\">" + count(p.holes) + "</td><td class=\"num\">" + count(p.double_hits) + "</td><td>" +
           escape(paths) + "</td><td>" + link + "</td></tr>\n";
    }
    h += "</table></div>\n";
    std::map<std::pair<std::string, std::string>, std::vector<std::string>> skipped;  // (backend, why) -> variants
    for_each_run(s, [&](const std::string& numeric, const StudyRun& r, const StudyVariant*) {
      std::vector<std::string>& names = skipped[{r.backend, r.skipped}];
      if (!r.ran && std::find(names.begin(), names.end(), numeric) == names.end()) names.push_back(numeric);
    });
    for (const auto& [why, names] : skipped) {
      if (names.empty()) continue;
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      h += "<p class=\"note\">not run on " + escape(why.first) + ": " + escape(list) + " (" + escape(why.second) + ")</p>\n";
    }
  }
  return h + "</body></html>\n";
}

}  // namespace ro
