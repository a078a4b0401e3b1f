// The pictures of a comparison: a heatmap of the colour difference with a legend of its scale,
// and a mask with one colour per class of disagreement.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "diff.h"

namespace ro {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint32_t> rgba;  // RGBA8, R in the low byte, rows bottom first (as Framebuffer)
};

// Mask colours, index by DiffClass (RGB8); `same` pixels show the reference darkened instead.
inline constexpr std::array<std::array<std::uint8_t, 3>, DIFF_CLASS_COUNT> CLASS_COLOURS = {{
    {0, 0, 0},        // same (unused)
    {255, 48, 48},    // coverage: red
    {255, 220, 0},    // visibility: yellow
    {64, 128, 255},   // shading_1lsb: blue
    {230, 64, 230},   // shading_more: magenta
    {48, 220, 96},    // texel: green
}};

// Magnitude (largest channel difference) through magma on a log scale, so the largest difference
// in the frame (at least 1) is the top of the map and 1 LSB stays visible beside large ones; a
// legend strip below shows the scale with labels.
Image heatmap_image(const PairDiff& diff);

// Each differing pixel in its class colour over the reference at a quarter of its brightness:
// bright where its verdict is an error, dimmed (MASK_ALLOWED_FIFTHS of the colour over the
// darkened reference) where a rule allows it. `rule_at` is CaseVerdicts::rule_at (per pixel 0
// same, else RuleId + 1), or empty where there are no verdicts: every differing pixel bright.
Image class_mask_image(const PairDiff& diff, const FrameData& reference, std::span<const std::uint8_t> rule_at);

// An allowed pixel's mask colour per channel: (MASK_ALLOWED_FIFTHS * class + (5 - it) * darkened
// reference) / 5, rounded; 2 is 40 % of the class colour.
inline constexpr int MASK_ALLOWED_FIFTHS = 2;

}  // namespace ro
