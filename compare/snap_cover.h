// Coverage of a sample under every allowed snapping of a triangle's vertices (docs/verdicts.md,
// "coverage"): each window coordinate may be rounded to the test's subpixel grid either way,
// after the viewport transform's float32 rounding (and a near-plane cut point's). Edge
// functions are multilinear in the vertex coordinates, so their extremes over the snapping box
// are at its corners: the per-edge extremes are exact, and "inside under some snapping" is
// decided by trying every snapped position (the box holds 1 to 4 values per coordinate).
#pragma once
#include <cstdint>

#include "frame_geometry.h"
#include "verdict_rules.h"

namespace ro {

struct CoverReach {
  bool can_cover = false;   // inside (ties either way) and front-facing under some snapping
  bool must_cover = false;  // strictly inside and front-facing under every snapping
  // Figures, in subpixels of the test's grid: how far outside the best case (can_cover false),
  // how far inside the worst case (must_cover true), else the distance from the nearest edge.
  double figure = 0.0;
  double edge_min[3]{}, edge_max[3]{};  // edge functions' extremes, grid units squared
};

// The largest distance, in pixels, a vertex of `t` can move under snapping (both axes).
double snap_reach_px(const GeometryTriangle& t, const RuleParameters& p);

// The sample at window (sx, sy) (pixels; a pixel centre) against triangle t.
CoverReach cover_reach(const GeometryTriangle& t, double sx, double sy, const RuleParameters& p);

// Edge k of t (from vertex k+1 to k+2) at (px, py) with every vertex moved by at most d in each
// axis, everything in units of 1/scale pixel: a sound range [lo, hi] (the change bound of a
// bilinear function, and double rounding). Used beyond EXACT_LIMIT_PX, and as a fast filter.
void moved_edge_range(const GeometryTriangle& t, int k, double px, double py, double d, double scale, double& lo, double& hi);
// Some edge is negative at (sx, sy) (pixels) under every move of the vertices by `reach_px`:
// outside under every snapping.
bool surely_outside(const GeometryTriangle& t, double sx, double sy, double reach_px);

// Edge k of t (from vertex k+1 to k+2) is strictly positive at the sample under every snapping.
// Used for a pair of triangles sharing an edge: their outer edges.
bool edge_always_positive(const CoverReach& r, int k);

}  // namespace ro
