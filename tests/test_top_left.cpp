// Top-left rule: triangles that share edges cover every pixel of their union exactly once.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "rasterizer.h"

namespace ro {
namespace {

constexpr int SIZE = 64;

struct Coverage {
  std::vector<int> hits = std::vector<int>(SIZE * SIZE, 0);
  int& at(int x, int y) { return hits[size_t(y) * SIZE + x]; }
};

// Rasterizes a counter-clockwise triangle given in window pixels; fails the test if it is culled.
void draw(Coverage& c, glm::vec2 a, glm::vec2 b, glm::vec2 d) {
  TriangleSetup t;
  ASSERT_EQ(setup_triangle({a, 0.5f}, {b, 0.5f}, {d, 0.5f}, SIZE, SIZE, t), Cull::kept);
  rasterize(t, [&](int x, int y, int64_t, int64_t, int64_t) { ++c.at(x, y); });
}

TEST(TopLeft, SquareSplitAlongDiagonalCoversEachPixelOnce) {
  // Tricky: all four sides and the shared diagonal pass exactly through pixel centres, so every
  // boundary sample is an edge tie decided by the rule alone. With counter-clockwise winding the
  // left and top sides are in, the right and bottom sides out, and the diagonal goes to one side.
  Coverage c;
  const glm::vec2 p00(4.5f, 4.5f), p10(20.5f, 4.5f), p11(20.5f, 20.5f), p01(4.5f, 20.5f);
  draw(c, p00, p10, p11);
  draw(c, p00, p11, p01);
  for (int y = 0; y < SIZE; ++y)
    for (int x = 0; x < SIZE; ++x) {
      const bool expected = x >= 4 && x <= 19 && y >= 5 && y <= 20;
      EXPECT_EQ(c.at(x, y), expected ? 1 : 0) << "pixel " << x << "," << y;
    }
}

TEST(TopLeft, SharedHorizontalAndVerticalEdges) {
  // Tricky: a horizontal shared edge (one triangle's top edge, the other's bottom edge) and a
  // vertical one (one's left, the other's right) through a row and column of pixel centres.
  Coverage h;
  draw(h, {10.5f, 10.5f}, {30.5f, 10.5f}, {20.5f, 20.5f});  // above y = 10.5: its bottom edge
  draw(h, {30.5f, 10.5f}, {10.5f, 10.5f}, {20.5f, 0.5f});   // below: the same edge is its top
  for (int x = 11; x < 30; ++x) EXPECT_EQ(h.at(x, 10), 1) << "row of centres on the shared edge, x=" << x;
  for (int v : h.hits) EXPECT_LE(v, 1);

  Coverage v;
  draw(v, {20.5f, 5.5f}, {20.5f, 25.5f}, {10.5f, 15.5f});  // left of x = 20.5: its right edge
  draw(v, {20.5f, 25.5f}, {20.5f, 5.5f}, {30.5f, 15.5f});  // right: the same edge is its left
  for (int y = 6; y < 25; ++y) EXPECT_EQ(v.at(20, y), 1) << "column of centres on the shared edge, y=" << y;
  for (int n : v.hits) EXPECT_LE(n, 1);
}

// True when pixel (x, y)'s centre is strictly inside the convex counter-clockwise polygon.
bool strictly_inside(const std::vector<i64vec2>& polygon, int x, int y) {
  const i64vec2 p(pixel_centre(x), pixel_centre(y));
  for (size_t i = 0; i < polygon.size(); ++i)
    if (edge_function(polygon[i], polygon[(i + 1) % polygon.size()], p) <= 0) return false;
  return true;
}

TEST(TopLeft, FanAroundOneVertexCoversUnionOnce) {
  // Tricky: twelve triangles meet at one vertex placed on a pixel centre, so that centre is on
  // every triangle's boundary and must go to exactly one of them; the spokes at 0, 90, 180 and
  // 270 degrees are horizontal and vertical edges through rows and columns of centres.
  const glm::vec2 centre(32.5f, 32.5f);
  std::vector<glm::vec2> rim;
  for (int k = 0; k < 12; ++k) {
    const float a = float(k) * 3.14159265f / 6.0f;
    // Quantise to the subpixel grid, so the test's exact polygon equals the snapped one.
    rim.push_back(glm::round((centre + 20.0f * glm::vec2(std::cos(a), std::sin(a))) * 256.0f) / 256.0f);
  }
  rim[0] = {52.5f, 32.5f}, rim[3] = {32.5f, 52.5f}, rim[6] = {12.5f, 32.5f}, rim[9] = {32.5f, 12.5f};
  Coverage c;
  std::vector<i64vec2> polygon;
  for (size_t k = 0; k < rim.size(); ++k) {
    draw(c, centre, rim[k], rim[(k + 1) % rim.size()]);
    polygon.emplace_back(snap(rim[k].x), snap(rim[k].y));
  }
  EXPECT_EQ(c.at(32, 32), 1) << "the shared vertex's own pixel";
  for (int y = 0; y < SIZE; ++y)
    for (int x = 0; x < SIZE; ++x) {
      EXPECT_LE(c.at(x, y), 1) << "double hit at " << x << "," << y;
      if (strictly_inside(polygon, x, y)) {
        EXPECT_EQ(c.at(x, y), 1) << "gap at " << x << "," << y;
      }
    }
}

TEST(TopLeft, JitteredGridMeshHasNoGapsOrDoubleHits) {
  // Tricky: a grid of 8x8 quads, each split in two, whose corners are jittered randomly in
  // subpixel steps, with a quarter of them left exactly on pixel centres; thousands of shared
  // edges at arbitrary slopes, many through sample points.
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> jitter(-300, 300);
  const int n = 8;
  std::vector<glm::vec2> grid;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      glm::vec2 p(8.5f + 6.0f * float(i), 8.5f + 6.0f * float(j));
      const bool border = i == 0 || j == 0 || i == n || j == n;
      if (!border && rng() % 4 != 0) p += glm::vec2(float(jitter(rng)), float(jitter(rng))) / 256.0f;
      grid.push_back(p);
    }
  auto at = [&](int i, int j) { return grid[size_t(j) * (n + 1) + i]; };
  Coverage c;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      draw(c, at(i, j), at(i + 1, j), at(i + 1, j + 1));
      draw(c, at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  // The union is the square from 8.5 to 56.5: left and top sides in, right and bottom out.
  for (int y = 0; y < SIZE; ++y)
    for (int x = 0; x < SIZE; ++x) {
      const bool expected = x >= 8 && x <= 55 && y >= 9 && y <= 56;
      EXPECT_EQ(c.at(x, y), expected ? 1 : 0) << "pixel " << x << "," << y;
    }
}

}  // namespace
}  // namespace ro
