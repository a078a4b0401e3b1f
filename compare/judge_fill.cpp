#include "judge_fill.h"

#include <algorithm>
#include <cmath>

#include "attribute_bounds.h"
#include "snap_cover.h"

namespace ro {
namespace {

// A triangle that can reach the sample: every part of it (perspective fans), combined.
struct Candidate {
  std::int64_t winner = -1;
  const GeometryTriangle* part = nullptr;  // the first part that can cover (else the first part)
  bool can = false, must = false;
  double figure = INFINITY;  // the part's cover figure (outside: the smallest; inside: the largest)
  Interval depth;
  bool fragment_certain() const { return must && depth.lo >= 0.0 && depth.hi < 1.0; }  // drawn under every snapping
};

const Candidate* find(const std::vector<Candidate>& c, std::int64_t winner) {
  for (const Candidate& k : c)
    if (k.winner == winner) return &k;
  return nullptr;
}

// The sample lies inside the pair a, b sharing an edge under every snapping: each one's two
// other edges always positive, both front-facing and certainly drawn. Then whichever side of the
// shared edge it is on, exactly one of them covers it (a tie on that edge too): a hole if neither.
bool pair_encloses(const GeometryTriangle& a, const GeometryTriangle& b, double sx, double sy, const RuleParameters& p,
                   double& figure) {
  for (int ka = 0; ka < 3; ++ka)
    for (int kb = 0; kb < 3; ++kb) {
      if (!(a.p[(ka + 1) % 3] == b.p[(kb + 2) % 3] && a.p[(ka + 2) % 3] == b.p[(kb + 1) % 3])) continue;
      const CoverReach ra = cover_reach(a, sx, sy, p), rb = cover_reach(b, sx, sy, p);
      const bool inside = edge_always_positive(ra, (ka + 1) % 3) && edge_always_positive(ra, (ka + 2) % 3) &&
                          edge_always_positive(rb, (kb + 1) % 3) && edge_always_positive(rb, (kb + 2) % 3);
      if (!inside) return false;
      const Interval da = depth_interval(a, sx, sy, p), db = depth_interval(b, sx, sy, p);
      if (!(da.lo >= 0.0 && da.hi < 1.0 && db.lo >= 0.0 && db.hi < 1.0)) return false;
      const double scale = std::ldexp(1.0, p.subpixel_bits);
      figure = INFINITY;
      for (int e : {(ka + 1) % 3, (ka + 2) % 3}) {
        const glm::dvec2 u = a.p[(e + 1) % 3], w = a.p[(e + 2) % 3];
        figure = std::min(figure, ra.edge_min[e] / (std::hypot(w.x - u.x, w.y - u.y) * scale * scale) * scale);
      }
      return true;
    }
  return false;
}

}  // namespace

FillJudge::FillJudge(const FrameGeometry& g, const RuleParameters& p)
    : g_(g), p_(p), bins_(g.width, g.height, g.triangles.size() > 200000 ? 4 : 16) {
  for (std::uint32_t k = 0; k < g.triangles.size(); ++k) {
    const GeometryTriangle& t = g.triangles[k];
    const double r = snap_reach_px(t, p) + 1.5;  // a pixel centre within r of the vertices' box (and a pixel more)
    const double x0 = std::min({t.p[0].x, t.p[1].x, t.p[2].x}) - r, x1 = std::max({t.p[0].x, t.p[1].x, t.p[2].x}) + r;
    const double y0 = std::min({t.p[0].y, t.p[1].y, t.p[2].y}) - r, y1 = std::max({t.p[0].y, t.p[1].y, t.p[2].y}) + r;
    bins_.add(k, x0 - 0.5, y0 - 0.5, x1 - 0.5, y1 - 0.5);
    winners_.insert(t.winner);
  }
}

PixelVerdict FillJudge::judge(DiffClass cls, const FrameData& ref, const FrameData& test, std::size_t i, int x, int y) const {
  const double sx = x + 0.5, sy = y + 0.5;
  const bool winners = ref.winner.size() == test.winner.size() && !ref.winner.empty();
  const std::int64_t wr = winners ? ref.winner[i] : -1, wt = winners ? test.winner[i] : -1;
  // The triangles whose snapping box can reach the sample, each with its reach and depth there.
  std::vector<Candidate> cands;
  for (std::uint32_t k : bins_.at(x, y)) {
    const GeometryTriangle& t = g_.triangles[k];
    const double reach_px = snap_reach_px(t, p_), r = reach_px + 1.0;  // a pixel more: near misses get their figure
    if (sx < std::min({t.p[0].x, t.p[1].x, t.p[2].x}) - r || sx > std::max({t.p[0].x, t.p[1].x, t.p[2].x}) + r ||
        sy < std::min({t.p[0].y, t.p[1].y, t.p[2].y}) - r || sy > std::max({t.p[0].y, t.p[1].y, t.p[2].y}) + r)
      continue;
    // Far outside one edge (a sound double bound, snap_cover.h): it cannot cover the sample; only
    // the two winners need its figure.
    if (t.winner != wr && t.winner != wt && surely_outside(t, sx, sy, reach_px)) continue;
    CoverReach reach = cover_reach(t, sx, sy, p_);
    if (t.beyond_near) {  // the contract never draws it: at most allowed, never required
      reach.can_cover = reach.can_cover && t.near_margin <= p_.near_relative;
      reach.must_cover = false;
    }
    Candidate* c = nullptr;
    for (Candidate& k2 : cands)
      if (k2.winner == t.winner) c = &k2;
    if (!c) {
      cands.push_back({});
      c = &cands.back();
      c->winner = t.winner, c->part = &t;
    }
    if (reach.can_cover && !c->can) c->part = &t;
    c->figure = reach.can_cover ? (c->can ? std::max(c->figure, reach.figure) : reach.figure)
                                : (c->can ? c->figure : std::min(c->figure, reach.figure));
    c->can = c->can || reach.can_cover, c->must = c->must || reach.must_cover;
  }
  for (Candidate& c : cands) c.depth = depth_interval(*c.part, sx, sy, p_);

  PixelVerdict v;
  const Candidate* t = find(cands, wt);
  if (winners && wt >= 0 && !winners_.count(wt)) {
    v = make_verdict(RuleId::visibility_unknown, double(wt));
  } else if (winners && wt >= 0 && (!t || !t->can)) {  // the test's winner cannot be there
    v = make_verdict(RuleId::coverage_outside, t ? t->figure : INFINITY);
  } else if (winners && t && t->part->beyond_near && (cls == DiffClass::coverage || cls == DiffClass::visibility)) {
    v = make_verdict(RuleId::perspective_near_plane, t->part->near_margin);
  } else if (cls == DiffClass::coverage && wt < 0) {
    v = make_verdict(RuleId::coverage_snapping, 0.0);
    const Candidate* r = find(cands, wr);
    if (r) v.figure = r->figure;
    for (const Candidate& c : cands)
      if (c.fragment_certain()) v = make_verdict(RuleId::coverage_missed, c.figure);
    double figure = 0.0;
    for (std::size_t a = 0; a < cands.size() && v.rule == RuleId::coverage_snapping; ++a)
      for (std::size_t b = a + 1; b < cands.size(); ++b)
        if (cands[a].can && cands[b].can && pair_encloses(*cands[a].part, *cands[b].part, sx, sy, p_, figure)) {
          v = make_verdict(RuleId::coverage_hole, figure);
          break;
        }
  } else if (cls == DiffClass::coverage || cls == DiffClass::visibility) {
    // The test's winner can cover the sample; it must not be clearly behind one that surely does.
    const Candidate* r = find(cands, wr);
    v = make_verdict(RuleId::coverage_snapping, t ? t->figure : 0.0);
    if (r && r->must && t && t->depth.overlaps(r->depth))
      v = make_verdict(RuleId::visibility_depth_tie, (std::max(t->depth.lo, r->depth.lo) - std::min(t->depth.hi, r->depth.hi)) /
                                                    depth_r(*t->part, p_));
    for (const Candidate& c : cands)
      if (t && c.winner != wt && c.fragment_certain() && t->depth.lo > c.depth.hi) {
        v = make_verdict(RuleId::visibility_depth_order, (t->depth.lo - c.depth.hi) / depth_r(*c.part, p_));
        break;
      }
  } else {
    // Same winner (or no ids): the colour (and texel) the winner can give there.
    std::vector<const Candidate*> who;
    if (winners) {
      if (t) who.push_back(t);
    } else {
      for (const Candidate& c : cands)
        if (c.can) who.push_back(&c);
    }
    const bool has_texel = test.texel.size() == test.colour.size() && test.texel[i] >= 0;
    const std::uint32_t colour = test.colour[i];
    double worst = INFINITY;
    bool ok = false;
    double width = 0.0;
    for (const Candidate* c : who) {
      const GeometryTriangle& tri = *c->part;
      const TexelRange tr = texel_range(tri, sx, sy, p_);
      if (cls == DiffClass::texel && tri.texture && has_texel) {
        const bool in = tr.holds(test.texel[i], tri.texture->width);
        ok = ok || in;
        worst = std::min(worst, in ? 0.0 : tr.beyond(test.texel[i], tri.texture->width));
        continue;
      }
      std::vector<std::int64_t> texels;
      if (has_texel) texels.push_back(test.texel[i]);
      else if (tri.texture && tr.s_lo <= tr.s_hi)
        for (int tt = tr.t_lo; tt <= tr.t_hi; ++tt)
          for (int ss = tr.s_lo; ss <= tr.s_hi; ++ss) texels.push_back(std::int64_t(tt) * tri.texture->width + ss);
      else texels.push_back(-1);
      for (std::int64_t texel : texels) {
        const ByteRange br = colour_range(tri, g_.mode, texel, sx, sy, p_);
        double beyond = 0.0;
        for (int ch = 0; ch < 3; ++ch) {
          const int b = int((colour >> (8 * ch)) & 0xffu);
          beyond = std::max({beyond, double(br[size_t(ch)][0] - b), double(b - br[size_t(ch)][1])});
          width = std::max(width, double(br[size_t(ch)][1] - br[size_t(ch)][0]));
        }
        ok = ok || beyond <= 0.0;
        worst = std::min(worst, std::max(beyond, 0.0));
      }
    }
    // Without ids the clear colour is a candidate too, where no triangle surely covers the sample.
    if (!winners && !ok && (colour | 0xff000000u) == g_.background &&
        std::none_of(cands.begin(), cands.end(), [](const Candidate& c) { return c.fragment_certain(); }))
      ok = true, worst = 0.0;
    if (cls == DiffClass::texel && has_texel) v = make_verdict(ok ? RuleId::texel_subtexel : RuleId::texel_wrong, worst);
    else v = make_verdict(ok ? RuleId::shading_precision : RuleId::shading_beyond, ok ? width : worst);
  }
  v.x = x, v.y = y, v.cls = cls;
  return v;
}

}  // namespace ro
