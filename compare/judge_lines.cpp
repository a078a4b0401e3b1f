#include "judge_lines.h"

#include <algorithm>
#include <cmath>

namespace ro {
namespace {

// A diamond-exit pixel's centre lies within 1/2 of the line along the minor axis, between the
// end pixels' centres; the relaxation allows a fragment one unit away from such a pixel.
constexpr double LINE_REACH = 1.0;

// How many units (pixels, the larger of the two axes) p's centre lies from the nearest pixel the
// diamond-exit rule could produce for segment a-b: its minor-axis distance from the line less
// 1/2, or its distance past the nearer end pixel's centre along the major axis.
double line_deviation(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
  const glm::dvec2 d = b - a;
  const bool x_major = std::fabs(d.x) >= std::fabs(d.y);
  const double major_a = x_major ? a.x : a.y, major_b = x_major ? b.x : b.y, major_p = x_major ? p.x : p.y;
  const double lo = std::min(major_a, major_b), hi = std::max(major_a, major_b);
  const double span = major_b - major_a;
  const double t = span == 0.0 ? 0.0 : std::clamp((major_p - major_a) / span, 0.0, 1.0);
  const glm::dvec2 on = a + t * d;
  const double minor = std::fabs(x_major ? p.y - on.y : p.x - on.x);
  const double past = std::max({0.0, lo - major_p, major_p - hi});
  return std::max(minor - 0.5, past);
}

bool lit(const FrameData& f, std::size_t i) { return f.winner[i] >= 0; }

double end_reach(const GeometrySegment& s, const RuleParameters& p) {
  const double m = std::max({1.0, std::fabs(s.a.x), std::fabs(s.a.y), std::fabs(s.b.x), std::fabs(s.b.y)});
  return std::ldexp(1.0, -p.subpixel_bits) + p.viewport_ulps * 0x1p-23 * m + (s.cut ? p.cut_relative * m : 0.0);
}

// Moving each vertex by `reach` (each axis) can change the sign of the triangle's area: twice
// the area changes by at most 2 reach (sum of |dx| + |dy|) + 12 reach^2. A culled triangle may
// then be outlined, a kept one culled.
bool facing_may_flip(const GeometrySegment& s, double reach) {
  const double bound = 2.0 * reach * s.edge_sum + 12.0 * reach * reach;
  return s.culled ? s.area2 + bound > 0.0 : s.area2 - bound <= 0.0;
}

// The centres of the pixels an end at v may snap into: the pixel of v, and the pixels at the
// ends of its snapping reach (per axis; the neighbour where v lies within the reach of a pixel
// boundary, and the farthest ones where a clip's rounding makes the reach wider).
int end_centres(glm::dvec2 v, double reach, glm::dvec2 out[9]) {
  double xs[3], ys[3];
  int nx = 0, ny = 0;
  for (double x : {std::floor(v.x - reach), std::floor(v.x), std::floor(v.x + reach)})
    if (nx == 0 || xs[nx - 1] != x) xs[nx++] = x;
  for (double y : {std::floor(v.y - reach), std::floor(v.y), std::floor(v.y + reach)})
    if (ny == 0 || ys[ny - 1] != y) ys[ny++] = y;
  int n = 0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) out[n++] = {xs[i] + 0.5, ys[j] + 0.5};
  return n;
}

}  // namespace

LineJudge::LineJudge(const FrameGeometry& g, const RuleParameters& p) : g_(g), p_(p), bins_(g.width, g.height, 16) {
  for (std::uint32_t k = 0; k < g.segments.size(); ++k) {
    const GeometrySegment& s = g.segments[k];
    const double r = LINE_REACH + 1.0;
    bins_.add(k, std::min(s.a.x, s.b.x) - r, std::min(s.a.y, s.b.y) - r, std::max(s.a.x, s.b.x) + r, std::max(s.a.y, s.b.y) + r);
  }
}

template <class Accept>
double LineJudge::distance(int x, int y, Accept accept) const {
  double best = INFINITY;
  for (std::uint32_t k : bins_.at(x, y)) {
    const GeometrySegment& s = g_.segments[k];
    if (!accept(s)) continue;
    // Each end's pixel under any allowed snapping (the viewport's rounding included, as for
    // triangles): the line runs between those pixels' centres.
    const double reach = end_reach(s, p_);
    if (s.culled && !facing_may_flip(s, reach)) continue;
    glm::dvec2 ea[9], eb[9];
    const int na = end_centres(s.a, reach, ea), nb = end_centres(s.b, reach, eb);
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j) best = std::min(best, line_deviation(ea[i], eb[j], {x + 0.5, y + 0.5}));
  }
  return best;
}

PixelVerdict LineJudge::judge(DiffClass cls, const FrameData& ref, const FrameData& test, std::size_t i, int x, int y) const {
  PixelVerdict v;
  const bool winners = !ref.winner.empty() && ref.winner.size() == test.winner.size();
  if (winners && lit(ref, i) && !lit(test, i)) {
    // Missing: a test line pixel within one unit stands for it (the relaxation moves pixels by one).
    bool near = false;
    for (int dy = -1; dy <= 1 && !near; ++dy)
      for (int dx = -1; dx <= 1 && !near; ++dx) {
        const int nx = x + dx, ny = y + dy;
        // A neighbour off the frame may hold the moved pixel: nothing shows it is missing.
        if (nx < 0 || ny < 0 || nx >= test.width || ny >= test.height) {
          near = true;
          continue;
        }
        near = lit(test, std::size_t(ny) * std::size_t(test.width) + std::size_t(nx));
      }
    // Or the reference's outline may be culled under another snapping.
    const std::int64_t wr = ref.winner[i];
    for (std::uint32_t k : bins_.at(x, y))
      if (!near && g_.segments[k].winner == wr && !g_.segments[k].culled) near = facing_may_flip(g_.segments[k], end_reach(g_.segments[k], p_));
    v = make_verdict(near ? RuleId::line_deviation : RuleId::line_missing, 1.0);
  } else {
    // Lit by the test: an outline (the test's winner's where the ids say, else one of its colour)
    // must pass within reach.
    const std::int64_t wt = winners ? test.winner[i] : -1;
    const std::uint32_t colour = test.colour[i];
    const double d = distance(x, y, [&](const GeometrySegment& s) {
      return cls == DiffClass::coverage || cls == DiffClass::visibility ? (wt < 0 || s.winner == wt) : s.colour == (colour | 0xff000000u);
    });
    v = make_verdict(d <= LINE_REACH ? RuleId::line_deviation : RuleId::line_stray, d);
  }
  v.x = x, v.y = y, v.cls = cls;
  return v;
}

}  // namespace ro
