#include "report_junit.h"

#include <cstdio>
#include <filesystem>

namespace ro {
namespace {

// XML text and attribute values: the five entities, and '?' for the control characters XML 1.0
// cannot hold at all (a scene name could carry them).
std::string xml(const std::string& s) {
  std::string out;
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\n': out += "&#10;"; break;
      case '\t': out += "&#9;"; break;
      default: out += c < 0x20 || c == 0x7f ? '?' : ch;
    }
  }
  return out;
}

std::string seconds(double ms) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", ms / 1000.0);
  return buffer;
}

double case_ms(const CaseReport& c) { return c.backends[0].ms + c.backends[1].ms; }

// "coverage 3, visibility 0, shading_1lsb 12, shading_more 0, texel 1"
std::string class_counts(const CaseReport& c) {
  std::string s;
  for (int k = 1; k < DIFF_CLASS_COUNT; ++k)
    s += (s.empty() ? "" : ", ") + std::string(DIFF_CLASS_NAMES[size_t(k)]) + " " +
         std::to_string(c.diff.per_class[size_t(k)].pixels);
  return s;
}

}  // namespace

std::string report_junit(const RunReport& r) {
  double total_ms = 0.0;
  for (const CaseReport& c : r.cases) total_ms += case_ms(c);
  const std::string set = r.scene_set.empty() ? "default" : std::filesystem::path(r.scene_set).stem().string();
  const std::string suite = "raster compare " + r.reference_backend + " vs " + r.test_backend + " (" + set + ")";
  const std::string counts = " tests=\"" + std::to_string(r.cases.size()) + "\" failures=\"" +
                             std::to_string(r.failed()) + "\" errors=\"0\" skipped=\"0\" time=\"" + seconds(total_ms) + "\"";
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"raster compare\"" + counts + ">\n";
  x += "  <testsuite name=\"" + xml(suite) + "\"" + counts + ">\n";
  for (const CaseReport& c : r.cases) {
    x += "    <testcase classname=\"" + xml(set + "." + c.scene) + "\" name=\"" + xml(c.name) + "\" time=\"" +
         seconds(case_ms(c)) + "\"";
    if (c.passed()) {
      x += "/>\n";
      continue;
    }
    std::string body;
    for (const std::string& f : c.failures) body += f + "\n";
    // With verdicts the failure is the errors (their rules), else the classes over their limits.
    const bool errors = c.verdicts.judged && c.verdicts.errors;
    const std::string message = errors ? c.verdicts.summary(c.diff.differing()) : class_counts(c);
    x += ">\n      <failure message=\"" + xml(message) + "\" type=\"" + (errors ? "verdict errors" : "over threshold") + "\">" + xml(body) +
         "</failure>\n    </testcase>\n";
  }
  return x + "  </testsuite>\n</testsuites>\n";
}

}  // namespace ro
