// index.html of a compare run. Built as one string from small pieces; every string that comes
// from the report (names, backends, failure lines, paths) goes through escape() or href().
#include "report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include <nlohmann/json.hpp>

#include "html_text.h"
#include "images.h"
#include "pixel_probe.h"
#include "report_script.h"
#include "severity.h"

namespace ro {
namespace {

std::string format(const char* spec, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}
std::string number(double v) { return std::isinf(v) ? "inf" : std::isnan(v) ? "n/a" : format("%.4g", v); }
std::string psnr(double db) { return std::isinf(db) ? "inf" : format("%.2f", db); }

std::string td(const std::string& html, const char* cls = nullptr) {
  return cls ? "<td class=\"" + std::string(cls) + "\">" + html + "</td>" : "<td>" + html + "</td>";
}

std::string swatch(DiffClass cls) {
  const auto& c = CLASS_COLOURS[size_t(cls)];
  return "<span class=\"swatch\" style=\"background:rgb(" + std::to_string(c[0]) + "," + std::to_string(c[1]) +
         "," + std::to_string(c[2]) + ")\"></span>";
}

constexpr const char* CSS = R"(
body { font: 14px/1.4 system-ui, sans-serif; margin: 16px 24px; color: #222; background: #fafafa; }
h1 { font-size: 20px; margin: 0 0 4px; }
.summary { margin: 0 0 12px; }
.badge { display: inline-block; padding: 0 6px; border-radius: 3px; color: #fff; font-weight: 600; }
.badge.pass { background: #2a8a3e; } .badge.fail { background: #c62828; }
.legend { border-collapse: collapse; margin: 8px 0 16px; }
.legend td { padding: 2px 10px 2px 0; vertical-align: middle; }
.swatch { display: inline-block; width: 12px; height: 12px; border: 1px solid #0004; vertical-align: -1px; margin-right: 4px; }
table.cases { border-collapse: collapse; }
table.cases > thead th { text-align: left; padding: 4px 8px; border-bottom: 2px solid #888; }
tbody.case > tr > td { padding: 6px 8px; vertical-align: top; }
tbody.case { border-top: 1px solid #bbb; }
tbody.case.fail > tr > td:first-child { border-left: 4px solid #c62828; }
tbody.case.pass > tr > td:first-child { border-left: 4px solid #2a8a3e; }
.name { font-weight: 600; font-family: ui-monospace, monospace; overflow-wrap: anywhere; }
td.case-name { min-width: 150px; max-width: 220px; }
.failures { color: #c62828; margin: 4px 0 0; padding-left: 16px; font-size: 13px; }
img { display: block; border: 1px solid #ccc; background: #000; height: auto;
      max-width: max(160px, calc((100vw - 300px) / 4 - 20px)); }
.caption { font-size: 12px; color: #555; margin-top: 2px; }
.missing { color: #888; font-style: italic; }
.figures { display: flex; flex-wrap: wrap; gap: 8px 32px; align-items: flex-start; }
table.num { border-collapse: collapse; font-size: 13px; }
table.num th, table.num td { padding: 1px 8px; text-align: right; white-space: nowrap; }
table.num th { border-bottom: 1px solid #999; font-weight: 600; }
table.num td:first-child, table.num th:first-child { text-align: left; }
table.num tr.total td { border-top: 1px solid #999; font-weight: 600; }
.note { color: #666; font-size: 12px; }
table.matrix { border-collapse: collapse; margin: 8px 0 16px; font-size: 13px; }
table.matrix th { padding: 2px 8px; text-align: left; font-weight: 600; }
table.matrix td { padding: 0; border: 1px solid #fff; min-width: 96px; }
table.matrix td.cell a { display: block; padding: 3px 8px; color: #111; text-decoration: none; }
table.matrix td.cell.fail a { font-weight: 700; outline: 2px solid #111; outline-offset: -3px; }
table.matrix td.same { background: #e4e4e4; }
button.flip { margin-top: 4px; font-size: 12px; }
img.probe { cursor: crosshair; }
#lens { display: none; position: fixed; z-index: 10; background: #fff; border: 1px solid #888;
        box-shadow: 0 2px 8px #0004; padding: 6px; pointer-events: none; }
#lens .lens-images { display: flex; gap: 6px; }
#lens figure { margin: 0; text-align: center; font-size: 12px; }
#lens canvas { display: block; image-rendering: pixelated; border: 1px solid #ccc; }
#lens td.lens-verdict { text-align: left; white-space: normal; max-width: 300px; }
.verdicts { font-size: 13px; margin-top: 4px; }
.verdict { display: inline-block; padding: 0 5px; border-radius: 3px; font-size: 12px; font-weight: 600; }
.verdict.error { background: #c62828; color: #fff; } .verdict.allowed { background: #dde8dd; color: #1b5e20; }
.mask-chip { display: inline-block; padding: 0 5px; border-radius: 3px; font-size: 12px; }
.mask-chip.bright { color: #000; font-weight: 700; } .mask-chip.dim { color: #ddd; }
table.verdict-legend td:last-child, table.verdict-legend th:last-child { text-align: left; }
)";

struct ClassInfo {
  DiffClass cls;
  const char* title;
  const char* meaning;
};
constexpr ClassInfo CLASSES[] = {
    {DiffClass::coverage, "coverage", "covered by one backend only"},
    {DiffClass::visibility, "visibility", "both covered, a different winning triangle"},
    {DiffClass::shading_1lsb, "shading 1 LSB", "same winner, colour differs by 1 in some channel (and by no more)"},
    {DiffClass::shading_more, "shading &gt;1 LSB", "same winner, colour differs by 2 or more"},
    {DiffClass::texel, "texel", "same winner, a different texel sampled (at a texel boundary)"},
};

std::string header(const RunReport& r, size_t failed) {
  const std::string title = "raster compare: " + escape(r.reference_backend) + " (reference) vs " +
                            escape(r.test_backend) + " (test)";
  std::string h = "<h1>" + title + "</h1>\n<p class=\"summary\">";
  h += failed ? "<span class=\"badge fail\">FAIL</span> " : "<span class=\"badge pass\">PASS</span> ";
  h += std::to_string(r.cases.size()) + " case" + (r.cases.size() == 1 ? "" : "s") + ", " +
       std::to_string(failed) + " failed, " + std::to_string(r.cases.size() - failed) + " passed. Scene set: " +
       (r.scene_set.empty() ? "built-in default set" : "<code>" + escape(r.scene_set) + "</code>") + ".</p>\n";
  return h;
}

std::string limit(const Threshold& t) {
  std::string s;
  if (t.pixels) s += "&le; " + number(*t.pixels) + " px";
  if (t.percent) s += (s.empty() ? "" : ", ") + std::string("&le; ") + number(*t.percent) + " %";
  return s.empty() ? "none" : s;
}

std::string legend(const RunReport& r) {
  std::string h = "<table class=\"legend\">\n";
  for (const ClassInfo& c : CLASSES)
    h += "<tr><td>" + swatch(c.cls) + "<b>" + c.title + "</b></td><td>" + c.meaning +
         "</td><td class=\"note\">limit: " + limit(r.thresholds.per_class[size_t(c.cls)]) + "</td></tr>\n";
  h += "</table>\n<p class=\"note\">Heatmap: the largest channel difference d of each "
       "pixel through magma on a log scale, entry 255&middot;ln(1+d)/ln(1+max), so the frame's largest "
       "difference is the top of the map and 1-LSB noise stays visible beside it (the legend under each "
       "heatmap gives the scale). "
       "Mask: each differing pixel in its class colour, bright where its verdict is an error, dimmed (" +
       std::to_string(20 * MASK_ALLOWED_FIFTHS) +
       " % of the colour over the darkened reference) where a rule allows it, bright too where there are no "
       "verdicts; equal pixels show the reference at a quarter of its brightness. Each case lists the rules that "
       "judged its pixels. Coordinates are (x, y) with y up from the bottom row. Click an image for full size.</p>\n";
  return h;
}

// width and height given, so the layout (and the magnifier's pixel under the pointer) is right
// before the image has loaded.
std::string img_size(const PairDiff& d) {
  const int h = d.width > 0 ? int(std::lround(320.0 * d.height / d.width)) : 180;
  return " width=\"320\" height=\"" + std::to_string(h) + "\"";
}

std::string thumbnail(const std::string& path, const char* alt, const std::string& size = " width=\"320\"") {
  if (path.empty()) return "<span class=\"missing\">no " + std::string(alt) + " image</span>";
  const std::string url = escape(href(path));
  return "<a href=\"" + url + "\"><img src=\"" + url + "\"" + size + " loading=\"lazy\" alt=\"" + alt + "\" title=\"" +
         escape(path) + "\"></a>";
}

// The reference or test thumbnail with the magnifier over it; the reference one also flips in
// place to the test image (report_script.h).
std::string probed_thumbnail(const CaseReport& c, size_t index, bool reference) {
  const std::string& path = reference ? c.reference_png : c.test_png;
  if (path.empty() || c.reference_png.empty() || c.test_png.empty()) return thumbnail(path, reference ? "reference" : "test");
  const std::string url = escape(href(path)), id = "img-" + std::to_string(index);
  std::string h = "<a href=\"" + url + "\"><img class=\"probe\"" + (reference ? " id=\"" + id + "\"" : std::string()) +
                  " src=\"" + url + "\"" + img_size(c.diff) + " loading=\"lazy\" alt=\"" + (reference ? "reference" : "test") +
                  "\" data-w=\"" + std::to_string(c.diff.width) + "\" data-h=\"" + std::to_string(c.diff.height) +
                  "\" data-ref-src=\"" + escape(href(c.reference_png)) + "\" data-test-src=\"" + escape(href(c.test_png)) + "\"";
  if (!c.probe_js.empty()) h += " data-probe=\"" + escape(c.probe_js) + "\" data-probe-url=\"" + escape(href(c.probe_js)) + "\"";
  h += " data-judged=\"" + std::to_string(c.verdicts.judged ? c.verdicts.errors + c.verdicts.allowed : 0) + "\"";
  h += "><span class=\"caption\">" + std::string(reference ? "reference" : "test") + "</span></a>";
  if (reference) h += "<button class=\"flip\" type=\"button\" data-target=\"" + id + "\">show test</button>";
  return h;
}

std::string max_cell(const DiffStats& s, int c) {
  if (s.max_abs[size_t(c)] == 0) return "0";
  const auto& at = s.max_at[size_t(c)];
  return std::to_string(s.max_abs[size_t(c)]) + " (" + std::to_string(at[0]) + "," + std::to_string(at[1]) + ")";
}

std::string stats_row(const std::string& label, const DiffStats& s, const char* cls = nullptr) {
  std::string h = cls ? "<tr class=\"" + std::string(cls) + "\">" : "<tr>";
  h += td(label) + td(std::to_string(s.pixels)) + td(format("%.4f", s.percent));
  for (int c = 0; c < 3; ++c) h += td(max_cell(s, c));
  return h + td(number(s.mean_abs)) + td(number(s.rms)) + td(psnr(s.psnr_db)) + "</tr>\n";
}

// Per class with any pixels, then the total, which is always shown.
std::string class_table(const PairDiff& d) {
  std::string h = "<table class=\"num\"><tr><th>class</th><th>pixels</th><th>%</th><th>max R (x,y)</th>"
                  "<th>max G (x,y)</th><th>max B (x,y)</th><th>mean</th><th>RMS</th><th>PSNR dB</th></tr>\n";
  for (const ClassInfo& c : CLASSES) {
    const DiffStats& s = d.per_class[size_t(c.cls)];
    if (s.pixels) h += stats_row(swatch(c.cls) + c.title, s);
  }
  h += stats_row("differing", d.all, "total") + "</table>\n";
  return h + "<div class=\"note\">Per class: mean, RMS and PSNR over that class's pixels; total: over every "
             "pixel of the frame.</div>\n";
}

std::string backend_table(const CaseReport& c) {
  std::string h = "<table class=\"num\"><tr><th>backend</th><th>triangles</th><th>culled</th><th>ms</th></tr>\n";
  const char* roles[2] = {"reference", "test"};
  for (int b = 0; b < 2; ++b) {
    const BackendFigures& f = c.backends[size_t(b)];
    h += "<tr>" + td(escape(f.backend.empty() ? roles[b] : f.backend) + " <span class=\"note\">" + roles[b] + "</span>") +
         (f.rendered ? td(std::to_string(f.triangles)) + td(std::to_string(f.culled)) + td(format("%.2f", f.ms))
                     : td("&mdash;") + td("&mdash;") + td("&mdash;")) +
         "</tr>\n";
  }
  h += "</table>\n<div class=\"note\">depth: " + std::to_string(c.diff.depth_differing) +
       " pixels differ, max |&Delta;z| " + number(c.diff.depth_max_abs) + "</div>\n";
  return h;
}

// "errors E, allowed A" (under which rules), or why there are no verdicts.
std::string verdict_line(const CaseVerdicts& v) {
  if (!v.judged) return "<div class=\"verdicts note\">no verdicts: " + escape(v.not_judged) + "</div>";
  return "<div class=\"verdicts\">" + std::string(v.errors ? "<span class=\"verdict error\">" : "<span>") + "errors " +
         std::to_string(v.errors) + "</span>, allowed " + std::to_string(v.allowed) + " <span class=\"note\">(" +
         escape(RULE_SET_NAMES[int(v.rules)]) + " rules)</span></div>";
}

// How the mask shows a rule's pixels, in the coverage colour: bright, or dimmed as over black.
std::string mask_chip(bool allows) {
  std::string rgb;
  for (std::uint8_t c : CLASS_COLOURS[size_t(DiffClass::coverage)])
    rgb += (rgb.empty() ? "" : ",") + std::to_string(allows ? (MASK_ALLOWED_FIFTHS * c + 2) / 5 : c);
  return "<span class=\"mask-chip " + std::string(allows ? "dim" : "bright") + "\" style=\"background:rgb(" + rgb + ")\">" +
         (allows ? "dim" : "bright") + "</span>";
}

std::string verdict_badge(bool allows) {
  return allows ? "<span class=\"verdict allowed\">allowed</span>" : "<span class=\"verdict error\">error</span>";
}

// The case's legend of verdicts: each rule that judged a pixel, errors first, with its count and
// what the mask shows for it.
std::string verdict_table(const CaseVerdicts& v) {
  if (!v.judged)
    return "<div class=\"note\">No verdicts (" + escape(v.not_judged) + "): the mask shows every differing pixel bright.</div>\n";
  std::string h = "<table class=\"num verdict-legend\"><tr><th>rule (" + escape(RULE_SET_NAMES[int(v.rules)]) +
                  ")</th><th>verdict</th><th>pixels</th><th>mask</th><th>figure</th></tr>\n";
  bool any = false;
  for (bool allows : {false, true})
    for (const Rule& r : all_rules()) {
      const std::size_t n = v.by_rule[size_t(r.id)];
      if (!n || r.allows != allows) continue;
      any = true;
      h += "<tr>" + td("<code>" + escape(r.name) + "</code>") + td(verdict_badge(r.allows)) + td(std::to_string(n)) +
           td(mask_chip(r.allows)) + td(escape(r.figure), "note") + "</tr>\n";
    }
  if (!any) h += "<tr><td colspan=\"5\">no differing pixel to judge</td></tr>\n";
  return h + "</table>\n<div class=\"note\">Mask: an error bright in its class colour; a pixel a rule allows dimmed.</div>\n";
}

// The escaped name with a line-break opportunity after each '/', so "scene/mode/angle" wraps there.
std::string breakable(const std::string& name) {
  std::string out;
  for (char c : escape(name)) out += c == '/' ? std::string("/<wbr>") : std::string(1, c);
  return out;
}

std::string name_cell(const CaseReport& c) {
  std::string h = "<div class=\"name\">" + breakable(c.name) + "</div>";
  h += c.passed() ? "<span class=\"badge pass\">PASS</span>" : "<span class=\"badge fail\">FAIL</span>";
  h += " <span class=\"note\">" + std::to_string(c.diff.width) + "x" + std::to_string(c.diff.height) + "</span>";
  h += verdict_line(c.verdicts);
  if (!c.failures.empty()) {
    h += "<ul class=\"failures\">";
    for (const std::string& f : c.failures) h += "<li>" + escape(f) + "</li>";
    h += "</ul>";
  }
  return h;
}

// The heatmap's scale in words, since its legend strip is too small to read in a thumbnail.
std::string heatmap_caption(const PairDiff& d) {
  const int top = std::max({d.all.max_abs[0], d.all.max_abs[1], d.all.max_abs[2]});
  return "<div class=\"caption\">" +
         (top ? "log scale, black 0 &rarr; light " + std::to_string(top) + " (largest |&Delta;|)"
             : std::string("no difference")) +
         "</div>";
}

std::string mask_caption(const CaseVerdicts& v) {
  return "<div class=\"caption\">" +
         std::string(v.judged ? "bright: error, dim: allowed" : "no verdicts: every difference bright") + "</div>";
}

// One case: its name and images, then its figures across the row below.
std::string case_rows(const CaseReport& c, size_t index) {
  std::string h = "<tbody class=\"case " + std::string(c.passed() ? "pass" : "fail") + "\" id=\"case-" +
                  std::to_string(index) + "\">\n<tr>";
  h += td(name_cell(c), "case-name") + td(probed_thumbnail(c, index, true)) +
       td(probed_thumbnail(c, index, false)) + td(thumbnail(c.heatmap_png, "heatmap") + heatmap_caption(c.diff)) +
       td(thumbnail(c.mask_png, "mask") + mask_caption(c.verdicts));
  h += "</tr>\n<tr><td></td><td colspan=\"4\"><div class=\"figures\"><div>" + class_table(c.diff) + "</div><div>" +
       backend_table(c) + "</div><div>" + verdict_table(c.verdicts) + "</div></div></td></tr>\n</tbody>\n";
  return h;
}

// Scenes x modes, each cell coloured by the worst class over its angles, linking to its first
// failing case (else its first case).
std::string matrix(const RunReport& r) {
  std::vector<std::string> scenes, modes;
  auto add = [](std::vector<std::string>& v, const std::string& s) {
    if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
  };
  for (const CaseReport& c : r.cases) add(scenes, c.scene), add(modes, c.mode);
  std::string h = "<table class=\"matrix\">\n<tr><th>scene \\ mode</th>";
  for (const std::string& m : modes) h += "<th>" + escape(m.empty() ? "(image pair)" : m) + "</th>";
  h += "</tr>\n";
  for (const std::string& scene : scenes) {
    h += "<tr><th>" + escape(scene) + "</th>";
    for (const std::string& mode : modes) {
      long link = -1;
      size_t cases = 0, failed = 0;
      int worst = 0;  // index into SEVERITY_ORDER, 5 = every pixel the same
      DiffClass worst_cls = DiffClass::same;
      for (size_t i = 0; i < r.cases.size(); ++i) {
        const CaseReport& c = r.cases[i];
        if (c.scene != scene || c.mode != mode) continue;
        ++cases, failed += !c.passed();
        if (link < 0 || (!c.passed() && r.cases[size_t(link)].passed())) link = long(i);
        const DiffClass k = worst_class(c.diff);
        const int rank = int(std::find(std::begin(SEVERITY_ORDER), std::end(SEVERITY_ORDER), k) - std::begin(SEVERITY_ORDER));
        if (cases == 1 || rank < worst) worst = rank, worst_cls = k;
      }
      if (!cases) {
        h += "<td></td>";
        continue;
      }
      const std::string style = worst_cls == DiffClass::same
                                    ? std::string()
                                    : " style=\"background:rgb(" + std::to_string(CLASS_COLOURS[size_t(worst_cls)][0]) + "," +
                                          std::to_string(CLASS_COLOURS[size_t(worst_cls)][1]) + "," +
                                          std::to_string(CLASS_COLOURS[size_t(worst_cls)][2]) + ")\"";
      const std::string label = (failed ? "&#10007; " : "") + std::string(worst_cls == DiffClass::same ? "same" : DIFF_CLASS_NAMES[size_t(worst_cls)]);
      h += "<td class=\"cell" + std::string(failed ? " fail" : "") + (worst_cls == DiffClass::same ? " same" : "") + "\"" + style +
           "><a href=\"#case-" + std::to_string(link) + "\" title=\"" + std::to_string(cases) + " case(s), " +
           std::to_string(failed) + " over the thresholds; worst class: " + label + "\">" + label + "</a></td>";
    }
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

std::string failure_index(const RunReport& r) {
  std::string h;
  for (size_t i = 0; i < r.cases.size(); ++i)
    if (!r.cases[i].passed())
      h += (h.empty() ? "" : ", ") + std::string("<a href=\"#case-") + std::to_string(i) + "\">" +
           escape(r.cases[i].name) + "</a>";
  return h.empty() ? "" : "<p>Failed: " + h + "</p>\n";
}

// What the page's script reads from the C++ side: the class names, the rules (indexed by RuleId)
// and the probe's byte layout (pixel_probe.h), so none of them is written twice by hand.
std::string page_data() {
  nlohmann::json rules = nlohmann::json::array();
  for (const Rule& r : all_rules()) rules.push_back({{"name", r.name}, {"allows", r.allows}, {"figure", r.figure}});
  const nlohmann::json page = {
      {"classes", DIFF_CLASS_NAMES},
      {"rules", rules},
      {"probe", {{"pixelBytes", PROBE_PIXEL_BYTES}, {"ruleOffset", PROBE_RULE_OFFSET}, {"figureOffset", PROBE_FIGURE_OFFSET},
                 {"sideOffset", PROBE_SIDE_OFFSET}, {"sideBytes", PROBE_SIDE_BYTES}}}};
  std::string text = page.dump();
  for (size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3) text.replace(at, 2, "<\\/");  // no "</script>"
  return "<script>window.RASTER_PAGE = " + text + ";</script>\n";
}

}  // namespace

std::string index_html(const RunReport& report) {
  const size_t failed = report.failed();
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>raster compare: " +
                  escape(report.reference_backend) + " vs " + escape(report.test_backend) + "</title>\n<style>" +
                  CSS + "</style>\n" + page_data() + "<script>" + REPORT_SCRIPT + "</script>\n</head>\n<body>\n";
  h += header(report, failed) + matrix(report) + failure_index(report) + legend(report);
  h += "<table class=\"cases\">\n<thead><tr><th>case</th><th>reference</th><th>test</th><th>heatmap "
       "|&Delta;|</th><th>class mask</th></tr></thead>\n";
  // Failures first, then passes, each group in the report's order.
  for (bool want_failed : {true, false})
    for (size_t i = 0; i < report.cases.size(); ++i)
      if (report.cases[i].passed() != want_failed) h += case_rows(report.cases[i], i);
  return h + "</table>\n</body>\n</html>\n";
}

}  // namespace ro
