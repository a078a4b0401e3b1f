// `raster bench`: for each case of a scene set, every column (a backend at a thread count) keeps
// its long-lived renderer, renders WARMUP untimed frames, then the columns take turns, one frame
// each, for --repeat rounds, so they all see the same machine; the llvmpipe GL anchor then
// times the same frame in its own process (bench_anchor.h). Median and minimum per cell.
#include "bench_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <thread>

#include "backends.h"
#include "bench_anchor.h"
#include "bench_report.h"
#include "errors.h"
#include "image_io.h"
#include "scene_choice.h"
#include "scene_set.h"

namespace ro {
namespace {

namespace fs = std::filesystem;

constexpr int WARMUP = 2;  // untimed frames per column and case: pipelines, caches, first allocations

struct BenchOptions {
  std::string set;
  std::string backends = "cpu,gpu,vk-raster";
  std::string threads = "1,all";
  int repeat = 15;
  std::string out = "bench.json";
  std::string anchor = "auto";
  int device = -1;
  bool full = false;
  double exec_timeout = 120.0;
};

std::vector<std::string> comma_list(const std::string& list) {
  std::vector<std::string> out;
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    if (comma > start) out.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

std::vector<std::string> parse_backends(const std::string& list) {
  std::vector<std::string> out;
  for (const std::string& b : comma_list(list)) {
    if (b != "cpu" && b != "gpu" && b != "vk-raster")
      input_error("--backends", "unknown backend '" + b + "' (cpu, gpu, vk-raster; the llvmpipe GL anchor is --anchor)");
    if (std::find(out.begin(), out.end(), b) == out.end()) out.push_back(b);
  }
  if (out.empty()) input_error("--backends", "expected a comma-separated list of cpu, gpu and vk-raster");
  return out;
}

// "1,all": each a count of threads or all (the hardware's), duplicates dropped, in order.
std::vector<int> parse_threads(const std::string& list, int hardware) {
  std::vector<int> out;
  for (const std::string& t : comma_list(list)) {
    int n = 0;
    if (t == "all") {
      n = hardware;
    } else {
      std::size_t used = 0;
      try {
        n = std::stoi(t, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != t.size() || n < 1 || n > 1024)
        input_error("--threads", "'" + t + "' is not a thread count (expected a list of 1 to 1024 or all, such as 1,all)");
    }
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  }
  if (out.empty()) input_error("--threads", "expected a list of thread counts or all, such as 1,all");
  return out;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  return in >> a >> b >> c ? a + " " + b + " " + c : "unknown";
}

std::string case_angle(float a) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", double(a));
  return b;
}

// The anchor's case folders, removed when the run ends however it ends.
struct WorkDir {
  fs::path path = fs::temp_directory_path() / ("raster-bench-" + std::to_string(getpid()));
  ~WorkDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

// A column of the project's: its backend with its own long-lived renderer and frame.
struct Runner {
  std::size_t column;
  std::string backend;
  std::unique_ptr<Backends> backends;
  RenderResult result;
};

// The columns: the anchor's first, most threads first; then the backends in the order named,
// the cpu once per thread count, each with its own renderer.
std::vector<Runner> add_columns(BenchReport& report, const BenchOptions& o, const std::vector<std::string>& backends,
                                const std::vector<int>& threads, const BenchAnchor& anchor) {
  std::vector<int> most_first = threads;
  std::sort(most_first.rbegin(), most_first.rend());
  if (anchor.asked())
    for (int t : most_first) report.columns.push_back({"llvmpipe GL " + std::to_string(t) + " thr", "llvmpipe-gl", t, false, ""});
  std::vector<Runner> runners;
  for (const std::string& b : backends)
    for (int t : b == "cpu" ? threads : std::vector<int>{0}) {
      runners.push_back({report.columns.size(), b, std::make_unique<Backends>(o.device, "fixed8", o.full, t), {}});
      report.columns.push_back({b == "cpu" ? "cpu " + std::to_string(t) + " thr" : b, b, t, true, ""});
    }
  return runners;
}

// One case: every runner's warm-up frames, the interleaved rounds, then the anchor's process.
BenchCase time_case(BenchReport& report, std::vector<Runner>& runners, const BenchAnchor& anchor, const BenchOptions& o,
                    const std::string& scene, const LoadedScene& loaded, Mode mode, float angle) {
  const std::string name = scene + "/" + std::string(mode_name(mode)) + "/" + case_angle(angle);
  BenchCase c{scene, std::string(mode_name(mode)), angle, loaded.scene.width, loaded.scene.height,
              std::vector<BenchCell>(report.columns.size())};
  const FrameOutputs outputs = o.full ? FrameOutputs::all() : FrameOutputs::colour_only();
  auto render = [&](Runner& r) {
    try {
      r.backends->render(r.backend, loaded, mode, angle, r.result, outputs);
    } catch (const DeviceError& error) {
      throw DeviceError(std::string(error.what()) + " (raster bench --backends cpu runs without a device)");
    }
  };
  for (Runner& r : runners)
    for (int k = 0; k < WARMUP; ++k) render(r);
  for (int round = 0; round < o.repeat; ++round)
    for (Runner& r : runners) {
      const auto start = std::chrono::steady_clock::now();
      render(r);
      c.cells[r.column].ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
  for (std::size_t k = 0; k < report.columns.size(); ++k) {
    BenchColumn& column = report.columns[k];
    if (column.backend == "llvmpipe-gl") c.cells[k] = anchor.run(loaded, mode, angle, column.threads, o.repeat, name, column.device);
  }
  return c;
}

int run_bench(const BenchOptions& o) {
  // Every option and the set checked before anything runs: a bad one writes nothing.
  if (o.repeat < 1 || o.repeat > 1000) input_error("--repeat", "expected 1 to 1000 timed frames per cell");
  const int hardware = std::max(1, int(std::thread::hardware_concurrency()));
  const std::vector<std::string> backends = parse_backends(o.backends);
  const std::vector<int> threads = parse_threads(o.threads, hardware);
  WorkDir work;
  const BenchAnchor anchor(o.anchor, o.exec_timeout, work.path);
  const SceneSet set = load_scene_set(o.set.empty() ? asset_dir() + "/scenes/sets/bench.json" : o.set);
  // (main() has set the allocator for frame after frame, as for every subcommand: steady_allocator.h.)

  BenchReport report;
  report.set = set.path;
  report.repeat = o.repeat, report.warmup = WARMUP, report.hardware_threads = hardware, report.full = o.full;
  report.anchor = anchor.description();
  report.started_utc = utc_now();
  report.load_average_start = load_average();
  std::vector<Runner> runners = add_columns(report, o, backends, threads, anchor);
  fs::remove(o.out);  // a file from an earlier run must not pass for this one's
  std::size_t total = 0, done = 0;
  for (const SceneSetEntry& e : set.scenes) total += e.modes.size() * e.angles.size();
  SceneCache scenes;
  for (const SceneSetEntry& e : set.scenes)
    for (Mode mode : e.modes) {
      const LoadedScene& loaded = scenes.get(mode, SceneChoice{e.scene, e.mesh, e.texture, e.size, {}, {}});
      for (float angle : e.angles) {
        std::cerr << "bench [" << ++done << "/" << total << "] " << e.name << "/" << mode_name(mode) << "/" << case_angle(angle) << "\n";
        report.cases.push_back(time_case(report, runners, anchor, o, e.name, loaded, mode, angle));
      }
    }
  report.load_average_end = load_average();
  for (const Runner& r : runners)
    report.columns[r.column].device = r.backend == "gpu" ? r.backends->gpu_device_name()
                                      : r.backend == "vk-raster" ? r.backends->vk_raster_label() : "";

  const std::string json = bench_json(report);
  if (fs::path(o.out).has_parent_path()) fs::create_directories(fs::path(o.out).parent_path());
  write_files_atomically({{o.out, {json.begin(), json.end()}}});
  std::cout << bench_table(report) << "wrote " << fs::absolute(o.out).lexically_normal().string() << "\n";
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* c = app.add_subcommand("bench", "Time every backend on a scene set beside llvmpipe's OpenGL: a table and bench.json");
  c->add_option("--set", o->set, "scene-set file (JSON); default: assets/scenes/sets/bench.json (the ogre, the million-triangle grid)");
  c->add_option("--backends", o->backends, "comma-separated: cpu, gpu, vk-raster")->capture_default_str();
  c->add_option("--threads", o->threads, "cpu and the anchor: thread counts, each a column (all: every hardware thread)")
      ->capture_default_str();
  c->add_option("--repeat", o->repeat, "timed frames per cell, in interleaved rounds (median and minimum reported)")
      ->capture_default_str();
  c->add_option("--out", o->out, "JSON to write (docs/benchmarks.md, \"raster bench\")")->capture_default_str();
  c->add_option("--anchor", o->anchor, "llvmpipe GL: auto (the build's examples/gl-raster; not available without it), "
                                       "none, or a command line that speaks the exec protocol (docs/external.md) and takes --time N")->capture_default_str();
  c->add_option("--device", o->device, "gpu, vk-raster: Vulkan device index from `raster devices`");
  c->add_flag("--full", o->full, "every buffer returned, nothing left out (default: colour only, what `raster render --out` asks)");
  c->add_option("--exec-timeout", o->exec_timeout, "seconds the anchor may take a case")->capture_default_str();
  c->callback([o, &exit_status] { exit_status = run_bench(*o); });
}

}  // namespace ro
