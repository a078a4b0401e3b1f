#include "bench_report.h"

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "frame_outputs.h"

namespace ro {
namespace {

// Three significant figures, as docs/benchmarks.md's tables: 0.412, 6.31, 12.6, 153.
std::string fmt_ms(double ms) {
  char b[32];
  std::snprintf(b, sizeof b, ms >= 99.95 ? "%.0f" : ms >= 9.995 ? "%.1f" : ms >= 0.9995 ? "%.2f" : "%.3f", ms);
  return b;
}

std::string angle_label(float a) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", double(a));
  return b;
}

bool one_angle(const BenchReport& r) {
  for (const BenchCase& c : r.cases)
    if (c.angle_deg != r.cases.front().angle_deg) return false;
  return true;
}

}  // namespace

std::string bench_json(const BenchReport& r) {
  using nlohmann::json;
  json columns = json::array();
  for (const BenchColumn& c : r.columns)
    columns.push_back({{"name", c.name}, {"backend", c.backend}, {"threads", c.threads > 0 ? json(c.threads) : json(nullptr)},
                       {"interleaved", c.interleaved}, {"device", c.device}});
  json cases = json::array();
  for (const BenchCase& c : r.cases) {
    json cells = json::array();
    for (std::size_t k = 0; k < c.cells.size(); ++k) {
      const BenchCell& cell = c.cells[k];
      json j = {{"column", r.columns.at(k).name}};
      if (cell.ms.empty()) {
        j["not_available"] = cell.not_available;
      } else {
        const FrameTimes t = frame_times(cell.ms);
        j["ms"] = cell.ms, j["median_ms"] = t.median, j["min_ms"] = t.min;
      }
      cells.push_back(j);
    }
    cases.push_back({{"scene", c.scene}, {"mode", c.mode}, {"angle_deg", c.angle_deg}, {"width", c.width},
                     {"height", c.height}, {"cells", cells}});
  }
  const json j = {{"schema", "raster-oracle-bench"}, {"version", 1}, {"set", r.set}, {"repeat", r.repeat},
                  {"warmup_frames", r.warmup}, {"hardware_threads", r.hardware_threads},
                  {"outputs", r.full ? "all" : "colour"}, {"anchor", r.anchor}, {"started_utc", r.started_utc},
                  {"load_average", {{"start", r.load_average_start}, {"end", r.load_average_end}}},
                  {"columns", columns}, {"cases", cases}};
  return j.dump(2) + "\n";
}

std::string bench_table(const BenchReport& r) {
  const bool angles = !one_angle(r);
  std::string t = "| scene | size | mode |" + std::string(angles ? " angle |" : "");
  std::string rule = "|---|---|---|" + std::string(angles ? "---|" : "");
  for (const BenchColumn& c : r.columns) t += " " + c.name + " |", rule += "---|";
  t += "\n" + rule + "\n";
  for (const BenchCase& c : r.cases) {
    t += "| " + c.scene + " | " + std::to_string(c.width) + "x" + std::to_string(c.height) + " | " + c.mode + " |";
    if (angles) t += " " + angle_label(c.angle_deg) + " |";
    for (const BenchCell& cell : c.cells) {
      if (cell.ms.empty()) {
        t += " n/a |";
        continue;
      }
      const FrameTimes f = frame_times(cell.ms);
      t += " " + fmt_ms(f.median) + " / " + fmt_ms(f.min) + " |";
    }
    t += "\n";
  }
  t += "\nms per frame, median / minimum of " + std::to_string(r.repeat) + " (after " + std::to_string(r.warmup) +
       " untimed), " + (r.full ? "every buffer returned" : "colour only") +
       (angles || r.cases.empty() ? "" : ", angle " + angle_label(r.cases.front().angle_deg)) + "; " +
       std::to_string(r.hardware_threads) + " hardware threads, load average " + r.load_average_start + " at the start, " +
       r.load_average_end + " at the end\n";
  for (const BenchColumn& c : r.columns) {
    if (!c.device.empty())
      t += "- " + c.name + ": " + (c.backend == "llvmpipe-gl" ? "OpenGL, " : "Vulkan, ") + c.device +
           (c.interleaved ? "" : "; its frames in one process per case, after the others' rounds") + "\n";
    std::map<std::string, int> reasons;  // a column's reasons, each with its count of cases
    for (const BenchCase& k : r.cases)
      for (std::size_t i = 0; i < k.cells.size(); ++i)
        if (&r.columns[i] == &c && k.cells[i].ms.empty()) ++reasons[k.cells[i].not_available];
    for (const auto& [why, n] : reasons)
      t += "- " + c.name + ": not available in " + std::to_string(n) + " of " + std::to_string(r.cases.size()) + " cases: " + why + "\n";
  }
  return t;
}

}  // namespace ro
