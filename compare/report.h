// A compare run: its cases (scene x mode x angle), their figures and files, and the thresholds.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "diff.h"
#include "verdicts.h"

namespace ro {

// What one backend said about a case besides its image.
struct BackendFigures {
  std::string backend;
  std::size_t triangles = 0, culled = 0;
  double ms = 0.0;
  bool rendered = true;  // false in image-pair mode: the files carry no counts or times
};

// A limit on one class: at most `pixels`, or at most `percent` of the frame's pixels.
struct Threshold {
  std::optional<double> pixels;
  std::optional<double> percent;
  bool allows(const DiffStats& s) const {
    return (!pixels || double(s.pixels) <= *pixels) && (!percent || s.percent <= *percent);
  }
};

struct Thresholds {
  std::array<Threshold, DIFF_CLASS_COUNT> per_class;  // index by DiffClass; [same] unused
};

struct CaseReport {
  std::size_t index = 0;  // position in the whole scene set's case order (shards keep it)
  std::string name;   // e.g. "cube/faceted/30"
  std::string scene;  // scene-set entry name
  std::string mode;
  float angle_deg = 0.0f;
  PairDiff diff;      // per-pixel vectors may be dropped after the images are written
  std::array<BackendFigures, 2> backends;  // reference, test
  CaseVerdicts verdicts;                   // every differing pixel judged (or why not)
  std::vector<std::string> failures;       // verdict errors, and one line per class over its limit
  bool passed() const { return failures.empty(); }
  // Files, relative to the report folder.
  std::string reference_png, test_png, heatmap_png, mask_png;
  std::string probe_js;  // the magnifier's pixel data (pixel_probe.h); "" when absent
};

// Which part of a scene set's cases a run covers: every `count`-th case from the `index`-th
// (1-based); 1/1 is the whole set.
struct Shard {
  int index = 1, count = 1;
  bool covers(std::size_t case_index) const { return int(case_index % std::size_t(count)) == index - 1; }
};

struct RunReport {
  std::string reference_backend, test_backend;
  std::string scene_set;  // file, or "" for the built-in default set
  Shard shard;
  Thresholds thresholds;  // with verdicts: only the limits the user gave (an empty one allows all)
  std::string rules;      // "contract", "vulkan", or "" (image pairs: no verdicts)
  std::vector<CaseReport> cases;

  size_t failed() const {
    size_t n = 0;
    for (const CaseReport& c : cases) n += !c.passed();
    return n;
  }
};

}  // namespace ro
