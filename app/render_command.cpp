// `raster render`: one scene, one mode (or all of them), to PNG plus optional depth, id and stats.
#include "render_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>

#include "errors.h"
#include "frame_outputs.h"
#include "image_io.h"
#include "gpu_renderer.h"
#include "renderer.h"

namespace ro {
namespace {

struct RenderOptions {
  std::string backend = "cpu";
  std::string mode = "all";
  std::string scene, mesh, texture, size;
  float angle_deg = 0.0f;
  int device = -1;  // gpu: physical device index (-1: RASTER_DEVICE, else the first suitable)
  std::string out, out_dir = "out", depth_out, id_out, stats_out;
};

void parse_size(const std::string& text, Scene& scene) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex(R"((\d{1,9})x(\d{1,9}))")))
    input_error("--size", "expected WIDTHxHEIGHT such as 1600x900, got '" + text + "'");
  check_size("--size", std::stoll(m[1]), std::stoll(m[2]));
  scene.width = std::stoi(m[1]), scene.height = std::stoi(m[2]);
}

// The scene for one mode: --scene, else the bundled two-object scene for multi-object and the
// default scene for the rest; then the command-line overrides.
Scene scene_for(Mode mode, const RenderOptions& o) {
  Scene s = !o.scene.empty()                ? load_scene_file(o.scene)
            : mode == Mode::multi_object    ? load_scene_file(multi_object_scene_path())
                                            : default_scene();
  if (!o.size.empty()) parse_size(o.size, s);
  if (!o.mesh.empty()) s.objects[0].mesh = o.mesh, s.objects[0].texture = o.texture;
  else if (!o.texture.empty()) s.objects[0].texture = o.texture;
  return s;
}

LoadedScene load_for(const Scene& s, const RenderOptions& o) {
  LoadedScene loaded = load_scene(s);
  for (LoadedObject& obj : loaded.objects) {
    const Mesh& m = *obj.mesh;
    if (m.normals_computed) std::cerr << "note: " << m.path << " has no normals; using averaged face normals\n";
    if (!m.has_uvs) std::cerr << "note: " << m.path << " has no texture coordinates; texture modes use white texels\n";
    // A mesh given by --mesh with UVs but no texture anywhere gets the default checker.
    if (obj.id == 0 && !o.mesh.empty() && !obj.texture && m.has_uvs) {
      obj.texture = std::make_shared<Texture>(load_texture(default_scene().objects[0].texture));
      std::cerr << "note: no texture for " << m.path << "; using the default checker\n";
    }
  }
  return loaded;
}

void render_one(Mode mode, const RenderOptions& o, const std::string& png_path, bool single, GpuRenderer* gpu) {
  const Scene scene = scene_for(mode, o);
  const LoadedScene loaded = load_for(scene, o);
  RenderResult r = gpu ? gpu->render(loaded, mode, o.angle_deg) : render_cpu(loaded, mode, o.angle_deg);
  if (r.stats.rejected_guard_band)
    std::cerr << "warning: " << r.stats.rejected_guard_band << " triangles beyond the guard band were not drawn\n";
  const Framebuffer& fb = r.framebuffer;
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> files;
  files.emplace_back(png_path, encode_png(fb.width, fb.height, fb.colour));
  if (single && !o.depth_out.empty()) files.emplace_back(o.depth_out, depth_pfm(fb));
  if (single && !o.id_out.empty()) files.emplace_back(o.id_out, id_pfm(fb, r.objects));
  if (single && !o.stats_out.empty()) {
    std::string j = stats_json(r.stats, fb.width, fb.height, o.angle_deg);
    files.emplace_back(o.stats_out, std::vector<std::uint8_t>(j.begin(), j.end()));
  }
  write_files_atomically(files);
  std::cout << summary_line(r.stats) << " -> " << png_path << "\n";
}

int run_render(const RenderOptions& o) {
  std::unique_ptr<GpuRenderer> gpu;  // one device for every mode of the run
  if (o.backend == "gpu") {
    GpuOptions options;
    options.device = o.device;
    gpu = std::make_unique<GpuRenderer>(options);
  }
  if (o.mode == "all") {
    if (!o.out.empty() || !o.depth_out.empty() || !o.id_out.empty() || !o.stats_out.empty())
      input_error("--mode all", "writes DIR/<mode>.png into --out-dir; --out, --depth-out, --id-out and --stats-json need one --mode");
    std::filesystem::create_directories(o.out_dir);
    for (int m = 0; m < MODE_COUNT; ++m) {
      const Mode mode = static_cast<Mode>(m);
      render_one(mode, o, (std::filesystem::path(o.out_dir) / (std::string(mode_name(mode)) + ".png")).string(), false, gpu.get());
    }
    std::cout << "wrote " << MODE_COUNT << " images to " << std::filesystem::absolute(o.out_dir).lexically_normal().string() << "\n";
    return 0;
  }
  const std::optional<Mode> mode = parse_mode(o.mode);
  if (!mode) {
    std::string names;
    for (auto n : MODE_NAMES) names += " " + std::string(n);
    input_error("--mode", "unknown mode '" + o.mode + "' (one of:" + names + ", or all)");
  }
  render_one(*mode, o, o.out.empty() ? std::string(mode_name(*mode)) + ".png" : o.out, true, gpu.get());
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand("render", "Render a scene to PNG (and depth, id, stats)");
  render->add_option("--backend", o->backend, "cpu or gpu")->check(CLI::IsMember({"cpu", "gpu"}))->capture_default_str();
  render->add_option("--mode", o->mode, "wireframe, depth, faceted, smooth, texture, texture-faceted, "
                                         "texture-smooth, multi-object, or all")->capture_default_str();
  render->add_option("--scene", o->scene, "scene file (JSON); default: the built-in default scene");
  render->add_option("--mesh", o->mesh, "OBJ that replaces the first object's mesh");
  render->add_option("--texture", o->texture, "texture (.tex or PNG) for the first object");
  render->add_option("--size", o->size, "framebuffer size WIDTHxHEIGHT (default from the scene: 1600x900)");
  render->add_option("--angle", o->angle_deg, "rotation angle in degrees, added to each object's own")->capture_default_str();
  render->add_option("--device", o->device, "gpu: Vulkan device index from `raster devices` (default: RASTER_DEVICE, else the first suitable)");
  render->add_option("--out", o->out, "PNG to write (default: MODE.png)");
  render->add_option("--out-dir", o->out_dir, "folder for --mode all")->capture_default_str();
  render->add_option("--depth-out", o->depth_out, "depth buffer as PFM (one channel, window z)");
  render->add_option("--id-out", o->id_out, "triangle ids as PFM (object id, triangle index, 0; -1 for none)");
  render->add_option("--stats-json", o->stats_out, "counts and time as JSON");
  render->callback([o, &exit_status] { exit_status = run_render(*o); });
}

}  // namespace ro
