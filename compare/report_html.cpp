// index.html of a compare run. Built as one string from small pieces; every string that comes
// from the report (names, backends, failure lines, paths) goes through escape() or href().
#include "report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "html_text.h"
#include "images.h"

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
       "Mask: each differing pixel in its class colour; equal pixels show the reference at a quarter of "
       "its brightness. Coordinates are (x, y) with y up from the bottom row. Click an image for full "
       "size.</p>\n";
  return h;
}

std::string thumbnail(const std::string& path, const char* alt) {
  if (path.empty()) return "<span class=\"missing\">no " + std::string(alt) + " image</span>";
  const std::string url = escape(href(path));
  return "<a href=\"" + url + "\"><img src=\"" + url + "\" width=\"320\" loading=\"lazy\" alt=\"" + alt + "\" title=\"" +
         escape(path) + "\"></a>";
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

// One case: its name and images, then its figures across the row below.
std::string case_rows(const CaseReport& c, size_t index) {
  std::string h = "<tbody class=\"case " + std::string(c.passed() ? "pass" : "fail") + "\" id=\"case-" +
                  std::to_string(index) + "\">\n<tr>";
  h += td(name_cell(c), "case-name") + td(thumbnail(c.reference_png, "reference")) +
       td(thumbnail(c.test_png, "test")) + td(thumbnail(c.heatmap_png, "heatmap") + heatmap_caption(c.diff)) +
       td(thumbnail(c.mask_png, "mask"));
  h += "</tr>\n<tr><td></td><td colspan=\"4\"><div class=\"figures\"><div>" + class_table(c.diff) + "</div><div>" +
       backend_table(c) + "</div></div></td></tr>\n</tbody>\n";
  return h;
}

std::string failure_index(const RunReport& r) {
  std::string h;
  for (size_t i = 0; i < r.cases.size(); ++i)
    if (!r.cases[i].passed())
      h += (h.empty() ? "" : ", ") + std::string("<a href=\"#case-") + std::to_string(i) + "\">" +
           escape(r.cases[i].name) + "</a>";
  return h.empty() ? "" : "<p>Failed: " + h + "</p>\n";
}

}  // namespace

std::string index_html(const RunReport& report) {
  const size_t failed = report.failed();
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>raster compare: " +
                  escape(report.reference_backend) + " vs " + escape(report.test_backend) + "</title>\n<style>" +
                  CSS + "</style>\n</head>\n<body>\n";
  h += header(report, failed) + failure_index(report) + legend(report);
  h += "<table class=\"cases\">\n<thead><tr><th>case</th><th>reference</th><th>test</th><th>heatmap "
       "|&Delta;|</th><th>class mask</th></tr></thead>\n";
  // Failures first, then passes, each group in the report's order.
  for (bool want_failed : {true, false})
    for (size_t i = 0; i < report.cases.size(); ++i)
      if (report.cases[i].passed() != want_failed) h += case_rows(report.cases[i], i);
  return h + "</table>\n</body>\n</html>\n";
}

}  // namespace ro
