// What `raster bench` measured (docs/benchmarks.md, "raster bench"): columns (a backend at a
// thread count, or the llvmpipe GL anchor), one row per case, each cell the frame times of its
// repetitions; printed as a table and written as bench.json.
#pragma once
#include <string>
#include <vector>

namespace ro {

struct BenchColumn {
  std::string name;     // the table's header: "cpu 1 thr", "gpu", "vk-raster", "llvmpipe GL 2 thr"
  std::string backend;  // "cpu", "gpu", "vk-raster" or "llvmpipe-gl" (the anchor)
  int threads = 0;      // cpu: render threads; the anchor: LP_NUM_THREADS; 0 for gpu and vk-raster
  bool interleaved = true;  // false for the anchor: its frames run in one process per case
  std::string device;       // the Vulkan device, or the anchor's GL_RENDERER; "" where unknown
};

struct BenchCell {
  std::vector<double> ms;     // each timed frame's wall-clock ms; empty when not available
  std::string not_available;  // why, where the column could not time this case
};

struct BenchCase {
  std::string scene, mode;
  float angle_deg = 0.0f;
  int width = 0, height = 0;
  std::vector<BenchCell> cells;  // one per column, in the columns' order
};

struct BenchReport {
  std::string set;          // the scene-set file
  int repeat = 0, warmup = 0;
  int hardware_threads = 0;
  bool full = false;        // every buffer returned (--full), else colour only
  std::string anchor;       // the anchor's command, or "none", or why it is not available
  std::string started_utc;  // ISO 8601
  std::string load_average_start, load_average_end;  // /proc/loadavg's first three fields
  std::vector<BenchColumn> columns;
  std::vector<BenchCase> cases;
};

// bench.json (schema "raster-oracle-bench", version 1).
std::string bench_json(const BenchReport& report);
// The table: one row per case, one column per backend and thread count, "median / min" ms; then
// each column's device and every reason a cell is not available.
std::string bench_table(const BenchReport& report);

}  // namespace ro
