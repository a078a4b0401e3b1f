#include "exec_backend.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "errors.h"
#include "frame_data.h"
#include "image_io.h"
#include "triangle_file.h"

extern char** environ;

namespace ro {
namespace fs = std::filesystem;

bool is_exec_backend(const std::string& spec) { return spec.rfind("exec:", 0) == 0; }

std::vector<std::string> split_backend_list(const std::string& list) {
  std::vector<std::string> items;
  std::size_t start = 0;
  char quote = 0;
  for (std::size_t i = 0; i <= list.size(); ++i) {
    const char c = i < list.size() ? list[i] : ',';
    if (quote) quote = c == quote ? 0 : quote;
    else if (c == '\'' || c == '"') quote = c;
    else if (c == '\\') ++i;
    else if (c == ',') {
      if (i > start) items.push_back(list.substr(start, i - start));
      start = i + 1;
    }
  }
  if (quote) input_error("--backends", std::string("unterminated ") + quote + " in '" + list + "'");
  return items;
}

std::vector<std::string> split_command_line(const std::string& where, const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(word), word.clear(), in_word = false;
      continue;
    }
    in_word = true;
    if (c == '\\') {
      if (++i == line.size()) input_error(where, "the command line ends in a backslash");
      word += line[i];
    } else if (c == '\'' || c == '"') {
      const std::size_t end = line.find(c, i + 1);
      if (end == std::string::npos) input_error(where, std::string("unterminated ") + c + " in the command line");
      for (std::size_t k = i + 1; k < end; ++k) {
        if (c == '"' && line[k] == '\\' && k + 1 < end && (line[k + 1] == '"' || line[k + 1] == '\\')) ++k;
        word += line[k];
      }
      i = end;
    } else {
      word += c;
    }
  }
  if (in_word) words.push_back(word);
  if (words.empty()) input_error(where, "no command after exec:");
  return words;
}

ExecBackend::ExecBackend(const std::string& spec, double timeout_s)
    : spec_(spec), argv_(split_command_line("--backends", spec.substr(5))), timeout_s_(timeout_s) {
  if (!(timeout_s > 0.0)) input_error("--exec-timeout", "must be a positive number of seconds");
}

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The last few lines of what the command wrote to stderr, for the failure's reason.
std::string stderr_tail(const fs::path& path) {
  std::string text = read_text(path);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (text.empty()) return "";
  std::size_t start = 0, end = text.size();  // after the fifth newline from the end
  for (int lines = 0; lines < 5; ++lines) {
    const std::size_t newline = end == 0 ? std::string::npos : text.rfind('\n', end - 1);
    if (newline == std::string::npos) break;
    start = newline + 1, end = newline;
  }
  std::string tail = text.substr(start);
  if (tail.size() > 800) tail = "..." + tail.substr(tail.size() - 800);
  for (char& c : tail)
    if (c == '\n') c = '|';
  return "; stderr: " + tail;
}

// Runs argv with stdin from /dev/null and stdout, stderr into files, in its own process group
// (so a timeout kills what it started too). Returns the wait status, or nullopt on a timeout.
std::optional<int> run_process(const std::vector<std::string>& argv, const fs::path& dir, double timeout_s) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, (dir / "stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, (dir / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, args[0], &files, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (error != 0) input_error("--backends", "cannot run '" + argv[0] + "': " + std::strerror(error));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    int status = 0;
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) return status;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      return std::nullopt;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

ExecOutcome ExecBackend::run(const LoadedScene& loaded, Mode mode, float angle_deg, const std::string& numeric,
                             const std::string& case_name, const fs::path& case_dir) const {
  const fs::path dir = fs::absolute(case_dir).lexically_normal(), out = dir / "out";
  fs::remove_all(dir);
  fs::create_directories(out);
  const Scene& scene = loaded.scene;
  // Perspective frames have no triangle file (its records are window positions after the vertex
  // stage, an orthographic notion): the adapter projects from scene.json's camera (docs/external.md).
  const bool perspective = scene.camera.projection == Projection::perspective;
  OutputFiles files = perspective ? OutputFiles{} : triangle_files(loaded, mode, angle_deg, (dir / "triangles.json").string());
  const std::string scene_text = scene_json(scene);
  files.emplace_back((dir / "scene.json").string(), std::vector<std::uint8_t>(scene_text.begin(), scene_text.end()));
  const nlohmann::json c = {{"schema", "raster-oracle-case"}, {"version", 1}, {"name", case_name},
                            {"scene_file", (dir / "scene.json").string()}, {"mode", mode_name(mode)},
                            {"angle_deg", angle_deg}, {"width", scene.width}, {"height", scene.height},
                            {"numeric", numeric}, {"outputs", {"colour", "ids", "depth"}},
                            {"triangles", perspective ? nlohmann::json(nullptr) : nlohmann::json((dir / "triangles.json").string())}};
  const std::string case_text = c.dump(2) + "\n";
  files.emplace_back((dir / "case.json").string(), std::vector<std::uint8_t>(case_text.begin(), case_text.end()));
  write_files_atomically(files);

  std::vector<std::string> argv = argv_;
  argv.push_back((dir / "case.json").string());
  argv.push_back(out.string());
  ExecOutcome r;
  const auto start = std::chrono::steady_clock::now();
  const std::optional<int> status = run_process(argv, dir, timeout_s_);
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const std::string tail = stderr_tail(dir / "stderr.txt");
  auto fail = [&](const std::string& why) {
    r.failure = spec_ + ": " + why;
    return r;
  };
  if (!status) return fail("ran past the --exec-timeout of " + std::to_string(int(timeout_s_)) + " s (killed)" + tail);
  if (WIFSIGNALED(*status)) return fail("killed by signal " + std::to_string(WTERMSIG(*status)) + " (" + strsignal(WTERMSIG(*status)) + ")" + tail);
  if (WEXITSTATUS(*status) != 0) return fail("exited with status " + std::to_string(WEXITSTATUS(*status)) + tail);
  const fs::path png = out / "color.png", ids = out / "ids.pfm", depth = out / "depth.pfm";
  if (!fs::is_regular_file(png)) return fail("wrote no color.png in " + out.string() + tail);
  try {
    r.frame = frame_from_files(png.string(), fs::is_regular_file(depth) ? depth.string() : "",
                               fs::is_regular_file(ids) ? ids.string() : "");
  } catch (const InputError& e) {
    return fail(e.what());
  }
  // The adapter's own precision for the verdicts (docs/external.md): OUT_DIR/info.json, optional.
  const fs::path info = out / "info.json";
  if (fs::is_regular_file(info)) {
    try {
      const nlohmann::json j = nlohmann::json::parse(std::ifstream(info));
      auto bits = [&](const char* key, std::optional<int>& into) {
        if (!j.contains(key)) return;
        if (!j[key].is_number_integer() || j[key].get<int>() < 1 || j[key].get<int>() > 16)
          throw InputError(info.string() + ": " + key + " must be an integer from 1 to 16");
        into = j[key].get<int>();
      };
      if (!j.is_object()) throw InputError(info.string() + ": expected a JSON object");
      bits("subpixel_bits", r.subpixel_bits);
      bits("subtexel_bits", r.subtexel_bits);
    } catch (const nlohmann::json::exception& e) {
      r.frame.reset();
      return fail(info.string() + ": not valid JSON (" + e.what() + ")");
    } catch (const InputError& e) {
      r.frame.reset();
      return fail(e.what());
    }
  }
  if (r.frame->width != scene.width || r.frame->height != scene.height) {
    const std::string size = std::to_string(r.frame->width) + "x" + std::to_string(r.frame->height);
    r.frame.reset();
    return fail(png.string() + ": size " + size + ", the case is " + std::to_string(scene.width) + "x" + std::to_string(scene.height));
  }
  return r;
}

}  // namespace ro
