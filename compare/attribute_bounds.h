// What a triangle's interpolated values can be at a sample under every allowed snapping
// (docs/verdicts.md, "shading", "visibility", "texel"): the exact value at the unsnapped
// vertices, widened by what moving every vertex by the snapping reach d can change. For an
// attribute linear in the window, f'(p) = f(p + s) with |s_x|, |s_y| <= d (the moved triangle's
// weights at p are its unmoved weights at a point within d), so the widening is the largest
// change of f over p's d-square, taken at its corners.
#pragma once
#include <array>
#include <cstdint>

#include "frame_geometry.h"
#include "verdict_rules.h"

namespace ro {

struct Interval {
  double lo = 0.0, hi = 0.0;
  bool overlaps(const Interval& o) const { return lo <= o.hi && o.lo <= hi; }
};

// Attribute weights (renormalised in perspective) and window depth at (sx, sy), unsnapped.
struct SamplePoint {
  glm::dvec3 weights;
  double z = 0.0;
};
SamplePoint sample_at(const GeometryTriangle& t, double sx, double sy);

// The depth format's minimum resolvable difference r for t (Vulkan's "Depth Bias": 2^(e - n)
// for a float format, e the exponent of the largest |z| of the primitive, n its mantissa bits).
double depth_r(const GeometryTriangle& t, const RuleParameters& p);
// Window depth at the sample under any snapping, widened by depth_r_units of r.
Interval depth_interval(const GeometryTriangle& t, double sx, double sy, const RuleParameters& p);

// The texels (S, T ranges) the test may sample at the sample: the texture coordinate under any
// snapping, within 2^-subtexel_bits texel of a boundary. Empty (lo > hi) without a texture.
struct TexelRange {
  int s_lo = 0, s_hi = -1, t_lo = 0, t_hi = -1;
  bool holds(std::int64_t texel, int width) const {
    const std::int64_t s = texel % width, t = texel / width;
    return s >= s_lo && s <= s_hi && t >= t_lo && t <= t_hi;
  }
  // Texels beyond the range (the larger axis), for the wrong-texel figure.
  double beyond(std::int64_t texel, int width) const;
};
TexelRange texel_range(const GeometryTriangle& t, double sx, double sy, const RuleParameters& p);

// The 8-bit colour range each channel may take at the sample in `mode`, given the texel the
// test sampled (index, or -1 for a white one): either nearest 8-bit value of any colour the
// winner's attributes give under snapping.
using ByteRange = std::array<std::array<int, 2>, 3>;
ByteRange colour_range(const GeometryTriangle& t, Mode mode, std::int64_t texel, double sx, double sy, const RuleParameters& p);

}  // namespace ro
