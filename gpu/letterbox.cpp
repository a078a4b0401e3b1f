#include "letterbox.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace ro::gpu {
namespace {

// RGBA (R low) to the target order, alpha forced opaque: the swapchain is composited opaque,
// and a frame's alpha is not meaningful for display.
inline std::uint32_t to_target(std::uint32_t p, bool bgra) {
  if (bgra) p = (p & 0x0000ff00u) | ((p & 0xffu) << 16) | ((p >> 16) & 0xffu);
  return p | 0xff000000u;
}

}  // namespace

LetterboxRect letterbox_rect(int src_w, int src_h, int dst_w, int dst_h) {
  LetterboxRect r;
  if (src_w <= 0 || src_h <= 0 || dst_w <= 0 || dst_h <= 0) return r;
  // Compare dst_w/src_w with dst_h/src_h without division: the narrower ratio decides.
  if (std::int64_t(dst_w) * src_h <= std::int64_t(dst_h) * src_w) {
    r.width = dst_w;
    r.height = int(std::max<std::int64_t>(1, std::int64_t(src_h) * dst_w / src_w));
  } else {
    r.height = dst_h;
    r.width = int(std::max<std::int64_t>(1, std::int64_t(src_w) * dst_h / src_h));
  }
  r.x = (dst_w - r.width) / 2;
  r.y = (dst_h - r.height) / 2;
  return r;
}

void letterbox(const std::uint32_t* src, int src_w, int src_h, std::uint32_t* dst, int dst_w, int dst_h, bool bgra) {
  const LetterboxRect r = letterbox_rect(src_w, src_h, dst_w, dst_h);
  const std::uint32_t black = 0xff000000u;
  if (r.width == dst_w && r.height == dst_h && src_w == dst_w && src_h == dst_h) {
    // Same size (the usual case: frames are rendered at the window's size): flip and swizzle,
    // every target pixel written once; one loop per order, so each vectorises.
    for (int y = 0; y < src_h; ++y) {
      const std::uint32_t* in = src + std::size_t(src_h - 1 - y) * src_w;
      std::uint32_t* out = dst + std::size_t(y) * dst_w;
      if (bgra)
        for (int x = 0; x < src_w; ++x) out[x] = to_target(in[x], true);
      else
        for (int x = 0; x < src_w; ++x) out[x] = to_target(in[x], false);
    }
    return;
  }
  // Nearest sample: target pixel centre (i + 0.5) maps to source i * src / target, floored.
  std::vector<int> column(std::size_t(std::max(r.width, 0)));
  for (int x = 0; x < r.width; ++x) column[x] = int((std::int64_t(2 * x + 1) * src_w) / (2 * std::int64_t(r.width)));
  for (int y = 0; y < dst_h; ++y) {
    std::uint32_t* out = dst + std::size_t(y) * dst_w;
    const int ty = y - r.y;
    if (ty < 0 || ty >= r.height) {
      std::fill(out, out + dst_w, black);
      continue;
    }
    // Target row ty counts from the top; the source's rows count from the bottom.
    const int sy = src_h - 1 - int((std::int64_t(2 * ty + 1) * src_h) / (2 * std::int64_t(r.height)));
    const std::uint32_t* in = src + std::size_t(sy) * src_w;
    std::fill(out, out + r.x, black);
    for (int x = 0; x < r.width; ++x) out[r.x + x] = to_target(in[column[x]], bgra);
    std::fill(out + r.x + r.width, out + dst_w, black);
  }
}

}  // namespace ro::gpu
