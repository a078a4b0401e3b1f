// Incremental stepping of the edge functions equals direct evaluation, bit for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <random>
#include <tuple>
#include <set>
#include <utility>

#include "rasterizer.h"
#include "span_raster.h"
#include "test_support.h"

namespace ro {
namespace {

TEST(Incremental, EqualsDirectEvaluationOnRandomTriangles) {
  // Tricky: triangles of every size and slope, partly off-screen (so the box is clamped and
  // stepping starts mid-triangle), with subpixel vertices; any drift or off-by-one in the step
  // constants or the start value shows up as a differing edge value or coverage.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> coord(-40.0f, 240.0f);
  std::uniform_real_distribution<float> small(-3.0f, 3.0f);
  const int width = 200, height = 150;
  int tested = 0;
  for (int n = 0; n < test::sweep_count(5000); ++n) {
    glm::vec3 a(coord(rng), coord(rng), 0.5f), b, c;
    if (n % 3 == 0) {  // a third are tiny triangles, as in a dense mesh
      b = a + glm::vec3(small(rng), small(rng), 0.0f), c = a + glm::vec3(small(rng), small(rng), 0.0f);
    } else {
      b = glm::vec3(coord(rng), coord(rng), 0.5f), c = glm::vec3(coord(rng), coord(rng), 0.5f);
    }
    TriangleSetup t;
    Cull cull = setup_triangle(a, b, c, width, height, t);
    if (cull == Cull::back_facing) cull = setup_triangle(a, c, b, width, height, t);  // make it counter-clockwise
    if (cull != Cull::kept) continue;
    ++tested;
    std::set<std::pair<int, int>> stepped;
    rasterize(t, [&](int x, int y, int64_t e0, int64_t e1, int64_t e2) {
      ASSERT_EQ(e0, edge_at(t, 0, x, y));
      ASSERT_EQ(e1, edge_at(t, 1, x, y));
      ASSERT_EQ(e2, edge_at(t, 2, x, y));
      ASSERT_EQ(e0 + e1 + e2, t.area2) << "edge values must sum to twice the area";
      stepped.insert({x, y});
    });
    std::set<std::pair<int, int>> direct;
    // Every tenth triangle is checked over the whole target, not just its box, so a box that
    // misses covered pixels is caught too.
    const bool whole = n % 10 == 0;
    for (int y = whole ? 0 : t.min_y; y <= (whole ? height - 1 : t.max_y); ++y)
      for (int x = whole ? 0 : t.min_x; x <= (whole ? width - 1 : t.max_x); ++x) {
        bool inside = true;
        for (int i = 0; i < 3; ++i) inside = inside && edge_at(t, i, x, y) >= t.bias[i];
        if (inside) direct.insert({x, y});
      }
    ASSERT_EQ(stepped, direct) << "triangle " << n;
  }
  EXPECT_GT(tested, test::sweep_count(3000));
}

// The block fill (span_raster.h) gives the scalar path's pixels, each once, with its weights and
// depth bit for bit (its order is by blocks, so fragments are matched by pixel). Tricky: vertices
// on pixel centres and half-pixels, so samples lie exactly on edges (e == 0, where the top-left
// bias decides), also at a block's corners; boxes whose sides are not multiples of four or of the
// block; a band's rows cut out of the box; triangles big enough for whole blocks inside and
// outside; and triangles too big for int32 edge values (double lanes) and for exact doubles
// (the int64 fallback).
TEST(Incremental, FourPixelFillEqualsTheScalarPath) {
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> half(-20, 500);  // half-pixel units
  std::uniform_real_distribution<float> depth(0.0f, 1.0f);
  const int width = 200, height = 150;
  int tested = 0, on_edge = 0, big = 0, narrow = 0, wide = 0, fallback = 0;
  for (int n = 0; n < test::sweep_count(3000); ++n) {
    glm::vec3 v[3];
    for (glm::vec3& p : v) p = glm::vec3(0.5f * float(half(rng)), 0.5f * float(half(rng)), depth(rng));
    if (n % 50 == 0) v[2] = glm::vec3(9000.0f, 7000.0f, 0.5f);         // edge values beyond int32: doubles
    if (n % 50 == 25)  // an edge far from the target: values beyond 2^52, the int64 fallback
      v[1] = glm::vec3(1.5e6f, -10.0f, 0.5f), v[2] = glm::vec3(-10.0f, 1.5e6f, 0.5f);
    TriangleSetup t;
    Cull cull = setup_triangle(v[0], v[1], v[2], width, height, t);
    if (cull == Cull::back_facing) std::swap(v[1], v[2]), cull = setup_triangle(v[0], v[1], v[2], width, height, t);
    if (cull != Cull::kept) continue;
    ++tested;
    const int y0 = t.min_y + n % 5, y1 = t.max_y - n % 3;  // a band's rows
    if (box_fits_i32(t, y0, y1)) ++narrow;
    else if (box_fits_f64(t, y0, y1)) ++wide;
    else ++fallback;
    std::map<std::pair<int, int>, std::pair<glm::vec3, float>> scalar;
    rasterize_rows(t, y0, y1, [&](int x, int y, int64_t e0, int64_t e1, int64_t e2) {
      const glm::vec3 w = barycentric(e0, e1, e2, t.area2);
      scalar[{x, y}] = {w, interpolate(v[0].z, v[1].z, v[2].z, w)};
      on_edge += e0 == 0 || e1 == 0 || e2 == 0;
    });
    big += (t.max_x - t.min_x) >= 4 * SPAN_BLOCK && (t.max_y - t.min_y) >= 4 * SPAN_BLOCK;
    rasterize_rows_weights(t, y0, y1, v[0].z, v[1].z, v[2].z, [&](int x, int y, glm::vec3 w, float z) {
      const auto found = scalar.find({x, y});
      ASSERT_NE(found, scalar.end()) << "triangle " << n << ": pixel " << x << "," << y << " is not covered";
      const auto& [sw, sz] = found->second;
      ASSERT_EQ(std::memcmp(&w, &sw, sizeof w), 0) << "triangle " << n << " weights at " << x << "," << y;
      ASSERT_EQ(std::memcmp(&z, &sz, sizeof z), 0) << "triangle " << n << " depth at " << x << "," << y;
      scalar.erase(found);  // a second call for the pixel fails above
    });
    ASSERT_TRUE(scalar.empty()) << "triangle " << n << ": " << scalar.size() << " covered pixels not drawn";
  }
  EXPECT_GT(big, test::sweep_count(100)) << "triangles with whole blocks inside and outside were tested";
  EXPECT_GT(narrow, test::sweep_count(1000));
  EXPECT_GT(wide, test::sweep_count(20)) << "edge values beyond int32";
  EXPECT_GT(fallback, test::sweep_count(20)) << "edge values beyond exact doubles";
  EXPECT_GT(tested, test::sweep_count(1000));
  EXPECT_GT(on_edge, test::sweep_count(100)) << "samples exactly on edges were tested";
}

}  // namespace
}  // namespace ro
