// Triangles far larger than the screen: clipped against the guard band in window space
// (raster_shared.h's clip_to_guard_band), never dropped, never wrapped. Every expected value is
// computed here in float64 from the triangle's own vertices, not with the renderer's functions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "rasterizer.h"
#include "stiff_support.h"
#include "renderer.h"
#include "triangle_setup.h"
#include "wireframe.h"

namespace ro {
namespace {

using glm::dvec2;
using glm::vec3;

constexpr double G = 2097152.0;  // the guard band, 2^21 pixels, written out here on purpose

// Twice the signed area of (a, b, p) in float64: exact enough for the margins used below.
double orient(dvec2 a, dvec2 b, dvec2 p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }

// Distance of p from line a-b, in pixels.
double distance_to_line(dvec2 a, dvec2 b, dvec2 p) { return std::fabs(orient(a, b, p)) / glm::length(b - a); }

// How many times each pixel of a width x height target is covered by the triangles (window
// coordinates), drawn as the renderer draws them: clipped when a vertex is beyond the band.
std::vector<int> coverage_counts(const std::vector<std::array<vec3, 3>>& tris, int width, int height) {
  std::vector<int> count(size_t(width) * size_t(height), 0);
  auto hit = [&](int x, int y, int64_t, int64_t, int64_t) { ++count[size_t(y) * size_t(width) + size_t(x)]; };
  for (const auto& t : tris) {
    TriangleSetup s;
    const Cull c = setup_triangle(t[0], t[1], t[2], width, height, s);
    if (c == Cull::kept) rasterize(s, hit);
    if (c != Cull::clip) continue;
    ClippedSetup clipped;
    if (setup_clipped(t[0], t[1], t[2], width, height, clipped) != Cull::kept) continue;
    for (int k = 0; k < clipped.count; ++k) rasterize(clipped.part[k], hit);
  }
  return count;
}

TEST(GuardBand, ScreenCoveringTriangleCoversEveryPixel) {
  // Tricky: every vertex is far beyond the guard band (1e7 to 1e30 pixels, where int64 edge
  // products of the snapped vertices would overflow); the clipped polygon is the whole band and
  // must cover every pixel exactly once, at every framebuffer shape.
  for (double far : {1e7, 1e12, 1e30}) {
    const float f = float(far);
    const std::vector<std::array<vec3, 3>> tri = {{vec3(-f, -f, 0), vec3(f, -f, 0), vec3(0, f, 0)}};
    for (auto [w, h] : {std::pair{64, 48}, {1, 1}, {333, 1}, {1, 257}}) {
      const std::vector<int> n = coverage_counts(tri, w, h);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) ASSERT_EQ(n[size_t(y) * w + x], 1) << far << " at " << x << "," << y;
    }
  }
}

TEST(GuardBand, WhollyOutsideTheBandIsCulledOutside) {
  // Tricky: all three vertices beyond the same plane of the band (and beyond different planes,
  // with the triangle passing outside the band's corner): nothing can reach the screen.
  ClippedSetup c;
  EXPECT_EQ(setup_clipped(vec3(3e6f, 0, 0), vec3(4e6f, 0, 0), vec3(3e6f, 1e6f, 0), 64, 64, c), Cull::outside);
  EXPECT_EQ(setup_clipped(vec3(3e6f, 1.5e6f, 0), vec3(3e6f, 3e6f, 0), vec3(1.5e6f, 3e6f, 0), 64, 64, c), Cull::outside);
  // Its edge c-a passes 0.2e6 pixels beyond the band's corner; moved inside, it is drawn.
  EXPECT_EQ(setup_clipped(vec3(3e6f, 0.5e6f, 0), vec3(3e6f, 3e6f, 0), vec3(0.5e6f, 3e6f, 0), 64, 64, c), Cull::kept);
  // Clockwise huge triangle: back-facing, decided on the clipped polygon's area.
  EXPECT_EQ(setup_clipped(vec3(-1e7f, -1e7f, 0), vec3(0, 1e7f, 0), vec3(1e7f, -1e7f, 0), 64, 64, c), Cull::back_facing);
}

TEST(GuardBand, NonFiniteWindowCoordinatesAreRejected) {
  // An overflowing transform gives infinities or NaN: nothing to clip, nothing drawn, counted.
  TriangleSetup s;
  const float inf = INFINITY, nan = NAN;
  EXPECT_EQ(setup_triangle(vec3(0, 0, 0), vec3(inf, 0, 0), vec3(0, 10, 0), 64, 64, s), Cull::non_finite);
  EXPECT_EQ(setup_triangle(vec3(0, 0, 0), vec3(10, nan, 0), vec3(0, 10, 0), 64, 64, s), Cull::non_finite);
  EXPECT_EQ(setup_triangle(vec3(0, 0, 0), vec3(10, 0, inf), vec3(0, 10, 0), 64, 64, s), Cull::kept);  // z: clipped per fragment
}

TEST(GuardBand, VerticesExactlyOnTheBandAreNotClipped) {
  // The range proof's edge: |x|, |y| == 2^21 exactly is inside (no clip), and its edge products
  // reach ~2^60 without overflow (UBSan would report one); one float step further is clipped.
  const float g = float(G);
  TriangleSetup s;
  ASSERT_EQ(setup_triangle(vec3(-g, -g, 0), vec3(g, -g, 0), vec3(0, g, 0), 32, 32, s), Cull::kept);
  EXPECT_EQ(s.v[1].x, int64_t(1) << 29);
  EXPECT_EQ(s.area2, int64_t(1) << 60);  // base and height 2^30 fixed units: twice the area is 2^60
  const std::vector<int> n = coverage_counts({{vec3(-g, -g, 0), vec3(g, -g, 0), vec3(0, g, 0)}}, 32, 32);
  for (int c : n) EXPECT_EQ(c, 1);
  EXPECT_EQ(setup_triangle(vec3(-g, -g, 0), vec3(std::nextafter(g, 2 * g), -g, 0), vec3(0, g, 0), 32, 32, s), Cull::clip);
}

TEST(GuardBand, NeighboursSharingAHugeEdgeStayWatertight) {
  // Tricky: a shared edge whose endpoints are both beyond the band crosses the screen. Each
  // triangle clips it separately; only if both compute the same intersection points, bit for
  // bit, does the top-left rule give every pixel centre to exactly one of them. The quad the two
  // form covers the screen (checked in float64), so every pixel must be hit exactly once.
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), exponent(6.5, 12.0), unit(-1.0, 1.0);
  const int W = 96, H = 64;
  int cases = 0;
  while (cases < 300) {
    const double a = angle(rng), r = std::pow(10.0, exponent(rng));
    const dvec2 centre(W * 0.5 + unit(rng) * W * 0.4, H * 0.5 + unit(rng) * H * 0.4);
    const dvec2 dir(std::cos(a), std::sin(a)), side(-dir.y, dir.x);
    const dvec2 A = centre - dir * r, B = centre + dir * (r * (0.5 + unit(rng) * 0.4 + 0.5));
    const dvec2 C = centre + side * (r * 0.7) + dir * (unit(rng) * r), D = centre - side * (r * 0.8) + dir * (unit(rng) * r);
    auto v = [](dvec2 p) { return vec3(float(p.x), float(p.y), 0.0f); };
    // A->B->C is counter-clockwise (C left of A->B), B->A->D too (D right of A->B).
    const std::vector<std::array<vec3, 3>> tris = {{v(A), v(B), v(C)}, {v(B), v(A), v(D)}};
    // Skip the rare draw where the quad's outer edges cross the screen: there snapping moves them.
    bool screen_inside = true;
    for (dvec2 corner : {dvec2(0, 0), dvec2(W, 0), dvec2(0, H), dvec2(W, H)})
      screen_inside = screen_inside && orient(A, C, corner) < 0 && orient(C, B, corner) < 0 &&
                      orient(B, D, corner) < 0 && orient(D, A, corner) < 0;
    if (!screen_inside) continue;
    ++cases;
    const std::vector<int> n = coverage_counts(tris, W, H);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        ASSERT_EQ(n[size_t(y) * W + x], 1) << "case " << cases << " pixel " << x << "," << y << " edge at distance "
                                           << distance_to_line(A, B, dvec2(x + 0.5, y + 0.5));
  }
}

TEST(GuardBand, FanOfHugeTrianglesCoversTheScreenOnce) {
  // 2000 triangles around one on-screen vertex, their outer vertices 1e8 pixels away: 2000 shared
  // edges, each clipped twice. Every pixel exactly once, none twice, no hole.
  const int N = 2000, W = 80, H = 60;
  const dvec2 c(37.3, 21.9);
  std::vector<std::array<vec3, 3>> fan;
  for (int i = 0; i < N; ++i) {
    const double a0 = 2.0 * M_PI * i / N, a1 = 2.0 * M_PI * (i + 1) / N;
    fan.push_back({vec3(float(c.x), float(c.y), 0), vec3(float(c.x + 1e8 * std::cos(a0)), float(c.y + 1e8 * std::sin(a0)), 0),
                   vec3(float(c.x + 1e8 * std::cos(a1)), float(c.y + 1e8 * std::sin(a1)), 0)});
  }
  const std::vector<int> n = coverage_counts(fan, W, H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) ASSERT_EQ(n[size_t(y) * W + x], 1) << x << "," << y;
}

LoadedScene window_scene(const std::vector<std::array<vec3, 3>>& tris, int width, int height) {
  return test::window_units_scene(tris, width, height);
}

TEST(GuardBand, ClippedDepthFollowsTheSourcePlane) {
  // The parts of a clipped triangle interpolate with the source triangle's weights (carried
  // through the clip), so the depth at every pixel is the source plane's, not a re-derived one.
  // Vertices 1e9 pixels away with z in [-1.5, 1.5]: window depth 0.5 - z/4 (orthographic n=8,
  // f=12 around the eye at z=10), evaluated here in float64 at each pixel centre.
  const int W = 48, H = 32;
  const dvec2 P[3] = {{-1e9, -1e9}, {1e9, -0.5e9}, {0.2e9, 1e9}};
  const double Z[3] = {-1.5, 0.4, 1.5};
  const LoadedScene s = window_scene({{vec3(float(P[0].x), float(P[0].y), float(Z[0])), vec3(float(P[1].x), float(P[1].y), float(Z[1])),
                                       vec3(float(P[2].x), float(P[2].y), float(Z[2]))}},
                                     W, H);
  const RenderResult r = render_cpu(s, Mode::depth, 0.0f);
  EXPECT_EQ(r.stats.clipped_guard_band, 1u);
  const double area = orient(P[0], P[1], P[2]);
  double worst = 0.0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const dvec2 p(x + 0.5, y + 0.5);
      const double w0 = orient(P[1], P[2], p) / area, w1 = orient(P[2], P[0], p) / area, w2 = orient(P[0], P[1], p) / area;
      const double z = 0.5 - (w0 * Z[0] + w1 * Z[1] + w2 * Z[2]) / 4.0;
      const size_t i = r.framebuffer.index(x, y);
      ASSERT_EQ(r.framebuffer.id[i], 0u) << x << "," << y;
      worst = std::max(worst, std::fabs(double(r.framebuffer.depth[i]) - z));
    }
  // The weights carry float32 rounding of the clip (relative ~1e-7 of values near 1), and the
  // vertices sit 1e9 pixels away, so a pixel's weights are differences of numbers near 1e8 / 1e9.
  EXPECT_LT(worst, 1e-5) << "worst depth error " << worst;
}

TEST(GuardBand, WireframeOfAHugeTriangleIsItsClippedEdges) {
  // The outline of a clipped triangle is its own three edges where they cross the screen, not
  // its fan's diagonals nor the band's edges: every plotted pixel lies within a pixel of one of
  // the source edges (float64), and each edge crossing the screen is plotted.
  const int W = 64, H = 64;
  const dvec2 P[3] = {{-3e6, 10.3}, {3e6, 30.7}, {20.2, 5e6}};
  const LoadedScene s = window_scene({{vec3(float(P[0].x), float(P[0].y), 0), vec3(float(P[1].x), float(P[1].y), 0),
                                       vec3(float(P[2].x), float(P[2].y), 0)}},
                                     W, H);
  const RenderResult r = render_cpu(s, Mode::wireframe, 0.0f);
  int plotted = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (r.framebuffer.id[r.framebuffer.index(x, y)] == ID_NONE) continue;
      ++plotted;
      const dvec2 p(x + 0.5, y + 0.5);
      const double d = std::min({distance_to_line(P[0], P[1], p), distance_to_line(P[1], P[2], p), distance_to_line(P[2], P[0], p)});
      EXPECT_LT(d, 1.5) << x << "," << y;
    }
  // Edge 0-1 crosses all 64 columns; edges 1-2 and 2-0 cross the top rows only (nearly vertical).
  EXPECT_GE(plotted, 64);
}

// The stiff set's huge cases against an exact reference that needs no clipping: the snapped
// vertices' edge functions in 128-bit integers (stiff_support.h), which cannot overflow at these
// sizes. At every pixel the renderer's winner must cover the pixel in that exact test, except
// where the centre lies within 0.01 pixel of one of its edges: there the clipped edge, whose end
// on the band carries float32 rounding, may fall on the other side. Those pixels are counted.
struct HugeCheck {
  size_t covered = 0, wrong = 0, near_edge = 0;
};

HugeCheck check_against_unclipped(const std::string& scene_file) {
  const LoadedScene s = load_scene(stiff::stiff_scene(scene_file));
  const std::vector<vec3> w = stiff::vertex_stage_windows(s);
  const RenderResult r = render_cpu(s, Mode::depth, 0.0f);
  const Framebuffer& fb = r.framebuffer;
  const Mesh& mesh = *s.objects[0].mesh;
  HugeCheck c;
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) {
      const std::uint32_t id = fb.id[fb.index(x, y)];
      if (id == ID_NONE) continue;
      ++c.covered;
      const glm::uvec3 t = mesh.triangles[id];
      const stiff::Fixed a = stiff::snap8(w[t.x].x, w[t.x].y), b = stiff::snap8(w[t.y].x, w[t.y].y),
                         d = stiff::snap8(w[t.z].x, w[t.z].y);
      if (stiff::covers(a, b, d, x, y)) continue;
      const dvec2 p(x + 0.5, y + 0.5);
      auto at = [](stiff::Fixed f) { return dvec2(double(f.x) / 256.0, double(f.y) / 256.0); };
      const double near = std::min({distance_to_line(at(a), at(b), p), distance_to_line(at(b), at(d), p),
                                    distance_to_line(at(d), at(a), p)});
      ++(near < 0.01 ? c.near_edge : c.wrong);
    }
  return c;
}

TEST(GuardBand, StiffHugeCoverCoversEveryPixelAsTheUnclippedTriangle) {
  // One triangle with vertices ~1e7 pixels out (scale 3e5): before clipping it was dropped and
  // the frame was empty. Every pixel, and each by the exact test.
  const HugeCheck c = check_against_unclipped("huge_cover.json");
  EXPECT_EQ(c.covered, 320u * 180u);
  EXPECT_EQ(c.wrong, 0u);
  EXPECT_EQ(c.near_edge, 0u);  // no edge crosses the screen
}

TEST(GuardBand, StiffHugeKnotCloseUpHasNoHoles) {
  // The torus knot at scale 1e5, looking at a vertex of its surface: the triangles around it
  // reach millions of pixels beyond the band. The surface covers the whole screen (it used to
  // show holes where clipped triangles were dropped), each pixel by a triangle that covers it.
  const HugeCheck c = check_against_unclipped("huge_knot.json");
  EXPECT_EQ(c.covered, 320u * 180u);
  EXPECT_EQ(c.wrong, 0u);
  EXPECT_LE(c.near_edge, 8u) << "pixels within 0.01 px of an edge decided differently";
  RecordProperty("near_edge", int(c.near_edge));
}

// Depth of a covered pixel against the float64 plane through the winner's window vertices; the
// largest error, and the float32 interpolation's own bound there, 2^-21 * (|z0| + |z1| + |z2|):
// weights rounded to float32 (2^-24 relative) times vertex depths far outside [0,1].
std::pair<double, double> depth_error_against_plane(const std::string& scene_file, size_t& covered) {
  const LoadedScene s = load_scene(stiff::stiff_scene(scene_file));
  const std::vector<vec3> w = stiff::vertex_stage_windows(s);
  const RenderResult r = render_cpu(s, Mode::depth, 0.0f);
  const Framebuffer& fb = r.framebuffer;
  double worst = 0.0, bound = 0.0;
  covered = 0;
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) {
      const std::uint32_t id = fb.id[fb.index(x, y)];
      if (id == ID_NONE) continue;
      ++covered;
      const glm::uvec3 t = s.objects[0].mesh->triangles[id];
      const dvec2 P[3] = {dvec2(w[t.x]), dvec2(w[t.y]), dvec2(w[t.z])};
      const double Z[3] = {w[t.x].z, w[t.y].z, w[t.z].z};
      const dvec2 p(x + 0.5, y + 0.5);
      const double area = orient(P[0], P[1], P[2]);
      const double z = (orient(P[1], P[2], p) * Z[0] + orient(P[2], P[0], p) * Z[1] + orient(P[0], P[1], p) * Z[2]) / area;
      worst = std::max(worst, std::fabs(double(fb.depth[fb.index(x, y)]) - z));
      bound = std::max(bound, std::ldexp(std::fabs(Z[0]) + std::fabs(Z[1]) + std::fabs(Z[2]), -21));
    }
  return {worst, bound};
}

TEST(GuardBand, GroundQuadBeyondTheBandDrawsAsWithinIt) {
  // The stiff ground quad through the origin, 1e6 pixels wide (inside the band) and 1e7 (both
  // triangles clipped): scaling a plane through the origin leaves it the same plane, so the two
  // frames cover the same pixels with the same triangles. Depth: the vertices' window depths are
  // far outside [0,1] (thousands), so float32 interpolation carries their rounding; both frames
  // stay within that bound of the float64 plane, clipped or not.
  const RenderResult inside = render_cpu(load_scene(stiff::stiff_scene("huge_ground.json")), Mode::depth, 0.0f);
  const RenderResult beyond = render_cpu(load_scene(stiff::stiff_scene("huge_ground_band.json")), Mode::depth, 0.0f);
  EXPECT_EQ(inside.stats.clipped_guard_band, 0u);
  EXPECT_EQ(beyond.stats.clipped_guard_band, 2u);
  // Only pixels at the quad's diagonal (its two triangles' shared edge, snapped at different
  // distances from the screen in the two frames) may change hands, and only when their centre is
  // within 0.01 pixel of it.
  const LoadedScene quad = load_scene(stiff::stiff_scene("huge_ground.json"));
  const std::vector<vec3> w = stiff::vertex_stage_windows(quad);
  const glm::uvec3 t0 = quad.objects[0].mesh->triangles[0], t1 = quad.objects[0].mesh->triangles[1];
  std::vector<std::uint32_t> shared;
  for (std::uint32_t v : {t0.x, t0.y, t0.z})
    if (v == t1.x || v == t1.y || v == t1.z) shared.push_back(v);
  ASSERT_EQ(shared.size(), 2u);
  size_t changed = 0;
  const Framebuffer& fb = inside.framebuffer;
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) {
      const size_t i = fb.index(x, y);
      ASSERT_EQ(fb.id[i] == ID_NONE, beyond.framebuffer.id[i] == ID_NONE) << x << "," << y;
      if (fb.id[i] == beyond.framebuffer.id[i]) continue;
      ++changed;
      EXPECT_LT(distance_to_line(dvec2(w[shared[0]]), dvec2(w[shared[1]]), dvec2(x + 0.5, y + 0.5)), 0.01) << x << "," << y;
    }
  RecordProperty("pixels changing hands at the diagonal", int(changed));
  for (const char* scene : {"huge_ground.json", "huge_ground_band.json"}) {
    size_t covered = 0;
    const auto [worst, bound] = depth_error_against_plane(scene, covered);
    EXPECT_GT(covered, 10000u) << scene;  // the band of the plane between the near and far planes
    EXPECT_LE(worst, bound) << scene;
    RecordProperty(std::string(scene) + " worst depth error", std::to_string(worst) + " (bound " + std::to_string(bound) + ")");
  }
}

}  // namespace
}  // namespace ro
