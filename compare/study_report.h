// `raster study`'s results: per scene, case (mode x angle), numeric variant and backend, the error
// against the exact variant (compare's classes), the cracks between neighbours, and the run time;
// written as study.json (docs/study.schema.json) and an index.html of SVG plots.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "diff.h"
#include "watertight_counts.h"

namespace ro {

// 2: vk-raster (the driver) beside the variants, each run's code path, "not run" for a frame
// beyond a variant's guard band. 3: an external rasterizer (exec:COMMAND) beside them too.
inline constexpr int STUDY_SCHEMA_VERSION = 3;

struct StudyRun {  // one backend's run of one variant on one case
  std::string backend;
  bool ran = false;
  std::string skipped;  // why it did not run (ran == false)
  std::string path;     // the code path it took (ran == true): the times compare paths too
  double ms_median = 0.0, ms_min = 0.0;
  int frames = 0;
  std::array<std::size_t, DIFF_CLASS_COUNT> classes{};  // pixels per class against exact; [same] unused
  std::string heatmap_png, mask_png;                    // the scene's worst case of this variant and backend
  std::string png;                                      // --keep-images: this frame (and STEM.ids.pfm)
  // Pixels whose coverage, winner or texel differ from exact: the plotted error. (Shading-only
  // differences are counted in `classes` but not here: they come from float32 against float64
  // attribute arithmetic, which every variant but exact shares.)
  std::size_t wrong() const {
    return classes[int(DiffClass::coverage)] + classes[int(DiffClass::visibility)] + classes[int(DiffClass::texel)];
  }
  // The wrong pixels judged under the Vulkan rules with the variant's own subpixel bits
  // (docs/verdicts.md): errors + allowed = wrong(). A variant Vulkan allows (fixed4) has none.
  std::size_t wrong_errors = 0, wrong_allowed = 0;
};

struct StudyVariant {
  std::string numeric;
  std::optional<WatertightCounts> watertight;  // absent in wireframe (no edge functions)
  std::vector<StudyRun> runs;                   // one per backend, in --backends order
};

struct StudyCase {
  std::string mode;
  float angle_deg = 0.0f;
  double clear_ms = 0.0;  // median time to clear the framebuffer: the floor of every frame
  std::string exact_png;  // --keep-images: the exact variant's frame (and STEM.ids.pfm)
  std::vector<StudyVariant> variants;
  std::optional<StudyRun> driver;  // vk-raster, when the study was asked for it
  std::optional<StudyRun> external;  // an exec: backend (docs/external.md), when asked for
};

struct StudyScene {
  std::string name, comment;
  int width = 0, height = 0;
  std::string driver;  // vk-raster's device and subpixel bits, for its point's label
  std::vector<StudyCase> cases;
};

// One point of a scene's plot: a variant on a backend, summed over the scene's cases. The
// driver's point has numeric "driver", backend "vk-raster" and no crack counts (they count a
// variant's arithmetic along shared edges; the driver's is not known to the study); an
// external rasterizer's has numeric "external" and its exec: backend, likewise.
struct StudyPoint {
  std::string numeric, backend;
  double ms = 0.0;  // sum of the cases' median frame ms
  std::size_t wrong = 0, holes = 0, double_hits = 0;
  std::size_t errors = 0, allowed = 0;  // the wrong pixels under the Vulkan rules
  bool cracks_counted = true;
  bool pareto = false;  // no other point is at most as slow and at most as wrong, and better in one
};

struct StudyReport {
  std::string scene_set;
  int frames = 0;
  std::vector<std::string> numeric, backends;
  std::string device;  // the gpu backend's device, "" when it did not run
  std::string driver;  // vk-raster's description (device, subPixelPrecisionBits), "" when it did not run
  std::vector<StudyScene> scenes;
};

// The scene's points (the variants that ran), with the Pareto front marked.
std::vector<StudyPoint> study_points(const StudyScene& scene);

std::string study_json(const StudyReport& report);
std::string study_html(const StudyReport& report);
// One scene's scatter plot as a standalone SVG (docs/images/ keeps some).
std::string study_svg(const StudyScene& scene);

}  // namespace ro
