// Per-pixel comparison of two renders of the same frame, and why each differing pixel differs
// (DESIGN.md, compare classes).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ro {

// One backend's output of a frame, rendered here or read from files. Rows bottom first.
struct FrameData {
  int width = 0, height = 0;
  std::vector<std::uint32_t> colour;  // RGBA8, R in the low byte
  std::vector<float> depth;           // window z, 1.0 where nothing won; empty when unknown
  std::vector<std::int64_t> winner;   // (object id << 32) | triangle index, -1 for none; empty when unknown
  std::vector<std::int64_t> texel;    // sampled texel index, -1 for none; empty when unknown
};

enum class DiffClass : std::uint8_t {
  same = 0,      // identical colour and winner
  coverage,      // covered by one backend only
  visibility,    // both covered, different winning triangle
  shading_1lsb,  // same winner, colour differs by 1 in some channel (and by no more)
  shading_more,  // same winner, colour differs by 2 or more
  texel,         // same winner, a different texel was sampled
};
inline constexpr int DIFF_CLASS_COUNT = 6;
inline constexpr std::array<const char*, DIFF_CLASS_COUNT> DIFF_CLASS_NAMES = {
    "same", "coverage", "visibility", "shading_1lsb", "shading_more", "texel"};

// Colour-difference figures over a set of pixels (a class, or the whole frame).
struct DiffStats {
  std::size_t pixels = 0;
  double percent = 0.0;                 // of all pixels in the frame
  std::array<int, 3> max_abs{0, 0, 0};  // per channel R, G, B
  std::array<std::array<int, 2>, 3> max_at{{{-1, -1}, {-1, -1}, {-1, -1}}};  // (x, y) of each max, y up
  double mean_abs = 0.0;  // mean absolute channel difference over these pixels' channels
  double rms = 0.0;       // root mean square channel difference
  double psnr_db = 0.0;   // 10 log10(255^2 / MSE); infinite (reported as null) when MSE is 0
};

// A differing pixel with what each backend had there, for the report's explanations.
struct DiffExample {
  int x = 0, y = 0;
  DiffClass cls = DiffClass::same;
  std::uint32_t colour[2]{};
  float depth[2]{1.0f, 1.0f};
  std::int64_t winner[2]{-1, -1};
  std::int64_t texel[2]{-1, -1};
};

struct PairDiff {
  int width = 0, height = 0;
  bool has_winners = false;  // without both id buffers, only colour can be compared: differing
                             // pixels are then classed as shading
  std::vector<DiffClass> classes;       // per pixel
  std::vector<std::uint8_t> magnitude;  // per pixel: the largest channel difference
  std::array<DiffStats, DIFF_CLASS_COUNT> per_class;  // index by DiffClass; [same] counts equal pixels
  DiffStats all;                                      // over every pixel of the frame
  std::vector<DiffExample> examples;                  // the first few of each class, in row order
  // Depth buffers, where both are known: pixels whose depth differs, and the largest difference.
  std::size_t depth_differing = 0;
  double depth_max_abs = 0.0;
  std::size_t differing() const { return all.pixels; }
};

inline constexpr int EXAMPLES_PER_CLASS = 5;

// Classifies every pixel of `test` against `reference`. Sizes must match (the caller checks and
// reports a mismatch as an input error).
PairDiff compare_frames(const FrameData& reference, const FrameData& test);

}  // namespace ro
