#include "snap_cover.h"

#include <algorithm>
#include <cmath>

namespace ro {
namespace {

using i128 = __int128;

// Below this many pixels a coordinate's snapped values fit an int64 at 16 bits and their edge
// products an int128; beyond it the sound double bound below is used.
constexpr double EXACT_LIMIT_PX = 0x1p40;

// One unit in the last place of v as a float32 (the window coordinates are float32).
double ulp32(double v) {
  const float f = float(v);
  if (f == 0.0f) return 0x1p-149;
  int e = 0;
  std::frexp(f, &e);
  return std::ldexp(1.0, e - 24);
}

// How far, in pixels, the test's own float32 arithmetic may move coordinate v before snapping.
double slack_px(const GeometryTriangle& t, double v, const RuleParameters& p) {
  double s = p.viewport_ulps * ulp32(v);
  if (t.cut) s += p.cut_relative * std::fabs(v);
  return s;
}

struct Range {
  std::int64_t lo, hi;
};

// Every grid value a coordinate can snap to: either rounding of any value within the slack.
Range snap_range(double v, double slack, int bits) {
  const double scale = std::ldexp(1.0, bits);
  return {std::int64_t(std::floor((v - slack) * scale)), std::int64_t(std::ceil((v + slack) * scale))};
}

i128 edge(i128 ax, i128 ay, i128 bx, i128 by, i128 px, i128 py) { return (bx - ax) * (py - ay) - (by - ay) * (px - ax); }

struct Box {
  Range r[3][2];  // vertex, axis
};

// Up to four values a coordinate takes (its ends, and between them where the range is wider).
int values_of(Range r, std::int64_t out[4]) {
  const std::int64_t span = r.hi - r.lo;
  if (span <= 3) {
    for (std::int64_t k = 0; k <= span; ++k) out[k] = r.lo + k;
    return int(span + 1);
  }
  out[0] = r.lo, out[1] = r.lo + span / 2, out[2] = r.hi;  // a wide range: its ends decide the extremes
  return 3;
}

// Some snapping puts the sample inside (ties count) a front-facing triangle.
bool some_snapping_covers(const Box& b, i128 px, i128 py) {
  std::int64_t v[3][2][4];
  int n[3][2];
  for (int k = 0; k < 3; ++k)
    for (int a = 0; a < 2; ++a) n[k][a] = values_of(b.r[k][a], v[k][a]);
  for (int i0 = 0; i0 < n[0][0]; ++i0)
    for (int j0 = 0; j0 < n[0][1]; ++j0)
      for (int i1 = 0; i1 < n[1][0]; ++i1)
        for (int j1 = 0; j1 < n[1][1]; ++j1)
          for (int i2 = 0; i2 < n[2][0]; ++i2)
            for (int j2 = 0; j2 < n[2][1]; ++j2) {
              const i128 x[3] = {v[0][0][i0], v[1][0][i1], v[2][0][i2]}, y[3] = {v[0][1][j0], v[1][1][j1], v[2][1][j2]};
              const i128 e0 = edge(x[1], y[1], x[2], y[2], px, py), e1 = edge(x[2], y[2], x[0], y[0], px, py),
                         e2 = edge(x[0], y[0], x[1], y[1], px, py);
              if (e0 >= 0 && e1 >= 0 && e2 >= 0 && e0 + e1 + e2 > 0) return true;
            }
  return false;
}

double edge_length(const GeometryTriangle& t, int k, double scale) {
  const glm::dvec2 a = t.p[(k + 1) % 3], b = t.p[(k + 2) % 3];
  return std::max(std::hypot(b.x - a.x, b.y - a.y) * scale, 1e-300);
}

// Figures from the extremes: how far outside, how far inside, or how near the nearest edge.
void set_figure(const GeometryTriangle& t, double sx, double sy, double scale, CoverReach& r) {
  double outside = 0.0, inside = INFINITY, nearest = INFINITY;
  for (int k = 0; k < 3; ++k) {
    const double len = edge_length(t, k, scale);
    const glm::dvec2 a = t.p[(k + 1) % 3], b = t.p[(k + 2) % 3];
    const double e = ((b.x - a.x) * (sy - a.y) - (b.y - a.y) * (sx - a.x)) * scale * scale;
    outside = std::max(outside, -r.edge_max[k] / len);
    inside = std::min(inside, r.edge_min[k] / len);
    nearest = std::min(nearest, std::fabs(e) / len);
  }
  r.figure = !r.can_cover ? outside : r.must_cover ? inside : nearest;
}

// Coordinates beyond EXACT_LIMIT_PX: each edge function at the unsnapped vertices with a bound on
// what moving every vertex by at most d (grid units, each axis) can change (a sound bound, which
// errs towards "allowed"), and on double rounding.
void huge_reach(const GeometryTriangle& t, double px, double py, double d, double scale, CoverReach& r) {
  bool all_max = true, all_min = true;
  for (int k = 0; k < 3; ++k) {
    moved_edge_range(t, k, px, py, d, scale, r.edge_min[k], r.edge_max[k]);
    all_max = all_max && r.edge_max[k] >= 0, all_min = all_min && r.edge_min[k] > 0;
  }
  r.can_cover = all_max, r.must_cover = all_min;
}

}  // namespace

void moved_edge_range(const GeometryTriangle& t, int k, double px, double py, double d, double scale, double& lo, double& hi) {
  const glm::dvec2 a = t.p[(k + 1) % 3] * scale, b = t.p[(k + 2) % 3] * scale;
  const double l = (b.x - a.x) * (py - a.y), r = (b.y - a.y) * (px - a.x);
  const double bound = d * (2 * std::fabs(py - a.y) + 2 * std::fabs(px - a.x) + std::fabs(b.x - a.x) + std::fabs(b.y - a.y)) +
                       4 * d * d + 0x1p-40 * (std::fabs(l) + std::fabs(r));
  lo = l - r - bound, hi = l - r + bound;
}

bool surely_outside(const GeometryTriangle& t, double sx, double sy, double reach_px) {
  for (int k = 0; k < 3; ++k) {
    double lo = 0.0, hi = 0.0;
    moved_edge_range(t, k, sx, sy, reach_px, 1.0, lo, hi);
    if (hi < 0.0) return true;
  }
  return false;
}

double snap_reach_px(const GeometryTriangle& t, const RuleParameters& p) {
  double s = 0.0;
  for (int k = 0; k < 3; ++k) s = std::max({s, slack_px(t, t.p[k].x, p), slack_px(t, t.p[k].y, p)});
  return std::ldexp(1.0, -p.subpixel_bits) + s;
}

CoverReach cover_reach(const GeometryTriangle& t, double sx, double sy, const RuleParameters& p) {
  CoverReach r;
  const double scale = std::ldexp(1.0, p.subpixel_bits);
  bool exact = true;
  for (int k = 0; k < 3; ++k) exact = exact && std::fabs(t.p[k].x) < EXACT_LIMIT_PX && std::fabs(t.p[k].y) < EXACT_LIMIT_PX;
  if (!exact) {
    huge_reach(t, sx * scale, sy * scale, snap_reach_px(t, p) * scale, scale, r);
    set_figure(t, sx, sy, scale, r);
    return r;
  }
  Box b;
  for (int k = 0; k < 3; ++k) {
    b.r[k][0] = snap_range(t.p[k].x, slack_px(t, t.p[k].x, p), p.subpixel_bits);
    b.r[k][1] = snap_range(t.p[k].y, slack_px(t, t.p[k].y, p), p.subpixel_bits);
  }
  // The sample is a pixel centre (or a multiple of 2^-4 pixel): exact on any grid of 4+ bits.
  const i128 px = i128(std::llround(sx * scale)), py = i128(std::llround(sy * scale));
  bool any_negative_max = false, all_positive_min = true;
  for (int k = 0; k < 3; ++k) {
    const Range* a = b.r[(k + 1) % 3];
    const Range* c = b.r[(k + 2) % 3];
    i128 lo = 0, hi = 0;
    bool first = true;
    for (std::int64_t ax : {a[0].lo, a[0].hi})
      for (std::int64_t ay : {a[1].lo, a[1].hi})
        for (std::int64_t cx : {c[0].lo, c[0].hi})
          for (std::int64_t cy : {c[1].lo, c[1].hi}) {
            const i128 e = edge(ax, ay, cx, cy, px, py);
            lo = first ? e : std::min(lo, e), hi = first ? e : std::max(hi, e), first = false;
          }
    r.edge_min[k] = double(lo), r.edge_max[k] = double(hi);
    any_negative_max = any_negative_max || hi < 0;
    all_positive_min = all_positive_min && lo > 0;
  }
  r.must_cover = all_positive_min;  // every edge positive: inside, and the area (their sum) positive
  r.can_cover = r.must_cover || (!any_negative_max && some_snapping_covers(b, px, py));
  set_figure(t, sx, sy, scale, r);
  return r;
}

bool edge_always_positive(const CoverReach& r, int k) { return r.edge_min[k] > 0; }

}  // namespace ro
