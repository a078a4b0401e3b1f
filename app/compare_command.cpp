// `raster compare`: renders a scene set on two backends (or reads two existing renders) and
// explains every differing pixel. Exit status 0 within thresholds, 1 over, 2 for errors.
#include "compare_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <tuple>

#include "backends.h"
#include "exec_backend.h"
#include "compare_merge.h"
#include "count_check.h"
#include "numeric_variant.h"
#include "errors.h"
#include "frame_data.h"
#include "image_io.h"
#include "images.h"
#include "pixel_probe.h"
#include "report_html.h"
#include "report_json.h"
#include "report_junit.h"
#include "scene_choice.h"
#include "scene_set.h"
#include "verdict_input.h"
#include "verdicts.h"

namespace ro {
namespace {

namespace fs = std::filesystem;

struct CompareOptions {
  std::vector<std::string> files;  // image-pair mode: A.png B.png
  std::string depth_a, id_a, depth_b, id_b;
  std::string set;
  std::string backends = "cpu,gpu";
  std::string numeric = "fixed8";  // for the backends named without a variant
  std::string out = "compare-report";
  std::vector<std::string> thresholds;  // CLASS=LIMIT
  bool strict = false;
  bool full = false;  // every backend runs the whole pipeline
  int threads = 0;    // cpu: render threads, 0 for every core
  int device = -1;
  std::string junit;                // JUnit XML file, "" for none
  std::string shard;                // K/N, "" for the whole set
  std::vector<std::string> merge;   // report folders to join instead of running
  double exec_timeout = 60.0;       // seconds a case may take an exec: backend
  std::string rules;                // --rules: "contract", "vulkan", "" for the backends' default
  std::vector<std::string> skip;    // scene-set entries left out, by name
};

std::string format(const char* f, double a, double b = 0.0) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, f, a, b);
  return buffer;
}

std::string describe(const Threshold& t) {
  std::string s;
  if (t.pixels) s += format("%g pixels", *t.pixels);
  if (t.percent) s += (s.empty() ? "" : " and ") + format("%g%%", *t.percent);
  return s;
}

std::vector<std::string> threshold_failures(const PairDiff& d, const Thresholds& t) {
  std::vector<std::string> failures;
  for (int c = 1; c < DIFF_CLASS_COUNT; ++c) {
    const DiffStats& s = d.per_class[c];
    if (!t.per_class[c].allows(s))
      failures.push_back(std::string(DIFF_CLASS_NAMES[c]) + ": " + std::to_string(s.pixels) + " pixels (" +
                         format("%.4g%%", s.percent) + ") over the limit of " + describe(t.per_class[c]));
  }
  return failures;
}

// Writes the case's four images and the magnifier's data under out/cases/<folder>/ and fills in
// their relative paths. The mask and the magnifier read the verdicts' per-pixel rule and figure.
void write_case_images(const fs::path& out, const std::string& folder, const FrameData& reference,
                       const FrameData& test, CaseReport& c) {
  const fs::path dir = out / "cases" / folder;
  fs::create_directories(dir);
  const Image heat = heatmap_image(c.diff), mask = class_mask_image(c.diff, reference, c.verdicts.rule_at);
  c.reference_png = "cases/" + folder + "/reference.png";
  c.test_png = "cases/" + folder + "/test.png";
  c.heatmap_png = "cases/" + folder + "/heatmap.png";
  c.mask_png = "cases/" + folder + "/mask.png";
  c.probe_js = "cases/" + folder + "/probe.js";
  const std::string probe = probe_script(c.probe_js, c.diff, c.verdicts, reference, test);
  write_files_atomically({{(out / c.probe_js).string(), {probe.begin(), probe.end()}},
                          {(out / c.reference_png).string(), encode_png(reference.width, reference.height, reference.colour)},
                          {(out / c.test_png).string(), encode_png(test.width, test.height, test.colour)},
                          {(out / c.heatmap_png).string(), encode_png(heat.width, heat.height, heat.rgba)},
                          {(out / c.mask_png).string(), encode_png(mask.width, mask.height, mask.rgba)}});
}

void print_case_line(size_t index, size_t count, const CaseReport& c) {
  const auto& k = c.diff.per_class;
  std::printf("[%3zu/%zu] %-40s %s  differing %zu (coverage %zu, visibility %zu, shading %zu+%zu, texel %zu)\n",
              index + 1, count, c.name.c_str(), c.passed() ? "PASS" : "FAIL", c.diff.differing(),
              k[int(DiffClass::coverage)].pixels, k[int(DiffClass::visibility)].pixels,
              k[int(DiffClass::shading_1lsb)].pixels, k[int(DiffClass::shading_more)].pixels,
              k[int(DiffClass::texel)].pixels);
  std::printf("          %s\n", c.verdicts.summary(c.diff.differing()).c_str());
  for (const std::string& f : c.failures) std::printf("          %s\n", f.c_str());
  std::fflush(stdout);
}

Thresholds thresholds_for(const CompareOptions& o, const Thresholds& from_set) {
  Thresholds t = o.strict ? strict_thresholds() : from_set;
  for (const std::string& spec : o.thresholds) {
    const size_t eq = spec.find('=');
    if (eq == std::string::npos) input_error("--threshold", "expected CLASS=LIMIT such as coverage=0 or shading_1lsb=0.5%, got '" + spec + "'");
    t.per_class[int(parse_class("--threshold", spec.substr(0, eq)))] = parse_threshold("--threshold", spec.substr(eq + 1));
  }
  return t;
}

BackendFigures figures_of(const std::string& backend, const RenderStats& s) {
  return {backend, s.triangles, s.culled(), s.ms};
}

// Finishes a case: thresholds, images, console line; drops the per-pixel data.
void finish_case(const fs::path& out, const std::string& folder, const FrameData& a, const FrameData& b,
                 const Thresholds& t, CaseReport& c, RunReport& run, size_t count,
                 const std::vector<std::string>& other_failures = {}) {
  c.failures = threshold_failures(c.diff, t);
  if (c.verdicts.errors)
    c.failures.insert(c.failures.begin(), "errors under the " + std::string(RULE_SET_NAMES[int(c.verdicts.rules)]) + " rules: " +
                                              std::to_string(c.verdicts.errors) + " of " + std::to_string(c.diff.differing()) +
                                              " differing pixels");
  c.failures.insert(c.failures.end(), other_failures.begin(), other_failures.end());
  write_case_images(out, folder, a, b, c);
  c.verdicts.rule_at.clear(), c.verdicts.rule_at.shrink_to_fit();
  c.verdicts.figure_at.clear(), c.verdicts.figure_at.shrink_to_fit();
  c.diff.classes.clear(), c.diff.classes.shrink_to_fit();
  c.diff.magnitude.clear(), c.diff.magnitude.shrink_to_fit();
  print_case_line(run.cases.size(), count, c);
  run.cases.push_back(std::move(c));
}

// A case an exec: command failed: the failure lines, the reference image where there is one.
void finish_failed_case(const fs::path& out, const std::string& folder, const FrameData* reference,
                        const std::vector<std::string>& reasons, CaseReport& c, RunReport& run, size_t count) {
  for (const std::string& r : reasons)
    if (!r.empty()) c.failures.push_back("render failed: " + r);
  if (reference) {
    fs::create_directories(out / "cases" / folder);
    c.reference_png = "cases/" + folder + "/reference.png";
    write_files_atomically({{(out / c.reference_png).string(), encode_png(reference->width, reference->height, reference->colour)}});
  }
  std::printf("[%3zu/%zu] %-40s FAIL  not compared\n", run.cases.size() + 1, count, c.name.c_str());
  for (const std::string& f : c.failures) std::printf("          %s\n", f.c_str());
  std::fflush(stdout);
  run.cases.push_back(std::move(c));
}

void compare_pair(const CompareOptions& o, const fs::path& out, RunReport& run) {
  const FrameData a = frame_from_files(o.files[0], o.depth_a, o.id_a);
  const FrameData b = frame_from_files(o.files[1], o.depth_b, o.id_b);
  if (a.width != b.width || a.height != b.height)
    input_error(o.files[1], "size " + std::to_string(b.width) + "x" + std::to_string(b.height) + " differs from " +
                                o.files[0] + " (" + std::to_string(a.width) + "x" + std::to_string(a.height) + ")");
  run.reference_backend = o.files[0], run.test_backend = o.files[1];
  CaseReport c;
  c.name = c.scene = "pair";
  c.diff = compare_frames(a, b);
  c.verdicts = unjudged_case("image pairs carry no geometry to judge by");
  c.backends = {BackendFigures{o.files[0], 0, 0, 0.0, false}, BackendFigures{o.files[1], 0, 0, 0.0, false}};
  finish_case(out, "pair", a, b, run.thresholds, c, run, 1);
}

// "K/N" with 1 <= K <= N.
Shard parse_shard(const std::string& text) {
  Shard s;
  char slash = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &s.index, &slash, &s.count, &rest) != 3 || slash != '/' || s.count < 1 ||
      s.index < 1 || s.index > s.count)
    input_error("--shard", "expected K/N with 1 <= K <= N, such as 2/4, got '" + text + "'");
  return s;
}

// REFERENCE,TEST split at the comma outside quotes (an exec: command may quote one).
std::pair<std::string, std::string> split_backends(const std::string& list) {
  const std::vector<std::string> items = split_backend_list(list);
  if (items.size() != 2) input_error("--backends", "expected REFERENCE,TEST such as cpu,gpu or cpu,exec:COMMAND");
  return {items[0], items[1]};
}

// One side of a case: a frame rendered in this process, or one an exec: command wrote.
struct Side {
  std::optional<FrameData> frame;
  BackendFigures figures;
  std::optional<RenderStats> stats;  // this process's backends only
  std::string failure;                // an exec: command's, "" when it gave a frame
  std::optional<int> subpixel_bits, subtexel_bits;  // an exec: command's declared precision
};

Side render_side(Backends& backends, const std::optional<ExecBackend>& exec, const std::string& spec,
                 const LoadedScene& scene, Mode mode, float angle, const CompareOptions& o, const std::string& name,
                 const fs::path& dir) {
  Side side;
  if (!exec) {
    const RenderResult r = backends.render(spec, scene, mode, angle);
    side.frame = frame_from_render(r), side.figures = figures_of(spec, r.stats), side.stats = r.stats;
    return side;
  }
  ExecOutcome e = exec->run(scene, mode, angle, o.numeric, name, dir);
  side.frame = std::move(e.frame), side.failure = std::move(e.failure);
  side.subpixel_bits = e.subpixel_bits, side.subtexel_bits = e.subtexel_bits;
  side.figures = BackendFigures{spec, 0, 0, e.ms, false};
  return side;
}

// The rules' default for a pair of backends: the contract where both sides implement it in the
// same numeric variant (cpu, gpu, their -full forms), the Vulkan rules for anything else.
std::string default_rules(const std::string& reference, const std::string& test, const std::string& numeric) {
  auto contract_side = [&](const std::string& spec, std::string& variant) {
    const size_t colon = spec.find(':');
    std::string backend = spec.substr(0, colon);
    if (backend.ends_with("-full")) backend.resize(backend.size() - 5);
    variant = colon == std::string::npos ? numeric : spec.substr(colon + 1);
    return backend == "cpu" || backend == "gpu";
  };
  std::string va, vb;
  return contract_side(reference, va) && contract_side(test, vb) && va == vb ? "contract" : "vulkan";
}

// The case's verdicts: every differing pixel judged from the frame after the vertex stage.
CaseVerdicts judge(const PairDiff& diff, const FrameData& a, const FrameData& b, const LoadedScene& scene, Mode mode, float angle,
                   RuleSet rules, RuleParameters parameters, const Side& test) {
  if (test.subpixel_bits) parameters.subpixel_bits = *test.subpixel_bits;
  if (test.subtexel_bits) parameters.subtexel_bits = *test.subtexel_bits;
  const FrameGeometry geometry = diff.differing() && rules == RuleSet::vulkan ? build_frame_geometry(scene, mode, angle) : FrameGeometry{};
  return judge_case(diff, a, b, geometry, rules, parameters);
}

void compare_set(const CompareOptions& o, const SceneSet& set, const fs::path& out, RunReport& run) {
  Backends backends(o.device, o.numeric, o.full, o.threads);
  std::tie(run.reference_backend, run.test_backend) = split_backends(o.backends);
  std::optional<ExecBackend> exec_reference, exec_test;
  if (is_exec_backend(run.reference_backend)) exec_reference.emplace(run.reference_backend, o.exec_timeout);
  if (is_exec_backend(run.test_backend)) exec_test.emplace(run.test_backend, o.exec_timeout);
  // Cases in the set's order (scene, mode, angle); a shard takes every N-th from the K-th.
  size_t total = 0, count = 0;
  for (const SceneSetEntry& e : set.scenes)
    for (size_t k = 0; k < e.modes.size() * e.angles.size(); ++k) count += run.shard.covers(total++);
  const bool judged = !run.rules.empty();  // --rules none: the thresholds alone
  const RuleSet rules = judged ? parse_rule_set("--rules", run.rules) : RuleSet::contract;
  const RuleParameters parameters = exec_test ? RuleParameters{} : backends.rule_parameters(run.test_backend);
  SceneCache scenes;
  size_t index = 0;
  for (const SceneSetEntry& e : set.scenes) {
    const SceneChoice choice{e.scene, e.mesh, e.texture, e.size, {}, {}};
    for (Mode mode : e.modes) {
      const bool any = [&] {
        for (size_t k = 0; k < e.angles.size(); ++k)
          if (run.shard.covers(index + k)) return true;
        return false;
      }();
      if (!any) {
        index += e.angles.size();
        continue;  // this shard has no case of this scene and mode: do not load it
      }
      const LoadedScene& frame_scene = scenes.get(mode, choice);
      for (float angle : e.angles) {
        if (!run.shard.covers(index++)) continue;
        CaseReport c;
        c.index = index - 1;
        c.scene = e.name, c.mode = std::string(mode_name(mode)), c.angle_deg = angle;
        c.name = e.name + "/" + c.mode + "/" + format("%g", angle);
        const std::string folder = e.name + "/" + c.mode + "_" + format("%g", angle);
        const fs::path exec_dir = out / "cases" / folder;
        const Side a = render_side(backends, exec_reference, run.reference_backend, frame_scene, mode, angle, o, c.name,
                                   exec_dir / "exec-reference");
        const Side b = render_side(backends, exec_test, run.test_backend, frame_scene, mode, angle, o, c.name,
                                   exec_dir / "exec-test");
        c.backends = {a.figures, b.figures};
        if (!a.frame || !b.frame) {  // an exec: command failed this case: the run goes on
          finish_failed_case(out, folder, a.frame ? &*a.frame : nullptr, {a.failure, b.failure}, c, run, count);
          continue;
        }
        c.diff = compare_frames(*a.frame, *b.frame);
        c.verdicts = judged ? judge(c.diff, *a.frame, *b.frame, frame_scene, mode, angle, rules, parameters, b)
                            : unjudged_case("--rules none");
        // Under the contract the counts must agree too, as coverage does (count_check.h).
        const Thresholds& counted = judged && rules == RuleSet::contract ? strict_thresholds() : run.thresholds;
        finish_case(out, folder, *a.frame, *b.frame, run.thresholds, c, run, count,
                    a.stats && b.stats ? count_failures(*a.stats, *b.stats, counted) : std::vector<std::string>{});
      }
    }
  }
  if (const std::string vk = backends.vk_raster_description(); !vk.empty()) std::printf("vk-raster: %s\n", vk.c_str());
}

// report.json, index.html and the JUnit file (if asked for), written together once the run is done.
int write_reports(const CompareOptions& o, const fs::path& out, const RunReport& run) {
  const std::string json = report_json(run), html = index_html(run);
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> files = {
      {(out / "report.json").string(), {json.begin(), json.end()}}, {(out / "index.html").string(), {html.begin(), html.end()}}};
  if (!o.junit.empty()) {
    const std::string xml = report_junit(run);
    files.push_back({o.junit, {xml.begin(), xml.end()}});
  }
  write_files_atomically(files);
  const size_t failed = run.failed();
  std::printf("%zu cases, %zu over the thresholds (%s against %s); report: %s\n", run.cases.size(), failed,
              run.test_backend.c_str(), run.reference_backend.c_str(),
              fs::absolute(out / "index.html").lexically_normal().c_str());
  return failed ? 1 : 0;
}

// Starts an output folder: a report left from an earlier run must not pass for this one's
// while it is incomplete.
void clear_reports(const CompareOptions& o, const fs::path& out) {
  fs::create_directories(out);
  fs::remove(out / "report.json"), fs::remove(out / "index.html");
  if (!o.junit.empty()) {
    if (fs::path(o.junit).has_parent_path()) fs::create_directories(fs::path(o.junit).parent_path());
    fs::remove(o.junit);
  }
}

int run_merge(const CompareOptions& o) {
  if (!o.files.empty() || !o.set.empty() || !o.shard.empty())
    input_error("--merge", "joins finished report folders; give no images, --set or --shard with it");
  const fs::path out = o.out;
  clear_reports(o, out);
  const RunReport run = merge_report_folders(o.merge, out);
  for (size_t i = 0; i < run.cases.size(); ++i) print_case_line(i, run.cases.size(), run.cases[i]);
  return write_reports(o, out, run);
}

int run_compare(const CompareOptions& o) {
  if (!o.merge.empty()) return run_merge(o);
  if (!o.files.empty() && o.files.size() != 2)
    input_error("raster compare", "give two images to compare (A.png B.png), or none to render a scene set");
  const bool pair = o.files.size() == 2;
  SceneSet set = pair ? SceneSet{} : load_scene_set(o.set.empty() ? asset_dir() + "/scenes/sets/default.json" : o.set);
  for (const std::string& name : o.skip) {
    const auto at = std::find_if(set.scenes.begin(), set.scenes.end(), [&](const SceneSetEntry& e) { return e.name == name; });
    if (at == set.scenes.end()) input_error("--skip", "the scene set has no entry named '" + name + "'");
    set.scenes.erase(at);
  }
  RunReport run;
  run.scene_set = set.path;
  if (!o.shard.empty()) {
    if (pair) input_error("--shard", "shards a scene set; not with two images");
    run.shard = parse_shard(o.shard);
  }
  if (!pair) {
    const auto [reference, test] = split_backends(o.backends);
    run.rules = o.rules.empty()   ? default_rules(reference, test, o.numeric)
                : o.rules == "none" ? ""
                                    : RULE_SET_NAMES[int(parse_rule_set("--rules", o.rules))];
  } else if (!o.rules.empty() && o.rules != "none") {
    input_error("--rules", "image pairs carry no geometry to judge by: no verdicts (give --set and --backends)");
  }
  // With verdicts, only the limits the user gives apply on top of them (the set's, --threshold,
  // --strict); image pairs keep the default thresholds.
  run.thresholds = thresholds_for(o, pair ? default_thresholds() : run.rules.empty() ? set.thresholds : set.limits);
  const fs::path out = o.out;
  clear_reports(o, out);
  if (pair) compare_pair(o, out, run);
  else compare_set(o, set, out, run);
  return write_reports(o, out, run);
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* c = app.add_subcommand("compare", "Render a scene set on two backends, or compare two renders, and "
                                              "explain every differing pixel");
  c->add_option("images", o->files, "two renders to compare (A.png B.png) instead of rendering a scene set");
  c->add_option("--depth-a", o->depth_a, "depth PFM of image A");
  c->add_option("--id-a", o->id_a, "id PFM of image A");
  c->add_option("--depth-b", o->depth_b, "depth PFM of image B");
  c->add_option("--id-b", o->id_b, "id PFM of image B");
  c->add_option("--set", o->set, "scene-set file (JSON); default: assets/scenes/sets/default.json");
  c->add_option("--backends", o->backends, "REFERENCE,TEST of cpu, gpu, vk-raster, exec:COMMAND (an external rasterizer, "
                                           "docs/external.md); a backend may name a numeric variant, "
                                           "cpu:exact,cpu:float32 (docs/study.md); cpu-full and gpu-full run the whole pipeline "
                                           "(docs/numerics.md, \"Leaving out\")")->capture_default_str();
  c->add_option("--numeric", o->numeric, "numeric variant of the backends named without one: " + numeric_names())
      ->capture_default_str();
  c->add_option("--out", o->out, "report folder")->capture_default_str();
  c->add_option("--threshold", o->thresholds, "CLASS=LIMIT, LIMIT in pixels (12) or percent (0.5%); repeatable");
  c->add_option("--device", o->device, "gpu: Vulkan device index from `raster devices`");
  c->add_option("--threads", o->threads, "cpu: render threads (default 0: every core; the images are the same for any count)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  c->add_flag("--strict", o->strict, "fail on any differing pixel");
  c->add_flag("--full", o->full, "every backend runs the whole pipeline, leaving nothing out");
  c->add_option("--junit", o->junit, "also write JUnit XML here (one test case per scene/mode/angle)");
  c->add_option("--exec-timeout", o->exec_timeout, "seconds an exec: backend may take a case before it is killed "
                                                   "and the case fails (docs/external.md)")->capture_default_str();
  c->add_option("--rules", o->rules, "judge every differing pixel under these rules: contract (any difference is an "
                                     "error; the default for cpu and gpu in one variant) or vulkan (what a conformant "
                                     "implementation may do; the default otherwise), or none (no verdicts: the classes' thresholds "
                                     "alone, as before verdicts); docs/verdicts.md");
  c->add_option("--skip", o->skip, "leave out the scene-set entry of this name (repeatable), e.g. a frame beyond a "
                                   "device's limits");
  c->add_option("--shard", o->shard, "K/N: run every N-th case of the set from the K-th (K from 1 to N)");
  c->add_option("--merge", o->merge, "join these report folders (the shards of a run) into --out instead of running")
      ->expected(1, -1);
  c->callback([o, &exit_status] { exit_status = run_compare(*o); });
}

}  // namespace ro
