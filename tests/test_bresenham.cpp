// Integer Bresenham lines: expected pixels in all eight octants, in both directions.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <type_traits>
#include <utility>
#include <vector>

#include "wireframe.h"

namespace ro {
namespace {

using Pixels = std::vector<std::pair<int, int>>;

Pixels line(int x0, int y0, int x1, int y1) {
  Pixels p;
  bresenham(x0, y0, x1, y1, [&](auto x, auto y) {
    // integer-only: the plotted coordinates are ints, never floats
    static_assert(std::is_same_v<decltype(x), int> && std::is_same_v<decltype(y), int>);
    p.emplace_back(x, y);
  });
  return p;
}

std::set<std::pair<int, int>> as_set(const Pixels& p) { return {p.begin(), p.end()}; }

TEST(Bresenham, AllEightOctantsBothDirections) {
  // Tricky: each octant has its own major axis and step signs; a sign or swap mistake shows up
  // in only some of them. (5, 2) has no exact midpoint ties, so its reflections are exact.
  const Pixels first_octant = {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}};
  EXPECT_EQ(line(0, 0, 5, 2), first_octant);
  for (int swap = 0; swap < 2; ++swap)
    for (int sx = -1; sx <= 1; sx += 2)
      for (int sy = -1; sy <= 1; sy += 2) {
        auto map = [&](std::pair<int, int> p) {
          int x = p.first * sx, y = p.second * sy;
          if (swap) std::swap(x, y);
          return std::make_pair(x + 10, y + 20);  // off the origin too
        };
        std::set<std::pair<int, int>> expected;
        for (auto p : first_octant) expected.insert(map(p));
        const auto end = map({5, 2});
        EXPECT_EQ(as_set(line(10, 20, end.first, end.second)), expected) << "octant " << swap << sx << sy;
        EXPECT_EQ(as_set(line(end.first, end.second, 10, 20)), expected) << "reversed " << swap << sx << sy;
      }
}

TEST(Bresenham, AxisAlignedDiagonalAndSinglePoint) {
  // Tricky: dx or dy zero, |dx| == |dy| (the major axis is a tie), and a zero-length line.
  EXPECT_EQ(line(3, 3, 3, 3), (Pixels{{3, 3}}));
  EXPECT_EQ(line(0, 0, 3, 0), (Pixels{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(line(0, 2, 0, -1), (Pixels{{0, -1}, {0, 0}, {0, 1}, {0, 2}}));
  EXPECT_EQ(line(0, 0, 3, -3), (Pixels{{0, 0}, {1, -1}, {2, -2}, {3, -3}}));
}

TEST(Bresenham, RandomLinesAreConnectedCloseAndSymmetric) {
  // Tricky: long and short lines of every slope, including exact midpoint ties, where a line and
  // its reverse could pick different pixels (then a shared triangle edge would look doubled).
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-60, 60);
  for (int n = 0; n < 2000; ++n) {
    const int x0 = coord(rng), y0 = coord(rng), x1 = coord(rng), y1 = coord(rng);
    const Pixels p = line(x0, y0, x1, y1);
    const int dx = x1 - x0, dy = y1 - y0;
    ASSERT_EQ(p.size(), size_t(std::max(std::abs(dx), std::abs(dy)) + 1));
    const auto s = as_set(p);
    ASSERT_TRUE(s.count({x0, y0}) && s.count({x1, y1})) << "both ends are drawn";
    ASSERT_EQ(s, as_set(line(x1, y1, x0, y0))) << "same pixels both ways";
    for (size_t i = 1; i < p.size(); ++i)
      ASSERT_LE(std::max(std::abs(p[i].first - p[i - 1].first), std::abs(p[i].second - p[i - 1].second)), 1);
    for (auto [x, y] : p) {  // within half a pixel of the ideal line along the minor axis
      if (std::abs(dx) >= std::abs(dy) && dx != 0) {
        ASSERT_LE(std::abs(2 * ((y - y0) * dx - (x - x0) * dy)), std::abs(dx));
      } else if (dy != 0) {
        ASSERT_LE(std::abs(2 * ((x - x0) * dy - (y - y0) * dx)), std::abs(dy));
      }
    }
  }
}

TEST(Bresenham, OnTargetWalkEqualsTheFullWalkOnTarget) {
  // Tricky: line_clip_major jumps into the middle of a line by a closed form of the walk's state
  // (minor steps taken, error term), including exact midpoint ties, lines starting left of or
  // below the target, ending beyond it, or missing it. The pixels it plots, in order, must be
  // exactly the full walk's pixels whose major coordinate is on the target.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> far(-3000, 3000), size(1, 300);
  for (int i = 0; i < 20000; ++i) {
    const int x0 = far(rng), y0 = far(rng), x1 = i % 3 ? far(rng) : x0 + far(rng) / 100, y1 = far(rng);
    const int w = size(rng), h = size(rng);
    const bool x_major = std::abs(x1 - x0) >= std::abs(y1 - y0);
    Pixels full;
    for (auto [x, y] : line(x0, y0, x1, y1))
      if (x_major ? (x >= 0 && x < w) : (y >= 0 && y < h)) full.emplace_back(x, y);
    Pixels clipped;
    bresenham_on_target(x0, y0, x1, y1, w, h, [&](int x, int y) { clipped.emplace_back(x, y); });
    ASSERT_EQ(clipped, full) << "line " << x0 << "," << y0 << " -> " << x1 << "," << y1 << " on " << w << "x" << h;
  }
  // A guard-band-long line (2^22 pixels) crossing a 16-pixel target: 16 pixels, ends included.
  Pixels p;
  bresenham_on_target(-(1 << 21), -5, 1 << 21, 7, 16, 16, [&](int x, int y) { p.emplace_back(x, y); });
  ASSERT_EQ(p.size(), 16u);
  EXPECT_EQ(p.front().first, 0);
  EXPECT_EQ(p.back().first, 15);
}

}  // namespace
}  // namespace ro
