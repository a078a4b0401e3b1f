// Heatmap (magma on a log scale) and class-mask pictures, each with a legend strip below the
// frame, drawn with a tiny bitmap font so the PNGs explain themselves without the HTML page.
#include "images.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <stdexcept>
#include <string>
#include <string_view>

#include "magma.h"
#include "verdict_rules.h"

namespace ro {
namespace {

std::uint32_t pack(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return std::uint32_t(r) | std::uint32_t(g) << 8 | std::uint32_t(b) << 16 | 0xff000000u;
}
std::uint32_t pack(const std::array<std::uint8_t, 3>& rgb) { return pack(rgb[0], rgb[1], rgb[2]); }

constexpr std::uint32_t LEGEND_BACKGROUND = 0xff303030u;  // dark grey: magma's black still shows
constexpr std::uint32_t LEGEND_TEXT = 0xffe8e8e8u;

// 3x5 glyphs: five octal digits, one per row from the top; in each, 4 is the left column and 1
// the right (so 07 is a full row, 05 the two outer columns). Letters are upper case only.
struct Glyph {
  char c;
  unsigned rows;
};
constexpr Glyph FONT[] = {
    {'0', 075557}, {'1', 026227}, {'2', 071747}, {'3', 071717}, {'4', 055711}, {'5', 074717},
    {'6', 074757}, {'7', 071111}, {'8', 025252}, {'9', 075717}, {'A', 025755}, {'B', 065656},
    {'C', 034443}, {'D', 065556}, {'E', 074647}, {'F', 074644}, {'G', 034553}, {'H', 055755},
    {'I', 072227}, {'J', 011153}, {'K', 055655}, {'L', 044447}, {'M', 057755}, {'N', 065555},
    {'O', 025552}, {'P', 065644}, {'Q', 025563}, {'R', 065655}, {'S', 034716}, {'T', 072222},
    {'U', 055557}, {'V', 055552}, {'W', 055775}, {'X', 055255}, {'Y', 055222}, {'Z', 071247},
    {'|', 022222}, {'(', 012221}, {')', 042224}, {'-', 000700}, {'+', 002720}, {'.', 000002},
    {':', 002020}, {',', 000024}, {'>', 042124}, {' ', 000000},
};
constexpr int GLYPH_W = 3, GLYPH_H = 5, GLYPH_ADVANCE = 4;  // one column of space between glyphs

unsigned glyph_rows(char c) {
  if (c >= 'a' && c <= 'z') c = char(c - 'a' + 'A');
  for (const Glyph& g : FONT)
    if (g.c == c) return g.rows;
  return 077777;  // unknown: a full block, so a missing glyph is obvious rather than silent
}

// A legend strip, top row first (as it is drawn); turned to the image's bottom-first rows when
// it is put under the frame.
struct Strip {
  int width, height;
  std::vector<std::uint32_t> pixels;  // top row first
  Strip(int w, int h) : width(w), height(h), pixels(size_t(w) * size_t(h), LEGEND_BACKGROUND) {}

  void fill(int x0, int y0, int w, int h, std::uint32_t colour) {
    for (int y = std::max(0, y0); y < std::min(height, y0 + h); ++y)
      for (int x = std::max(0, x0); x < std::min(width, x0 + w); ++x) pixels[size_t(y) * width + x] = colour;
  }
  // Text with its top-left corner at (x, y), each font pixel drawn as scale x scale.
  void text(int x, int y, std::string_view s, int scale, std::uint32_t colour = LEGEND_TEXT) {
    for (char c : s) {
      const unsigned rows = glyph_rows(c);
      for (int r = 0; r < GLYPH_H; ++r)
        for (int col = 0; col < GLYPH_W; ++col)
          if (rows >> (3 * (GLYPH_H - 1 - r)) & (4u >> col))
            fill(x + col * scale, y + r * scale, scale, scale, colour);
      x += GLYPH_ADVANCE * scale;
    }
  }
};

int text_width(std::string_view s, int scale) {
  return s.empty() ? 0 : (int(s.size()) * GLYPH_ADVANCE - 1) * scale;
}

// Font scale for a frame width: 1 up to 399 pixels wide (a 160x90 frame still gets its legend),
// 2 at 800, 4 at 1600.
int legend_scale(int width) { return std::max(1, width / 400); }

// The frame with the strip below it on screen: the strip's rows come first in the bottom-first
// result, its bottom row first.
Image stack(const Strip& strip, std::vector<std::uint32_t> frame, int width, int frame_height) {
  Image out{width, frame_height + strip.height, {}};
  out.rgba.reserve(size_t(width) * size_t(out.height));
  for (int y = strip.height - 1; y >= 0; --y)
    out.rgba.insert(out.rgba.end(), strip.pixels.begin() + ptrdiff_t(y) * width,
                    strip.pixels.begin() + ptrdiff_t(y + 1) * width);
  out.rgba.insert(out.rgba.end(), frame.begin(), frame.end());
  return out;
}

void check_size(const PairDiff& diff, size_t actual, const char* what) {
  if (diff.width <= 0 || diff.height <= 0 || actual != size_t(diff.width) * size_t(diff.height))
    throw std::invalid_argument(std::string("compare image: ") + what + " has " + std::to_string(actual) +
                                " values for a " + std::to_string(diff.width) + "x" +
                                std::to_string(diff.height) + " frame");
}

// Where a magnitude lies on the scale, 0 to 1, with `top` at 1. Logarithmic, so that 1-LSB noise
// stays visible beside a few large differences: on a linear scale a 1 next to a 223 would be
// magma entry 1, as black as no difference at all; here it is entry 33.
double scale_position(int magnitude, int top) { return std::log1p(double(magnitude)) / std::log1p(double(top)); }

// Magma entry of a magnitude: 0 -> 0, `top` -> 255 (x / x is exactly 1), rounded to the nearest.
int magma_index(int magnitude, int top) { return int(std::lround(255.0 * scale_position(magnitude, top))); }

// Layout, in font pixels of `scale`: padding 3, colour bar 6, tick gap 2, labels 5, padding 2.
Strip heatmap_legend(int width, int top, bool any) {
  const int s = legend_scale(width);
  const int height = std::max(24, 18 * s);
  Strip strip(width, height);
  const int spare = height - 18 * s;  // the minimum height's extra rows, shared above and below
  const int bar_y = spare / 2 + 3 * s, bar_h = 6 * s, label_y = bar_y + bar_h + 2 * s;
  const int margin = 4 * s;
  const std::string title = "|diff| (8-bit, log)";
  // The title goes left of the bar when the bar keeps at least half the width; else it is left out.
  int bar_x0 = margin;
  if (text_width(title, s) + 3 * margin <= width / 2) {
    strip.text(margin, bar_y + (bar_h - GLYPH_H * s) / 2, title, s);
    bar_x0 = 2 * margin + text_width(title, s);
  }
  const int bar_x1 = std::max(bar_x0 + 1, width - margin);  // one past the bar's last column
  const int bar_w = bar_x1 - bar_x0;
  for (int x = bar_x0; x < bar_x1; ++x) {
    const int entry = bar_w > 1 ? (x - bar_x0) * 255 / (bar_w - 1) : 255;
    strip.fill(x, bar_y, 1, bar_h, pack(MAGMA[size_t(entry)]));
  }
  // Labels with ticks at their magnitudes, in order of importance; one that would touch a label
  // already drawn is left out. The middle of the bar is sqrt(1 + top) - 1 on this scale.
  struct Label {
    int value;
    std::string text;
  };
  // With no difference at all the scale still runs to 1; say so rather than "max 1".
  std::vector<Label> labels = {{0, "0"}, {top, any ? "max " + std::to_string(top) : "1 (none differ)"}};
  if (top > 1) labels.push_back({1, "1"});
  const int mid = int(std::lround(std::sqrt(1.0 + top) - 1.0));
  if (mid > 1 && mid < top) labels.push_back({mid, std::to_string(mid)});
  std::vector<std::pair<int, int>> taken;  // [x0, x1) of each label drawn
  for (const Label& label : labels) {
    const int tick = bar_x0 + int(std::lround(scale_position(label.value, top) * (bar_w - 1)));
    const int w = text_width(label.text, s);
    const int x0 = std::clamp(tick - w / 2, bar_x0, std::max(bar_x0, bar_x1 - w));
    const bool clear = std::all_of(taken.begin(), taken.end(), [&](const std::pair<int, int>& t) {
      return x0 + w + 2 * s <= t.first || x0 >= t.second + 2 * s;
    });
    if (!clear) continue;
    taken.push_back({x0, x0 + w});
    strip.fill(std::clamp(tick - s / 2, bar_x0, bar_x1 - s), bar_y + bar_h, s, s, LEGEND_TEXT);
    strip.text(x0, label_y, label.text, s);
  }
  return strip;
}

constexpr std::array<const char*, DIFF_CLASS_COUNT> MASK_LABELS = {
    "same: dimmed", "coverage", "visibility", "shading 1 LSB", "shading 2+ LSB", "texel"};
constexpr const char* MASK_VERDICT_LABEL = "bright: error, dim: allowed";

// One swatch and name per class, left to right, wrapping to further lines when the width ends;
// with verdicts, what bright and dim mean after them.
Strip mask_legend(int width, bool verdicts) {
  const int s = legend_scale(width);
  const int margin = 4 * s, line_h = 8 * s, swatch = GLYPH_H * s, item_gap = 4 * GLYPH_ADVANCE * s / 2;
  struct Placed {
    int cls, x, line;  // cls 0: the verdict note, no swatch
  };
  std::vector<Placed> placed;
  int x = margin, line = 0;
  auto place = [&](int cls, int item_w) {
    if (x > margin && x + item_w > width - margin) x = margin, ++line;
    placed.push_back({cls, x, line});
    x += item_w + item_gap;
  };
  for (int c = 1; c < DIFF_CLASS_COUNT; ++c) place(c, swatch + 2 * s + text_width(MASK_LABELS[size_t(c)], s));
  if (verdicts) place(0, text_width(MASK_VERDICT_LABEL, s));
  const int lines = line + 1;
  const int content_h = lines * line_h - 3 * s;
  const int height = std::max(24, content_h + 2 * margin / 2 + 2 * s);
  Strip strip(width, height);
  const int top = (height - content_h) / 2;
  for (const Placed& p : placed) {
    const int y = top + p.line * line_h;
    if (p.cls == 0) {
      strip.text(p.x, y, MASK_VERDICT_LABEL, s);
      continue;
    }
    strip.fill(p.x, y, swatch, swatch, pack(CLASS_COLOURS[size_t(p.cls)]));
    strip.text(p.x + swatch + 2 * s, y, MASK_LABELS[size_t(p.cls)], s);
  }
  return strip;
}

// A quarter of the brightness: each 8-bit channel shifted right by 2, alpha opaque.
std::uint32_t darkened(std::uint32_t rgba) { return ((rgba >> 2) & 0x003f3f3fu) | 0xff000000u; }

// MASK_ALLOWED_FIFTHS of `colour` over `under` (opaque RGBA8), per channel, rounded.
std::uint32_t dimmed(const std::array<std::uint8_t, 3>& colour, std::uint32_t under) {
  std::array<std::uint8_t, 3> out{};
  for (int k = 0; k < 3; ++k)
    out[size_t(k)] = std::uint8_t((MASK_ALLOWED_FIFTHS * colour[size_t(k)] +
                                   (5 - MASK_ALLOWED_FIFTHS) * int(under >> (8 * k) & 0xffu) + 2) / 5);
  return pack(out);
}

}  // namespace

Image heatmap_image(const PairDiff& diff) {
  check_size(diff, diff.magnitude.size(), "magnitude");
  const int largest = *std::max_element(diff.magnitude.begin(), diff.magnitude.end());
  const int top = std::max(1, largest);
  std::array<std::uint32_t, 256> colour_of{};  // per magnitude
  for (int m = 0; m <= top; ++m) colour_of[size_t(m)] = pack(MAGMA[size_t(magma_index(m, top))]);
  std::vector<std::uint32_t> frame(diff.magnitude.size());
  for (size_t i = 0; i < frame.size(); ++i) frame[i] = colour_of[diff.magnitude[i]];
  return stack(heatmap_legend(diff.width, top, largest > 0), std::move(frame), diff.width, diff.height);
}

Image class_mask_image(const PairDiff& diff, const FrameData& reference, std::span<const std::uint8_t> rule_at) {
  check_size(diff, diff.classes.size(), "classes");
  if (reference.width != diff.width || reference.height != diff.height)
    throw std::invalid_argument("compare image: the reference frame is " + std::to_string(reference.width) +
                                "x" + std::to_string(reference.height) + ", the diff " +
                                std::to_string(diff.width) + "x" + std::to_string(diff.height));
  check_size(diff, reference.colour.size(), "reference colour");
  const bool verdicts = !rule_at.empty();
  if (verdicts) check_size(diff, rule_at.size(), "rule_at");
  std::vector<std::uint32_t> frame(diff.classes.size());
  for (size_t i = 0; i < frame.size(); ++i) {
    const DiffClass cls = diff.classes[i];
    const bool allowed = verdicts && rule_at[i] != 0 && rule(RuleId(rule_at[i] - 1)).allows;
    frame[i] = cls == DiffClass::same ? darkened(reference.colour[i])
               : allowed              ? dimmed(CLASS_COLOURS[size_t(cls)], darkened(reference.colour[i]))
                                      : pack(CLASS_COLOURS[size_t(cls)]);
  }
  return stack(mask_legend(diff.width, verdicts), std::move(frame), diff.width, diff.height);
}

}  // namespace ro
