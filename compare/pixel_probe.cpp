#include "pixel_probe.h"

#include <algorithm>
#include <cstring>
#include <iterator>
#include <limits>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "severity.h"

namespace ro {
namespace {

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char ALPHABET[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = std::uint32_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? std::uint32_t(bytes[i + 1]) << 8 : 0) |
                            (i + 2 < bytes.size() ? std::uint32_t(bytes[i + 2]) : 0);
    out += ALPHABET[n >> 18 & 63];
    out += ALPHABET[n >> 12 & 63];
    out += i + 1 < bytes.size() ? ALPHABET[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? ALPHABET[n & 63] : '=';
  }
  return out;
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(v >> (8 * i)));
}

void put_float(std::vector<std::uint8_t>& out, float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, 4);
  put32(out, bits);
}

void put_side(std::vector<std::uint8_t>& out, const FrameData& f, size_t i) {
  const std::uint32_t c = f.colour[i];
  out.push_back(std::uint8_t(c)), out.push_back(std::uint8_t(c >> 8)), out.push_back(std::uint8_t(c >> 16));
  put_float(out, f.depth.empty() ? std::numeric_limits<float>::quiet_NaN() : f.depth[i]);
  const std::int64_t w = f.winner.empty() ? -1 : f.winner[i];
  put32(out, std::uint32_t(w < 0 ? -1 : std::int32_t(w >> 32)));
  put32(out, std::uint32_t(w < 0 ? -1 : std::int32_t(w & 0xffffffff)));
  put32(out, std::uint32_t(f.texel.empty() || f.texel[i] < 0 ? -1 : std::int32_t(f.texel[i])));
}

// The first pixel, in row order, of the worst class (severity.h) among the pixels whose verdict
// is an error; none without errors or without the per-pixel verdicts.
std::optional<size_t> worst_error(const PairDiff& d, const CaseVerdicts& v) {
  if (!v.errors || v.rule_at.size() != d.classes.size()) return std::nullopt;
  auto rank = [](DiffClass c) {
    return std::find(std::begin(SEVERITY_ORDER), std::end(SEVERITY_ORDER), c) - std::begin(SEVERITY_ORDER);
  };
  std::optional<size_t> best;
  for (size_t i = 0; i < v.rule_at.size(); ++i) {
    const bool error = v.rule_at[i] && !rule(RuleId(v.rule_at[i] - 1)).allows;
    if (error && (!best || rank(d.classes[i]) < rank(d.classes[*best]))) best = i;
  }
  return best;
}

}  // namespace

std::string probe_script(const std::string& file, const PairDiff& d, const CaseVerdicts& v, const FrameData& a,
                         const FrameData& b) {
  int cx = d.width / 2, cy = d.height / 2;
  if (const std::optional<size_t> e = worst_error(d, v)) {
    cx = int(*e % size_t(d.width)), cy = int(*e / size_t(d.width));
  } else {
    const DiffClass worst = worst_class(d);
    for (const DiffExample& x : d.examples)
      if (x.cls == worst) {
        cx = x.x, cy = x.y;
        break;
      }
  }
  const int w = std::min(PROBE_SIZE, d.width), h = std::min(PROBE_SIZE, d.height);
  const int x0 = std::clamp(cx - w / 2, 0, d.width - w), y0 = std::clamp(cy - h / 2, 0, d.height - h);
  std::vector<std::uint8_t> bytes;
  bytes.reserve(size_t(w) * size_t(h) * PROBE_PIXEL_BYTES);
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const size_t i = size_t(y) * size_t(d.width) + size_t(x);
      bytes.push_back(d.classes.empty() ? 0 : std::uint8_t(d.classes[i]));
      bytes.push_back(v.rule_at.empty() ? 0 : v.rule_at[i]);
      put_float(bytes, v.figure_at.empty() ? std::numeric_limits<float>::quiet_NaN() : v.figure_at[i]);
      put_side(bytes, a, i), put_side(bytes, b, i);
    }
  const nlohmann::json region = {{"x", x0}, {"y", y0}, {"w", w}, {"h", h}, {"data", base64(bytes)}};
  return "rasterProbe(" + nlohmann::json(file).dump() + ", " + region.dump() + ");\n";
}

}  // namespace ro
