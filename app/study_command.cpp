// `raster study`: error against run time for each numeric variant (docs/study.md). Every case of a
// scene set is rendered by the exact variant (the ground truth) and by each variant on each
// backend, in interleaved rounds so all of them see the same machine; the errors are compare's
// classes against exact, the cracks are counted along shared edges, and the times are medians.
#include "study_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "backends.h"
#include "errors.h"
#include "exec_backend.h"
#include "frame_data.h"
#include "frame_outputs.h"
#include "image_io.h"
#include "images.h"
#include "numeric_variant.h"
#include "scene_choice.h"
#include "scene_set.h"
#include "study_report.h"
#include "watertight.h"
#include "variant_renderer.h"
#include "verdict_input.h"
#include "verdicts.h"

namespace ro {
namespace {

namespace fs = std::filesystem;

struct StudyOptions {
  std::string set;
  std::string numeric;  // comma-separated; "" = all
  std::string backends = "cpu,gpu,vk-raster";  // vk-raster: the driver's own rasterizer, one point
  int frames = 5;
  std::string out = "study";
  int device = -1;
  // cpu: render threads. Default 1: only the fixed-point variants' path (the production
  // renderer) is threaded, so timing it on every core would flatter them against the float
  // variants and exact; 0 for every core.
  int threads = 1;
  bool keep_images = false;  // every run's PNG and id PFM, so the report can be recounted
  double exec_timeout = 60.0;  // seconds an exec: backend may take a case
};

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  for (size_t start = 0; start <= list.size();) {
    const size_t comma = std::min(list.find(',', start), list.size());
    if (comma > start) out.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The wrong pixels (coverage, visibility, texel against exact) judged under the Vulkan rules
// with the run's own precision (docs/verdicts.md): errors + allowed = wrong.
void split_wrong(StudyRun& run, const PairDiff& d, const FrameData& reference, const FrameData& test,
                 const FrameGeometry& geometry, const RuleParameters& p) {
  if (!run.wrong()) return;
  const unsigned wrong = 1u << unsigned(DiffClass::coverage) | 1u << unsigned(DiffClass::visibility) | 1u << unsigned(DiffClass::texel);
  const CaseVerdicts v = judge_case(d, reference, test, geometry, RuleSet::vulkan, p, wrong);
  run.wrong_errors = v.errors, run.wrong_allowed = v.allowed;
}

// Where a run sits in its case: a variant's run on one backend, or the driver's (variant -1).
// An index, not a pointer: the driver's run lives in the case itself, which moves.
struct RunAt {
  int variant = -1;
  std::size_t backend = 0;
  StudyRun& in(StudyCase& c) const { return variant < 0 ? c.driver.value() : c.variants.at(std::size_t(variant)).runs.at(backend); }
};

// One (variant, backend) of a case while it runs: its last frame and its frame times. The
// driver's job (backend vk-raster) has the contract's variant, which Backends asks of it.
struct Job {
  NumericVariant variant;
  std::string backend;
  RunAt at;
  RenderResult result;
  std::vector<double> ms;
  std::string label() const { return backend == "vk-raster" ? backend : variant.name + "_" + backend; }
};

// The code path a run took, from what its renderer reports: the study's times compare paths as
// well as arithmetic wherever these differ (docs/study.md, "What the times compare").
std::string path_of(const Job& j) {
  if (j.backend == "vk-raster") return "the driver's graphics pipeline";
  const std::string plan = j.result.stats.left_out.empty() ? "whole pipeline" : "frame plan (leaves work out)";
  if (j.backend == "cpu")
    return (j.variant.kind == NumericKind::fixed ? "production renderer, " : "generic variant renderer (one thread), ") + plan;
  return plan;
}

class Study {
 public:
  Study(const StudyOptions& o, const SceneSet& set) : o_(o), set_(set), backends_(o.device, "fixed8", false, o.threads) {
    for (const std::string& name : o.numeric.empty() ? std::vector<std::string>{} : split(o.numeric)) {
      const auto v = parse_numeric(name);
      if (!v) input_error("--numeric", "unknown numeric variant '" + name + "' (" + numeric_names() + ")");
      variants_.push_back(*v);
    }
    if (variants_.empty()) variants_ = numeric_variants();
    for (const std::string& b : split_backend_list(o.backends)) {
      if (is_exec_backend(b)) {  // an external rasterizer: one run a case, beside the variants
        if (exec_) input_error("--backends", "one exec: backend at a time");
        exec_.emplace(b, o.exec_timeout);
        continue;
      }
      if (b != "cpu" && b != "gpu" && b != "vk-raster")
        input_error("--backends", "unknown backend '" + b + "' (cpu, gpu, vk-raster, exec:COMMAND)");
      if (b == "vk-raster") driver_ = true;
      else if (std::find(backend_names_.begin(), backend_names_.end(), b) == backend_names_.end()) backend_names_.push_back(b);
    }
    if (backend_names_.empty()) input_error("--backends", "expected a list with cpu or gpu, such as cpu,gpu,vk-raster");
    if (o.frames < 1 || o.frames > 1000) input_error("--frames", "expected 1 to 1000 frames");
  }

  StudyReport run() {
    StudyReport report;
    report.scene_set = set_.path;
    report.frames = o_.frames;
    for (const NumericVariant& v : variants_) report.numeric.push_back(v.name);
    report.backends = backend_names_;
    if (driver_) report.backends.push_back("vk-raster");
    if (exec_) report.backends.push_back(exec_->spec());
    size_t total = 0, done = 0;
    for (const SceneSetEntry& e : set_.scenes) total += e.modes.size() * e.angles.size();
    SceneCache scenes;
    for (const SceneSetEntry& e : set_.scenes) {
      StudyScene scene{e.name, e.comment, 0, 0, "", {}};
      scene_name_ = e.name;
      std::map<float, std::vector<std::optional<WatertightCounts>>> cracks;  // per angle, per variant
      for (Mode mode : e.modes) {
        const LoadedScene& loaded = scenes.get(mode, SceneChoice{e.scene, e.mesh, e.texture, e.size, {}, {}});
        scene.width = loaded.scene.width, scene.height = loaded.scene.height;
        for (float angle : e.angles) {
          std::fprintf(stderr, "study [%zu/%zu] %s/%s/%g\n", ++done, total, e.name.c_str(), std::string(mode_name(mode)).c_str(), angle);
          if (mode != Mode::wireframe && !cracks.count(angle))
            for (const NumericVariant& v : variants_)
              cracks[angle].push_back(v.frame_problem(loaded.scene).empty() && cracks_counted(v, loaded.scene) ? count_cracks(loaded, angle, v)
                                                                                      : std::optional<WatertightCounts>());
          case_index_ = scene.cases.size();
          scene.cases.push_back(run_case(loaded, mode, angle, mode == Mode::wireframe ? nullptr : &cracks[angle]));
        }
      }
      mark_worst_cases(scene);
      report.scenes.push_back(std::move(scene));
    }
    report.device = backends_.gpu_device_name();
    report.driver = backends_.vk_raster_description();
    for (StudyScene& scene : report.scenes) scene.driver = backends_.vk_raster_label();
    return report;
  }

 private:
  StudyCase run_case(const LoadedScene& loaded, Mode mode, float angle,
                     const std::vector<std::optional<WatertightCounts>>* cracks) {
    current_scene_ = &loaded, current_mode_ = mode, current_angle_ = angle;
    StudyCase c;
    c.mode = std::string(mode_name(mode));
    c.angle_deg = angle;
    c.variants.resize(variants_.size());
    std::vector<Job> jobs;
    for (size_t i = 0; i < variants_.size(); ++i) {
      StudyVariant& v = c.variants[i];
      v.numeric = variants_[i].name;
      if (cracks) v.watertight = (*cracks)[i];
      v.runs.resize(backend_names_.size());
      const std::string beyond_band = variants_[i].frame_problem(loaded.scene);
      for (size_t b = 0; b < backend_names_.size(); ++b) {
        StudyRun& r = v.runs[b];
        r.backend = backend_names_[b];
        if (r.backend == "gpu" && variants_[i].kind == NumericKind::exact) {
          r.skipped = "exact is the cpu's reference";
          continue;
        }
        if (!beyond_band.empty()) {  // not run is a result: the other variants go on
          r.skipped = beyond_band;
          continue;
        }
        jobs.push_back({variants_[i], r.backend, {int(i), b}, {}, {}});
      }
    }
    if (driver_) {
      c.driver = StudyRun{};
      c.driver->backend = "vk-raster";
      jobs.push_back({*parse_numeric("fixed8"), "vk-raster", {}, {}, {}});
    }
    // Warm-up frame (the gpu compiles its pipelines at first use), then interleaved timed rounds.
    // A run the device cannot do (float64 without shaderFloat64, vk-raster without a graphics
    // queue) is not run, with the device's reason.
    std::vector<Job> runnable;
    for (Job& j : jobs)
      if (render_first(j, c)) runnable.push_back(std::move(j));
    jobs = std::move(runnable);
    for (int f = 0; f < o_.frames; ++f)
      for (Job& j : jobs) {
        const auto start = std::chrono::steady_clock::now();
        render(j);
        j.ms.push_back(ms_since(start));
      }
    Framebuffer fb(loaded.scene.width, loaded.scene.height);
    std::vector<double> clears;
    for (int f = 0; f < std::max(o_.frames, 3); ++f) {
      const auto start = std::chrono::steady_clock::now();
      fb.clear(0);
      clears.push_back(ms_since(start));
    }
    c.clear_ms = median(clears);
    // The reference: the exact job's last frame where the study runs exact on the cpu (the
    // same deterministic render), else one rendered for it.
    const Job* exact_job = nullptr;
    for (const Job& j : jobs)
      if (j.backend == "cpu" && j.variant.kind == NumericKind::exact) exact_job = &j;
    const RenderResult exact = exact_job ? exact_job->result : render_cpu_numeric(loaded, mode, angle, *parse_numeric("exact"));
    const FrameData reference = frame_from_render(exact);
    const std::string folder = "cases/" + scene_name_ + "/" + c.mode + "_" + fmt_angle(angle) + "/";
    if (o_.keep_images) c.exact_png = keep(folder + "exact", exact);
    // The frame after the vertex stage, for the verdicts, built for the first run with wrong pixels.
    std::optional<FrameGeometry> geometry;
    auto geometry_of = [&]() -> const FrameGeometry& {
      if (!geometry) geometry = build_frame_geometry(loaded, mode, angle);
      return *geometry;
    };
    if (exec_) c.external = run_external(loaded, mode, angle, reference, folder, geometry_of);
    for (Job& j : jobs) {
      StudyRun& run = j.at.in(c);
      run.ran = true;
      run.frames = o_.frames;
      run.ms_median = median(j.ms);
      run.ms_min = *std::min_element(j.ms.begin(), j.ms.end());
      run.path = path_of(j);
      const FrameData test = frame_from_render(j.result);
      PairDiff d = compare_frames(reference, test);
      for (int k = 1; k < DIFF_CLASS_COUNT; ++k) run.classes[k] = d.per_class[k].pixels;
      if (run.wrong())
        split_wrong(run, d, reference, test, geometry_of(),
                    backends_.rule_parameters(j.at.variant < 0 ? std::string("vk-raster") : "cpu:" + j.variant.name));
      if (o_.keep_images) run.png = keep(folder + j.label(), j.result);
      keep_if_worst(j, run.wrong(), d, reference, c);
    }
    return c;
  }

  // The external rasterizer's run of a case: its error against exact, the command's wall time
  // (its start and its files included: one run, not --frames), or not run with the reason.
  template <class Geometry>
  StudyRun run_external(const LoadedScene& loaded, Mode mode, float angle, const FrameData& reference,
                        const std::string& folder, Geometry&& geometry_of) {
    StudyRun run;
    run.backend = exec_->spec();
    const std::string name = scene_name_ + "/" + std::string(mode_name(mode)) + "/" + fmt_angle(angle);
    const ExecOutcome e = exec_->run(loaded, mode, angle, "fixed8", name, fs::path(o_.out) / folder / "exec");
    if (!e.frame) {
      run.skipped = e.failure;
      return run;
    }
    run.ran = true;
    run.frames = 1;
    run.ms_median = run.ms_min = e.ms;
    run.path = "an external command (its start and files included)";
    const PairDiff d = compare_frames(reference, *e.frame);
    for (int k = 1; k < DIFF_CLASS_COUNT; ++k) run.classes[k] = d.per_class[k].pixels;
    RuleParameters p;
    if (e.subpixel_bits) p.subpixel_bits = *e.subpixel_bits;
    if (e.subtexel_bits) p.subtexel_bits = *e.subtexel_bits;
    if (run.wrong()) split_wrong(run, d, reference, *e.frame, geometry_of(), p);
    if (o_.keep_images) run.png = folder + "exec/out/color.png";
    return run;
  }

  // Writes a frame's PNG and id PFM (docs/formats.md) under the report; returns the PNG's path in it.
  std::string keep(const std::string& stem, const RenderResult& r) {
    const fs::path base = fs::path(o_.out) / stem;
    fs::create_directories(base.parent_path());
    const Framebuffer& fb = r.framebuffer;
    write_files_atomically({{base.string() + ".png", encode_png(fb.width, fb.height, fb.colour)},
                            {base.string() + ".ids.pfm", id_pfm(fb, r.objects)}});
    return stem + ".png";
  }

  // The first frame of a job; false (and the run marked not run) where the device cannot run it.
  // The gpu's own contract frame failing means no usable device: that stays an error.
  bool render_first(Job& j, StudyCase& c) {
    try {
      backends_.render(j.backend + ":" + j.variant.name, *current_scene_, current_mode_, current_angle_, j.result);
      return true;
    } catch (const DeviceError& e) {
      if (j.backend == "gpu" && j.variant.is_contract())
        throw DeviceError(std::string(e.what()) + " (raster study --backends cpu runs without a device)");
      j.at.in(c).skipped = e.what();
      return false;
    }
  }

  void render(Job& j) {
    try {
      backends_.render(j.backend + ":" + j.variant.name, *current_scene_, current_mode_, current_angle_, j.result);
    } catch (const DeviceError& e) {
      throw DeviceError(std::string(e.what()) + " (raster study --backends cpu runs without a device)");
    }
  }

  // The worst case (most wrong pixels) of each variant and backend in a scene gets its heatmap.
  // Found again by index once the scene's cases are all in place.
  struct Worst {
    std::size_t wrong = 0;
    std::size_t case_index = 0;
    RunAt at;
    std::string folder;
    PairDiff diff;
    FrameData reference;
  };
  void keep_if_worst(const Job& j, std::size_t wrong, PairDiff& d, const FrameData& reference, const StudyCase& c) {
    Worst& w = worst_of_[j.label()];
    if (wrong == 0 || wrong <= w.wrong) return;
    w = {wrong, case_index_, j.at, c.mode + "_" + fmt_angle(c.angle_deg) + "/" + j.label(), std::move(d), reference};
  }
  void mark_worst_cases(StudyScene& scene) {
    for (auto& [key, w] : worst_of_) {
      if (w.wrong == 0) continue;
      StudyRun& run = w.at.in(scene.cases.at(w.case_index));
      const fs::path dir = fs::path(o_.out) / "cases" / scene.name / w.folder;
      fs::create_directories(dir);
      const std::string rel = "cases/" + scene.name + "/" + w.folder;
      // The study judges no verdicts: its masks show every differing pixel bright.
      const Image heat = heatmap_image(w.diff), mask = class_mask_image(w.diff, w.reference, {});
      write_files_atomically({{(dir / "heatmap.png").string(), encode_png(heat.width, heat.height, heat.rgba)},
                              {(dir / "mask.png").string(), encode_png(mask.width, mask.height, mask.rgba)}});
      run.heatmap_png = rel + "/heatmap.png";
      run.mask_png = rel + "/mask.png";
    }
    worst_of_.clear();
  }
  static std::string fmt_angle(float a) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", a);
    return b;
  }

  const StudyOptions& o_;
  const SceneSet& set_;
  Backends backends_;
  std::vector<NumericVariant> variants_;
  std::vector<std::string> backend_names_;
  bool driver_ = false;  // vk-raster asked for: one run a case, beside the variants
  std::optional<ExecBackend> exec_;  // an external rasterizer asked for, likewise
  std::map<std::string, Worst> worst_of_;  // by Job::label()
  std::size_t case_index_ = 0;             // of the case run_case is running, in its scene
  const LoadedScene* current_scene_ = nullptr;  // the case run_case is running
  std::string scene_name_;
  Mode current_mode_ = Mode::depth;
  float current_angle_ = 0.0f;
};

int run_study(const StudyOptions& o) {
  const SceneSet set = load_scene_set(o.set.empty() ? asset_dir() + "/scenes/sets/study.json" : o.set);
  Study study(o, set);
  fs::create_directories(o.out);
  // A study left from an earlier run must not pass for this one's while it is incomplete.
  fs::remove(fs::path(o.out) / "study.json"), fs::remove(fs::path(o.out) / "index.html");
  const StudyReport report = study.run();
  const std::string json = study_json(report), html = study_html(report);
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> files = {
      {(fs::path(o.out) / "study.json").string(), {json.begin(), json.end()}},
      {(fs::path(o.out) / "index.html").string(), {html.begin(), html.end()}}};
  for (const StudyScene& s : report.scenes) {
    const std::string svg = study_svg(s);
    files.push_back({(fs::path(o.out) / ("plot-" + s.name + ".svg")).string(), {svg.begin(), svg.end()}});
  }
  write_files_atomically(files);
  std::printf("study: %zu scenes, %zu variants x %zu backends; report: %s\n", report.scenes.size(), report.numeric.size(),
              report.backends.size(), fs::absolute(fs::path(o.out) / "index.html").lexically_normal().c_str());
  return 0;
}

}  // namespace

void add_study_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* c = app.add_subcommand("study", "Error against run time for each numeric variant, against the exact one");
  c->add_option("--set", o->set, "scene-set file (JSON); default: assets/scenes/sets/study.json");
  c->add_option("--numeric", o->numeric, "comma-separated variants (default: all: " + numeric_names() + ")");
  c->add_option("--backends", o->backends, "comma-separated: cpu, gpu (every variant but exact), exec:COMMAND (an external "
                                           "rasterizer, one point: docs/external.md), vk-raster (the driver's "
                                           "own rasterizer: one point, no variants)")->capture_default_str();
  c->add_option("--frames", o->frames, "timed frames per case and variant (median reported)")->capture_default_str();
  c->add_option("--out", o->out, "report folder (study.json, index.html, plot-SCENE.svg)")->capture_default_str();
  c->add_option("--device", o->device, "gpu: Vulkan device index from `raster devices`");
  c->add_option("--threads", o->threads, "cpu: render threads for the fixed-point variants (0: every core; "
                                         "default 1, as the float variants and exact run on one)")->check(CLI::NonNegativeNumber)->capture_default_str();
  c->add_option("--exec-timeout", o->exec_timeout, "seconds an exec: backend may take a case (docs/external.md)")
      ->capture_default_str();
  c->add_flag("--keep-images", o->keep_images, "write every run's PNG and id PFM beside the report (for recounting)");
  c->callback([o, &exit_status] { exit_status = run_study(*o); });
}

}  // namespace ro
