// Every backend is a long-lived object (DESIGN.md, "Backends"): whatever frames it drew before,
// a frame must come out exactly as a freshly made renderer draws it alone. The long-lived paths
// users meet (`--mode all`, the window, compare and study over many cases) all render through
// one Backends object, so this test does the same: one Backends renders a seeded random
// sequence of frames (scene, mode, angle, size, outputs asked for, numeric variant, --full),
// and every frame is compared, bit for bit, with the same frame from a new Backends.
//
// Why it is tricky: per-scene and per-frame state (uploaded meshes and textures, per-face
// colours, descriptor sets, buffers grown for a bigger frame, the plan's pipelines) is cached
// across frames; a cache keyed on the wrong thing (a buffer handle a driver reused) keeps
// serving an older frame's data. vk-raster drew faceted frames black that way after another
// mode (issue 27). The references are computed first, once per distinct frame, each by its own
// fresh Backends; then the long-lived one draws the sequence, which revisits frames after others
// (half of it runs of all eight modes in order, as `--mode all` and W draw them).
//
// RASTER_SEQUENCE_SEED and RASTER_SEQUENCE_FRAMES override the seed and the length;
// RASTER_SEQUENCE_VERBOSE=1 prints each frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <sstream>

#include "backends.h"
#include "scene_choice.h"
#include "../test_support.h"

namespace ro {
namespace {

// Distinct frames drawn alone, and frames whose mode runs through all eight in order (as
// `--mode all` and W in the window do), then how many frames the sequence has.
#ifdef RASTER_SANITIZED
constexpr int SINGLE_FRAMES = 4, MODE_RUNS = 1, SEQUENCE_FRAMES = 40;  // ASan: the same checks, fewer frames
#else
constexpr int SINGLE_FRAMES = 16, MODE_RUNS = 3, SEQUENCE_FRAMES = 240;
#endif

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

// The scenes a frame may draw: the default (torus knot, checker), the cube, the shared ogre with
// its texture, the bundled two-object scene, the cube without a texture, and two perspective ones:
// the default seen in perspective, and a ground reaching behind the eye (cut by the near plane).
struct ScenePool {
  std::vector<Scene> scenes;
  std::vector<std::string> names;
  ScenePool() {
    add("default", default_scene());
    add("cube", test::one_object_scene(test::asset("meshes/cube.obj"), test::asset("textures/checker.tex")));
    add("ogre", test::one_object_scene(test::shared_asset("meshes/ogre.obj"), test::shared_asset("textures/ogre.png")));
    add("multi", load_scene_file(multi_object_scene_path()));
    Scene plain = test::one_object_scene(test::asset("meshes/cube.obj"));
    plain.objects[0].diffuse = {0.9f, 0.5f, 0.2f};
    add("cube-untextured", plain);
    Scene perspective = default_scene();
    perspective.camera = perspective_camera(perspective.camera);
    add("default-perspective", perspective);
    add("ground-perspective", load_scene_file(test::asset("scenes/stiff/persp_ground_view.json")));
  }
  void add(const std::string& name, const Scene& s) { scenes.push_back(s), names.push_back(name); }
};

struct FrameSpec {
  int scene = 0;
  Mode mode = Mode::depth;
  float angle = 0.0f;
  int width = 1, height = 1;
  FrameOutputs outputs;
  std::string backend;  // Backends' spec: "cpu-full:fixed4", "gpu", "vk-raster"
  std::string describe(const ScenePool& pool) const {
    std::ostringstream s;
    s << pool.names[std::size_t(scene)] << " " << mode_name(mode) << " angle " << angle << " " << width << "x" << height
      << " " << backend << " outputs" << (outputs.depth ? " depth" : "") << (outputs.ids ? " ids" : "")
      << (outputs.texels ? " texels" : "");
    return s.str();
  }
};

// The variants a backend has (Backends' names); vk-raster has none but the contract.
std::vector<std::string> variants_of(const std::string& backend) {
  if (backend == "vk-raster") return {"fixed8"};
  std::vector<std::string> v = {"fixed8", "fixed8", "fixed4", "fixed12", "fixed16", "fixed4-i32", "float32",
                                "float32-incremental", "homogeneous"};
  if (backend == "cpu") v.push_back("float64");
  return v;
}

FrameSpec random_frame(std::mt19937& rng, const ScenePool& pool, const std::string& backend) {
  auto pick = [&](int n) { return int(std::uniform_int_distribution<int>(0, n - 1)(rng)); };
  static const int sizes[][2] = {{1, 1}, {3, 2}, {17, 1}, {64, 36}, {96, 54}, {123, 77}, {160, 90}, {200, 113}, {256, 144}};
  FrameSpec f;
  f.scene = pick(int(pool.scenes.size()));
  f.mode = Mode(pick(8));
  f.angle = float(pick(72) * 5) + (pick(2) ? 0.0f : 0.37f);
  const auto& size = sizes[pick(int(std::size(sizes)))];
  f.width = size[0], f.height = size[1];
  switch (pick(4)) {
    case 0: f.outputs = FrameOutputs::all(); break;
    case 1: f.outputs = FrameOutputs::colour_only(); break;
    case 2: f.outputs = {true, false, false}; break;
    default: f.outputs = {false, true, true}; break;
  }
  const std::vector<std::string> variants = variants_of(backend);
  const std::string variant = variants[std::size_t(pick(int(variants.size())))];
  f.backend = backend;
  if (backend != "vk-raster" && pick(3) == 0) f.backend += "-full";
  if (variant != "fixed8") f.backend += ":" + variant;
  return f;
}

// The loaded scene of a frame, at its size (each scene's meshes loaded once).
class LoadedScenes {
 public:
  explicit LoadedScenes(const ScenePool& pool) : pool_(pool) {}
  LoadedScene get(const FrameSpec& f) {
    auto it = loaded_.find(f.scene);
    if (it == loaded_.end()) it = loaded_.emplace(f.scene, load_scene(pool_.scenes[std::size_t(f.scene)])).first;
    LoadedScene s = it->second;
    s.scene.width = f.width, s.scene.height = f.height;
    return s;
  }

 private:
  const ScenePool& pool_;
  std::map<int, LoadedScene> loaded_;
};

// The first way `got` differs from `want` in what the frame asked for; "" when it does not.
std::string first_difference(const RenderResult& want, const RenderResult& got, const FrameOutputs& outputs) {
  const Framebuffer &a = want.framebuffer, &b = got.framebuffer;
  if (a.width != b.width || a.height != b.height) return "size differs";
  if (!got.stats.same_counts(want.stats)) return "counts differ: " + got.stats.counts() + " vs fresh " + want.stats.counts();
  if (got.stats.model != want.stats.model) return "model differs";
  if (got.objects.size() != want.objects.size()) return "object ranges differ";
  auto differ = [&](const char* what, const auto& x, const auto& y) -> std::string {
    if (x.size() != y.size()) return std::string(what) + " buffer size differs";
    for (std::size_t i = 0; i < x.size(); ++i)
      if (std::memcmp(&x[i], &y[i], sizeof x[i]) != 0) {
        const std::size_t n = test::differing(x, y);
        return std::string(what) + ": " + std::to_string(n) + " pixels differ, first at (" +
               std::to_string(i % std::size_t(a.width)) + "," + std::to_string(i / std::size_t(a.width)) + ")";
      }
    return "";
  };
  std::string d = differ("colour", a.colour, b.colour);
  if (d.empty() && outputs.depth) d = differ("depth", a.depth, b.depth);
  if (d.empty() && outputs.ids) d = differ("ids", a.id, b.id);
  if (d.empty() && outputs.texels) d = differ("texels", a.texel, b.texel);
  if (d.empty()) {
    std::string la, lb;
    for (const LeftOut& l : want.stats.left_out) la += l.item + ";";
    for (const LeftOut& l : got.stats.left_out) lb += l.item + ";";
    if (la != lb) d = "left-out items differ: " + lb + " vs fresh " + la;
  }
  return d;
}

// The validation layer is off while the sequence runs (and put back after): it wraps every
// handle in a unique id, so a buffer recreated with its old handle, the very reuse that kept
// vk-raster's stale descriptor set, never happens under it (measured: with the old vk-raster code
// this test fails without the layer and passes with it). The other suites run with the layer.
struct ValidationOff {
  std::string saved;
  bool had = false;
  ValidationOff() {
    if (const char* v = std::getenv("RASTER_VALIDATION")) saved = v, had = true;
    setenv("RASTER_VALIDATION", "0", 1);
  }
  ~ValidationOff() {
    if (had) setenv("RASTER_VALIDATION", saved.c_str(), 1);
    else unsetenv("RASTER_VALIDATION");
  }
};

void run_sequence(const std::string& backend) {
  const ValidationOff no_handle_wrapping;
  const unsigned seed = unsigned(env_int("RASTER_SEQUENCE_SEED", 27));
  const int frames = env_int("RASTER_SEQUENCE_FRAMES", SEQUENCE_FRAMES);
  const bool verbose = env_int("RASTER_SEQUENCE_VERBOSE", 0) != 0;
  std::mt19937 rng(seed);
  const ScenePool pool;
  LoadedScenes scenes(pool);
  std::vector<FrameSpec> distinct;
  for (int i = 0; i < SINGLE_FRAMES; ++i) distinct.push_back(random_frame(rng, pool, backend));
  for (int r = 0; r < MODE_RUNS; ++r) {
    const FrameSpec base = random_frame(rng, pool, backend);
    for (int m = 0; m < MODE_COUNT; ++m) distinct.push_back(base), distinct.back().mode = Mode(m);
  }
  // First every single frame once, smallest first, so that every buffer grows through the sizes
  // (a buffer larger than the frame holds what an earlier frame, or nothing, left there); then
  // half the time one of the single frames, half the time a whole run of modes.
  std::vector<std::size_t> sequence(SINGLE_FRAMES);
  for (std::size_t i = 0; i < sequence.size(); ++i) sequence[i] = i;
  std::stable_sort(sequence.begin(), sequence.end(), [&](std::size_t a, std::size_t b) {
    return distinct[a].width * distinct[a].height < distinct[b].width * distinct[b].height;
  });
  while (int(sequence.size()) < frames) {
    if (std::uniform_int_distribution<int>(0, 1)(rng) == 0) {
      sequence.push_back(std::uniform_int_distribution<std::size_t>(0, SINGLE_FRAMES - 1)(rng));
      continue;
    }
    const std::size_t run = std::uniform_int_distribution<std::size_t>(0, MODE_RUNS - 1)(rng);
    for (int m = 0; m < MODE_COUNT; ++m) sequence.push_back(SINGLE_FRAMES + run * MODE_COUNT + std::size_t(m));
  }
  // Each distinct frame from its own new Backends, all before the long-lived one exists.
  std::vector<RenderResult> fresh;
  for (const FrameSpec& f : distinct) fresh.push_back(Backends().render(f.backend, scenes.get(f), f.mode, f.angle, f.outputs));

  Backends long_lived;
  RenderResult out;  // reused, as the window and --repeat reuse theirs
  std::string history;
  int failures = 0;
  for (std::size_t n = 0; n < sequence.size() && failures < 3; ++n) {
    const std::size_t k = sequence[n];
    const FrameSpec& f = distinct[k];
    const LoadedScene scene = scenes.get(f);
    long_lived.render(f.backend, scene, f.mode, f.angle, out, f.outputs);
    history += "  frame " + std::to_string(n) + ": " + f.describe(pool) + "\n";
    if (verbose) std::printf("frame %zu: %s\n", n, f.describe(pool).c_str());
    const std::string d = first_difference(fresh[k], out, f.outputs);
    if (!d.empty()) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << ", frame " << n << " (" << f.describe(pool) << ") differs from a fresh renderer's: "
                    << d << "\nthe sequence so far:\n" << history;
    }
  }
  ::testing::Test::RecordProperty("seed", int(seed));
  ::testing::Test::RecordProperty("frames", int(sequence.size()));
}

TEST(FrameSequence, CpuEveryFrameEqualsAFreshRenderers) { run_sequence("cpu"); }
TEST(FrameSequence, GpuEveryFrameEqualsAFreshRenderers) { run_sequence("gpu"); }
TEST(FrameSequence, VkRasterEveryFrameEqualsAFreshRenderers) { run_sequence("vk-raster"); }

}  // namespace
}  // namespace ro
