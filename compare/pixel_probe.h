// The magnifier's data for one case (index.html): both sides' colour, depth, winner and texel,
// and the class and verdict, of every pixel of a PROBE_SIZE x PROBE_SIZE region around the case's worst
// disagreement (or the frame's centre). Written as a small script beside the case's images,
// `rasterProbe(FILE, {x, y, w, h, data})` with data base64, since a page opened from disk may
// not read the pixels of its own PNGs (a canvas of a file:// image is tainted) and the whole
// frame's data would make the report huge.
#pragma once
#include <string>

#include "diff.h"
#include "verdicts.h"

namespace ro {

inline constexpr int PROBE_SIZE = 32;
// Bytes per pixel, little-endian: class (u8); rule (u8: 0 same or no verdicts, else RuleId + 1);
// the rule's figure (f32, NaN for none); then per side, reference first, r, g, b (u8), depth
// (f32), object, triangle, texel (i32, -1 for none). Rows from y0 up, each from x0 right.
inline constexpr int PROBE_RULE_OFFSET = 1, PROBE_FIGURE_OFFSET = 2, PROBE_SIDE_OFFSET = 6;
inline constexpr int PROBE_SIDE_BYTES = 3 + 4 + 4 + 4 + 4;
inline constexpr int PROBE_PIXEL_BYTES = PROBE_SIDE_OFFSET + 2 * PROBE_SIDE_BYTES;

// `file` is the script's own path relative to the report folder (its key in the page).
// `diff` must still hold its per-pixel classes, and `verdicts` its rule_at and figure_at where
// it was judged.
std::string probe_script(const std::string& file, const PairDiff& diff, const CaseVerdicts& verdicts,
                         const FrameData& reference, const FrameData& test);

}  // namespace ro
