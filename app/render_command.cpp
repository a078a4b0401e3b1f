// `raster render`: one scene, one mode (or all of them), to PNG plus optional depth, id and stats.
#include "render_command.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "backends.h"
#include "numeric_variant.h"
#include "errors.h"
#include "frame_outputs.h"
#include "image_io.h"
#include "renderer.h"
#include "scene_choice.h"
#include "triangle_file.h"

namespace ro {
namespace {

struct RenderOptions {
  std::string backend = "cpu";
  std::string numeric = "fixed8";  // the contract
  std::string mode = "all";
  SceneChoice scene;
  float angle_deg = 0.0f;
  int device = -1;  // gpu: physical device index (-1: RASTER_DEVICE, else the first suitable)
  bool full = false;     // the whole pipeline, nothing left out
  bool explain = false;  // print the frame plan's left-out items
  int threads = 0;       // cpu: render threads, 0 for every core
  int repeat = 1;        // render each frame this many times; the files are the last one's
  std::string out, out_dir = "out", depth_out, id_out, stats_out;
  std::string triangles_out;  // the frame after the vertex stage (docs/external.md)
};

// Renders one mode and adds its files to `files`; returns the summary line.
std::string render_one(Backends& backends, SceneCache& scenes, Mode mode, const RenderOptions& o,
                       const std::string& png_path, bool single, OutputFiles& files) {
  const LoadedScene& loaded = scenes.get(mode, o.scene);
  // Only the buffers this run writes: the id file holds the texel indices too.
  FrameOutputs outputs = FrameOutputs::colour_only();
  outputs.depth = single && !o.depth_out.empty();
  outputs.ids = outputs.texels = single && !o.id_out.empty();
  RenderResult r;
  std::vector<double> ms;
  for (int k = 0; k < o.repeat; ++k) {  // the same frame again into the same buffers
    backends.render(o.backend, loaded, mode, o.angle_deg, r, outputs);
    ms.push_back(r.stats.ms);
  }
  const FrameTimes times = frame_times(ms);
  const FrameTimes* repeated = o.repeat > 1 ? &times : nullptr;
  if (r.stats.rejected_non_finite)
    std::cerr << "warning: " << r.stats.rejected_non_finite
              << " triangles with a NaN or infinite window coordinate (an overflowing transform) were not drawn\n";
  const Framebuffer& fb = r.framebuffer;
  files.emplace_back(png_path, encode_png(fb.width, fb.height, fb.colour));
  if (single && !o.depth_out.empty()) files.emplace_back(o.depth_out, depth_pfm(fb));
  if (single && !o.id_out.empty()) files.emplace_back(o.id_out, id_pfm(fb, r.objects));
  if (single && !o.triangles_out.empty() && loaded.scene.camera.projection == Projection::perspective)
    input_error("--triangles-out", "a perspective frame has no triangle file (its records are orthographic window "
                                   "positions); an adapter reads the camera from the scene (docs/external.md)");
  if (single && !o.triangles_out.empty())
    for (auto& f : triangle_files(loaded, mode, o.angle_deg, o.triangles_out)) files.push_back(std::move(f));
  if (single && !o.stats_out.empty()) {
    std::string j = stats_json(r.stats, fb.width, fb.height, o.angle_deg, repeated);
    files.emplace_back(o.stats_out, std::vector<std::uint8_t>(j.begin(), j.end()));
  }
  std::string plan;
  if (o.explain)
    for (const LeftOut& l : r.stats.left_out) plan += std::string(mode_name(mode)) + ": left out: " + l.item + ": " + l.reason + "\n";
  if (o.explain && r.stats.left_out.empty()) plan = std::string(mode_name(mode)) + ": left out: nothing (the whole pipeline runs)\n";
  return plan + summary_line(r.stats, repeated) + " -> " + png_path;
}

int run_render(const RenderOptions& o) {
  if (!std::isfinite(o.angle_deg)) input_error("--angle", "must be a finite number of degrees");
  Backends backends(o.device, o.numeric, o.full, o.threads);  // one device for every mode of the run
  SceneCache scenes;
  if (o.mode == "all") {
    if (!o.out.empty() || !o.depth_out.empty() || !o.id_out.empty() || !o.stats_out.empty() || !o.triangles_out.empty())
      input_error("--mode all", "writes DIR/<mode>.png into --out-dir; --out, --depth-out, --id-out, --stats-json and "
                                "--triangles-out need one --mode");
    // Every mode is rendered before any file is written: a failing mode leaves no images.
    OutputFiles files;
    std::vector<std::string> lines;
    for (int m = 0; m < MODE_COUNT; ++m) {
      const Mode mode = static_cast<Mode>(m);
      const auto png = std::filesystem::path(o.out_dir) / (std::string(mode_name(mode)) + ".png");
      lines.push_back(render_one(backends, scenes, mode, o, png.string(), false, files));
    }
    std::filesystem::create_directories(o.out_dir);
    write_files_atomically(files);
    for (const std::string& line : lines) std::cout << line << "\n";
    if (o.backend == "vk-raster") std::cout << "vk-raster: " << backends.vk_raster_description() << "\n";
    std::cout << "wrote " << MODE_COUNT << " images to " << std::filesystem::absolute(o.out_dir).lexically_normal().string() << "\n";
    return 0;
  }
  const std::optional<Mode> mode = parse_mode(o.mode);
  if (!mode) {
    std::string names;
    for (auto n : MODE_NAMES) names += " " + std::string(n);
    input_error("--mode", "unknown mode '" + o.mode + "' (one of:" + names + ", or all)");
  }
  OutputFiles files;
  const std::string line = render_one(backends, scenes, *mode, o, o.out.empty() ? std::string(mode_name(*mode)) + ".png" : o.out, true, files);
  write_files_atomically(files);
  std::cout << line << "\n";
  if (o.backend == "vk-raster") std::cout << "vk-raster: " << backends.vk_raster_description() << "\n";
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand("render", "Render a scene to PNG (and depth, id, stats)");
  render->add_option("--backend", o->backend, "cpu, gpu or vk-raster")->check(CLI::IsMember({"cpu", "gpu", "vk-raster"}))->capture_default_str();
  render->add_option("--numeric", o->numeric, "numeric variant: " + numeric_names() +
                                                 " (docs/study.md; the gpu backend runs all but exact)")->capture_default_str();
  render->add_option("--device", o->device, "gpu: Vulkan device index from `raster devices` (default: RASTER_DEVICE, else the first suitable)");
  render->add_option("--mode", o->mode, "wireframe, depth, faceted, smooth, texture, texture-faceted, "
                                         "texture-smooth, multi-object, or all")->capture_default_str();
  render->add_option("--scene", o->scene.scene, "scene file (JSON); default: the built-in default scene");
  render->add_option("--mesh", o->scene.mesh, "OBJ that replaces the first object's mesh");
  render->add_option("--texture", o->scene.texture, "texture (.tex or PNG) for the first object");
  render->add_option("--size", o->scene.size, "framebuffer size WIDTHxHEIGHT (default from the scene: 1600x900)");
  render->add_option("--projection", o->scene.projection, "camera: orthographic (the seed) or perspective "
                                                         "(fovy 40, near 1, far 100 unless the scene is perspective; docs/perspective.md)");
  render->add_option("--fovy", o->scene.fovy_deg, "perspective: vertical field of view in degrees, in (0, 180)");
  render->add_option("--angle", o->angle_deg, "rotation angle in degrees, added to each object's own")->capture_default_str();
  render->add_option("--out", o->out, "PNG to write (default: MODE.png)");
  render->add_option("--out-dir", o->out_dir, "folder for --mode all")->capture_default_str();
  render->add_option("--depth-out", o->depth_out, "depth buffer as PFM (one channel, window z)");
  render->add_option("--id-out", o->id_out, "triangle ids as PFM (object id, triangle index, texel index; -1 for none)");
  render->add_option("--triangles-out", o->triangles_out,
                     "the frame's triangles after the vertex stage: FILE.json and FILE.bin beside it (docs/external.md)");
  render->add_option("--stats-json", o->stats_out, "counts, time and what was left out, as JSON");
  render->add_flag("--full", o->full, "run the whole pipeline, leaving out nothing the scene does not need (docs/numerics.md, \"Leaving out\")");
  render->add_option("--threads", o->threads, "cpu: render threads (default 0: every core; the image is the same for any count)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  render->add_option("--repeat", o->repeat, "render each frame N times and report the median and minimum ms "
                                             "(summary line, stats JSON); the files are the last frame's")
      ->check(CLI::PositiveNumber)->capture_default_str();
  render->add_flag("--explain", o->explain, "print what the frame plan left out and why, one line each");
  render->callback([o, &exit_status] { exit_status = run_render(*o); });
}

}  // namespace ro
