// `raster view`: an animated window onto either backend (docs/view.md). The loop: handle keys,
// advance the clock by wall time, render the frame at the window's size, present it, then the
// title, --print-state lines and saves.
#include "view_command.h"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <deque>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "backends.h"
#include "numeric_variant.h"
#include "errors.h"
#include "gpu_context.h"
#include "image_io.h"
#include "presenter.h"
#include "scene_choice.h"
#include "view_animation.h"
#include "view_frame.h"
#include "view_scenes.h"
#include "view_window.h"

namespace ro {
namespace {

using Clock = std::chrono::steady_clock;

struct ViewOptions {
  std::string backend = "cpu";
  std::string numeric = "fixed8";  // the cpu backend's numeric variant
  bool full = false;               // the whole pipeline, nothing left out
  int threads = 0;                 // cpu: render threads, 0 for every core
  std::string mode = "texture-smooth";
  ViewSources sources;
  std::string size = "1600x900";
  int device = -1;
  std::string save_dir = ".";
  bool print_state = false, print_timing = false;
  long frames = 0;             // 0: until Esc
  double exit_after_s = 0.0;   // 0: until Esc
};

const char* const NO_WINDOW_HINT = "; `raster render` writes the same frames to PNG files without a window";

// raster-view-001.png, -002, ... : the first name not taken in `dir`.
std::string next_save_path(const std::string& dir) {
  for (int i = 1;; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "raster-view-%03d.png", i);
    const auto p = std::filesystem::path(dir) / name;
    if (!std::filesystem::exists(p)) return p.string();
  }
}

// Seconds and frames per --print-timing line, and their sums.
struct Timing {
  Clock::time_point start = Clock::now();
  long frames = 0;
  ViewFrame frame;  // its buffers are reused from frame to frame
  double render_ms = 0.0, present_ms = 0.0;
  void add(double render, double present) { ++frames, render_ms += render, present_ms += present; }
  void maybe_print(const ViewerState& s) {
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (seconds < 1.0) return;
    const double n = frames ? double(frames) : 1.0;
    std::printf("timing mode=%s backend=%s diff=%d frames=%ld render_ms=%.2f present_ms=%.2f frame_ms=%.2f\n",
                std::string(mode_name(s.mode)).c_str(), s.backend.c_str(), int(s.diff), frames, render_ms / n,
                present_ms / n, 1000.0 * seconds / n);
    std::fflush(stdout);
    *this = Timing{};
  }
};

int run_view(const ViewOptions& o) {
  ViewerState state;
  const std::optional<Mode> mode = parse_mode(o.mode);
  if (!mode) input_error("--mode", "unknown mode '" + o.mode + "'");
  state.mode = *mode;
  state.backend = o.backend;
  int width = 0, height = 0;
  parse_size("--size", o.size, width, height);
  if (!std::filesystem::is_directory(o.save_dir)) input_error("--save-dir", "'" + o.save_dir + "' is not a folder");
  ViewScenes scenes(o.sources);
  // Bad files are reported before a window opens; P starts from the scene's projection.
  state.perspective = scenes.get(state.mode, state.model).scene.camera.projection == Projection::perspective;

  std::unique_ptr<ViewWindow> window;
  std::unique_ptr<gpu::Presenter> presenter;
  try {
    window = std::make_unique<ViewWindow>(width, height, "raster view");
    presenter = std::make_unique<gpu::Presenter>(window->vulkan_extensions(), window->surface_factory(), o.device,
                                                 gpu::validation_requested());
  } catch (const NoDisplay& e) {
    std::cerr << "raster view: " << e.what() << NO_WINDOW_HINT << "\n";
    return 2;
  } catch (const DeviceError& e) {
    std::cerr << "raster view: no Vulkan device can show the window: " << e.what() << NO_WINDOW_HINT << "\n";
    return 2;
  }
  Backends backends(o.device, o.numeric, o.full, o.threads);
  AnimationClock clock;
  Timing timing;
  bool print_pending = true, backend_failed = false;
  int saves_pending = 0;
  std::deque<ViewKey> keys;  // pressed, not yet applied
  long frames = 0;
  ViewFrame frame;  // its buffers are reused from frame to frame
  int shown_w = 0, shown_h = 0;  // the window size of the last state line
  const Clock::time_point start = Clock::now();
  Clock::time_point last = start, last_title = start;

  while (!window->close_requested()) {
    window->poll();
    for (ViewKey key : window->take_keys()) keys.push_back(key);
    // One change a frame: every key's state is drawn (and gets its --print-state line) before
    // the next key applies, however fast they arrive.
    bool quit = false;
    while (!keys.empty() && !quit) {
      const KeyEffect e = apply_key(state, keys.front());
      keys.pop_front();
      quit = e.quit;
      saves_pending += e.save;
      if (e.changed || e.save) {
        print_pending = true;
        break;
      }
    }
    if (quit) break;
    int fb_w = 0, fb_h = 0;
    window->framebuffer_size(fb_w, fb_h);
    if (fb_w <= 0 || fb_h <= 0) {  // minimised: nothing to draw
      window->wait(0.1);
      last = Clock::now();
      continue;
    }
    const Clock::time_point now = Clock::now();
    clock.advance(std::chrono::duration<double>(now - last).count(), state);
    last = now;
    const LoadedScene scene = animated_scene(scenes.get(state.mode, state.model), state, clock, fb_w, fb_h);
    try {
      draw_view_frame(backends, scene, state, frame);
      frame.facts.angle_deg = clock.angle_deg();
    } catch (const DeviceError& e) {
      if (state.backend == "cpu" && !state.diff) throw;
      std::cerr << "raster view: the " << state.backend << " backend failed: " << e.what() << "; showing the cpu backend\n";
      state.backend = "cpu", state.diff = false, backend_failed = true, print_pending = true;
      continue;
    }
    const Clock::time_point present_start = Clock::now();
    if (!presenter->present(frame.rgba->data(), frame.width, frame.height, fb_w, fb_h)) continue;
    const double present_ms = std::chrono::duration<double, std::milli>(Clock::now() - present_start).count();
    ++frames;
    if (fb_w != shown_w || fb_h != shown_h) print_pending = true, shown_w = fb_w, shown_h = fb_h;  // resized
    timing.add(frame.facts.ms, present_ms);
    if (print_pending || now - last_title > std::chrono::milliseconds(250)) {
      window->set_title(window_title(state, frame.facts));
      last_title = now;
    }
    for (; saves_pending > 0; --saves_pending) {
      const std::string path = next_save_path(o.save_dir);
      write_files_atomically({{path, encode_png(frame.width, frame.height, *frame.rgba)}});
      std::cout << "saved " << path << " " << frame.width << "x" << frame.height << std::endl;
    }
    if (print_pending && o.print_state) std::cout << state_line(state, frame.facts) << std::endl;
    print_pending = false;
    if (o.print_timing) timing.maybe_print(state);
    if (o.frames > 0 && frames >= o.frames) break;
    if (o.exit_after_s > 0 && std::chrono::duration<double>(Clock::now() - start).count() >= o.exit_after_s) break;
  }
  if (const std::size_t n = presenter->validation_messages()) {
    std::cerr << "raster view: " << n << " Vulkan validation message(s) from the presenter\n";
    return 2;
  }
  if (backend_failed) return 2;
  return 0;
}

}  // namespace

void add_view_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* view = app.add_subcommand("view", "Show either backend animated in a window (keys: W R X Y Z L M B D S Esc)");
  view->add_option("--backend", o->backend, "cpu, gpu or vk-raster (B cycles them)")->check(CLI::IsMember({"cpu", "gpu", "vk-raster"}))->capture_default_str();
  view->add_option("--mode", o->mode, "first mode (W cycles): wireframe, depth, faceted, smooth, texture, "
                                      "texture-faceted, texture-smooth, multi-object")->capture_default_str();
  view->add_option("--scene", o->sources.scene, "scene file (JSON); default: the built-in default scene");
  view->add_option("--mesh", o->sources.mesh, "OBJ for the model (default: ../shared/assets/meshes/ogre.obj if present, else the scene's)");
  view->add_option("--texture", o->sources.texture, "texture (.tex or PNG) for the model");
  view->add_option("--projection", o->sources.projection, "first camera (P toggles): orthographic or perspective (docs/perspective.md)");
  view->add_option("--fovy", o->sources.fovy_deg, "perspective: vertical field of view in degrees");
  view->add_option("--size", o->size, "initial window size WIDTHxHEIGHT (frames follow the window's size)")->capture_default_str();
  view->add_option("--numeric", o->numeric, "numeric variant: " + numeric_names() + " (the gpu backend runs all but exact)")
      ->capture_default_str();
  view->add_option("--device", o->device, "Vulkan device index from `raster devices` (presentation and gpu backend)");
  view->add_option("--save-dir", o->save_dir, "folder for S (raster-view-NNN.png)")->capture_default_str();
  view->add_flag("--print-state", o->print_state, "print a state line after the first frame, each key and each save (for scripts and tests)");
  view->add_flag("--print-timing", o->print_timing, "print mean render and frame times once a second");
  view->add_option("--threads", o->threads, "cpu: render threads (default 0: every core; the frame is the same for any count)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  view->add_flag("--full", o->full, "run the whole pipeline, leaving out nothing the frame does not need");
  view->add_option("--frames", o->frames, "exit (status 0) after this many presented frames");
  view->add_option("--exit-after-seconds", o->exit_after_s, "exit (status 0) after this many seconds");
  view->callback([o, &exit_status] { exit_status = run_view(*o); });
}

}  // namespace ro
