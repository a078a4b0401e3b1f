#include "bench_anchor.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "errors.h"
#include "exec_backend.h"

namespace ro {
namespace fs = std::filesystem;

namespace {

// A word for split_command_line: single-quoted, each ' as '\''.
std::string shell_word(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool is_executable(const fs::path& p) { return fs::is_regular_file(p) && access(p.c_str(), X_OK) == 0; }

// argv[0] as posix_spawnp finds it: a path where it has a slash, else on PATH.
bool can_spawn(const std::string& program) {
  if (program.find('/') != std::string::npos) return is_executable(program);
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t colon = std::min(dirs.find(':', start), dirs.size());
    if (is_executable(fs::path(dirs.substr(start, colon - start)) / program)) return true;
    start = colon + 1;
  }
  return false;
}

}  // namespace

BenchAnchor::BenchAnchor(const std::string& choice, double timeout_s, fs::path work_dir)
    : timeout_s_(timeout_s), work_dir_(std::move(work_dir)) {
  if (!(timeout_s > 0.0)) input_error("--exec-timeout", "must be a positive number of seconds");
  if (choice == "none") {
    asked_ = false;
    return;
  }
  if (choice == "auto") {
    // The build tree's layout: build/DIR/app/raster beside build/DIR/examples/gl-raster.
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error);
    const fs::path gl = (self.parent_path() / ".." / "examples" / "gl-raster").lexically_normal();
    if (error || !is_executable(gl)) {
      unavailable_ = "gl-raster is not built (no " + gl.string() + "; examples/CMakeLists.txt builds it where EGL, "
                     "libOpenGL, nlohmann-json and stb are installed: libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri)";
      return;
    }
    command_ = shell_word(gl.string()), shown_ = gl.string();
    return;
  }
  const std::string command = is_exec_backend(choice) ? choice.substr(5) : choice;  // "exec:" as --backends names it
  const std::vector<std::string> words = split_command_line("--anchor", command);
  if (!can_spawn(words[0])) input_error("--anchor", "cannot run '" + words[0] + "': not found or not executable");
  command_ = shown_ = command;
}

std::string BenchAnchor::description() const {
  if (!asked_) return "none";
  return unavailable_.empty() ? shown_ + " --time N, under LP_NUM_THREADS" : "not available: " + unavailable_;
}

BenchCell BenchAnchor::run(const LoadedScene& scene, Mode mode, float angle_deg, int threads, int frames,
                           const std::string& case_name, std::string& renderer) const {
  BenchCell cell;
  if (!unavailable_.empty()) {
    cell.not_available = unavailable_;
    return cell;
  }
  const std::string threads_text = std::to_string(threads);
  const ExecBackend exec("exec:env LP_NUM_THREADS=" + threads_text + " " + command_ + " --time " + std::to_string(frames),
                         timeout_s_);
  const fs::path dir = work_dir_ / ("anchor-" + threads_text);
  const ExecOutcome outcome = exec.run(scene, mode, angle_deg, "fixed8", case_name, dir);
  if (!outcome.frame) {
    cell.not_available = outcome.failure;
    return cell;
  }
  const fs::path times = dir / "out" / "times.json";  // ExecBackend's OUT_DIR is DIR/out
  std::ifstream in(times);
  if (!in) {
    cell.not_available = exec.spec() + ": wrote no times.json (does it take --time N? examples/gl-raster does)";
    return cell;
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    cell.ms = j.at("frames_ms").get<std::vector<double>>();
    if (j.contains("gl_renderer") && j["gl_renderer"].is_string()) renderer = j["gl_renderer"];
  } catch (const nlohmann::json::exception& e) {
    cell.ms.clear();
    cell.not_available = times.string() + ": " + e.what();
    return cell;
  }
  if (int(cell.ms.size()) != frames) {
    cell.not_available = times.string() + ": " + std::to_string(cell.ms.size()) + " frames, asked " + std::to_string(frames);
    cell.ms.clear();
  }
  if (!std::all_of(cell.ms.begin(), cell.ms.end(), [](double ms) { return ms > 0.0; })) {
    cell.not_available = times.string() + ": a frame time that is not a positive number";
    cell.ms.clear();
  }
  return cell;
}

}  // namespace ro
