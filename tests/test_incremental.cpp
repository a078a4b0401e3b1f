// Incremental stepping of the edge functions equals direct evaluation, bit for bit.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

#include "rasterizer.h"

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
  for (int n = 0; n < 5000; ++n) {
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
  EXPECT_GT(tested, 3000);
}

}  // namespace
}  // namespace ro
