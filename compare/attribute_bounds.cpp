#include "attribute_bounds.h"

#include <algorithm>
#include <cmath>

#include "snap_cover.h"

namespace ro {
namespace {

// Float32 interpolation and modulation round each value by a few ulps of 1 (house allowance,
// docs/verdicts.md): 2^-16 covers them with room.
constexpr double FLOAT_SLACK = 0x1p-16;
// Texture coordinates in [0, 1] interpolated in float32: 16 ulps of 1.
constexpr double UV_SLACK = 0x1p-20;

// The largest change of f over the corners of the d-square around (sx, sy).
template <class F>
double spread(F f, double sx, double sy, double d) {
  const double at = f(sx, sy);
  double s = 0.0;
  for (double ox : {-d, d})
    for (double oy : {-d, d}) s = std::max(s, std::fabs(f(sx + ox, sy + oy) - at));
  return s;
}

Interval widen(double value, double by) { return {value - by, value + by}; }

// The texel range along one axis for coordinate interval c of a texture `size` texels wide:
// texel_index's clamp to [0, 1], the unnormalised coordinate rounded either way to the
// 2^-bits grid (sub-texel precision), then floor. So a coordinate within 2^-bits below a
// boundary may reach the next texel; one at or above a boundary never reaches the one below.
void axis_range(Interval c, int size, int bits, int& lo, int& hi) {
  const double q = std::ldexp(1.0, -bits);
  const double a = std::floor(std::clamp(c.lo, 0.0, 1.0) * size / q) * q, b = std::ceil(std::clamp(c.hi, 0.0, 1.0) * size / q) * q;
  lo = std::clamp(int(std::floor(a)), 0, size - 1);
  hi = std::clamp(int(std::floor(b)), 0, size - 1);
}

std::array<int, 2> to_bytes(Interval c) {
  const double lo = std::clamp(c.lo - FLOAT_SLACK, 0.0, 1.0) * 255.0, hi = std::clamp(c.hi + FLOAT_SLACK, 0.0, 1.0) * 255.0;
  return {int(std::floor(lo)), int(std::ceil(hi))};  // either nearest value of each end
}

}  // namespace

SamplePoint sample_at(const GeometryTriangle& t, double sx, double sy) {
  auto e = [&](int k) {
    const glm::dvec2 a = t.p[(k + 1) % 3], b = t.p[(k + 2) % 3];
    return (b.x - a.x) * (sy - a.y) - (b.y - a.y) * (sx - a.x);
  };
  const double e0 = e(0), e1 = e(1), e2 = e(2), area = e0 + e1 + e2;
  SamplePoint s;
  if (area == 0.0) return s;
  const glm::dvec3 q = (e0 * t.q[0] + e1 * t.q[1] + e2 * t.q[2]) / area;
  s.z = glm::dot(q, t.z);
  const double sum = q.x + q.y + q.z;
  s.weights = t.perspective && sum != 0.0 ? q / sum : q;
  return s;
}

double depth_r(const GeometryTriangle& t, const RuleParameters& p) {
  double m = 0.0;
  for (int k = 0; k < 3; ++k) m = std::max(m, std::fabs(glm::dot(t.q[k], t.z)));
  if (m == 0.0) return std::ldexp(1.0, -149);
  int e = 0;
  std::frexp(m, &e);  // m = f 2^e, f in [0.5, 1): the IEEE exponent is e - 1
  return std::ldexp(1.0, e - 1 - p.depth_mantissa_bits);
}

Interval depth_interval(const GeometryTriangle& t, double sx, double sy, const RuleParameters& p) {
  const double d = snap_reach_px(t, p);
  auto z = [&](double x, double y) { return sample_at(t, x, y).z; };
  const double units = p.depth_r_units + (t.perspective ? p.divide_r_units : 0.0);
  return widen(z(sx, sy), spread(z, sx, sy, d) + units * depth_r(t, p));
}

double TexelRange::beyond(std::int64_t texel, int width) const {
  const double s = double(texel % width), t = double(texel / width);
  const double ds = s < s_lo ? s_lo - s : s > s_hi ? s - s_hi : 0.0, dt = t < t_lo ? t_lo - t : t > t_hi ? t - t_hi : 0.0;
  return std::max(ds, dt);
}

TexelRange texel_range(const GeometryTriangle& t, double sx, double sy, const RuleParameters& p) {
  TexelRange r;
  if (!t.texture) return r;
  const double d = snap_reach_px(t, p);
  auto u = [&](int axis) {
    return [&, axis](double x, double y) {
      const glm::dvec3 w = sample_at(t, x, y).weights;
      return w.x * t.uv[0][axis] + w.y * t.uv[1][axis] + w.z * t.uv[2][axis];
    };
  };
  const Interval us = widen(u(0)(sx, sy), spread(u(0), sx, sy, d) + UV_SLACK);
  const Interval ut = widen(u(1)(sx, sy), spread(u(1), sx, sy, d) + UV_SLACK);
  axis_range(us, t.texture->width, p.subtexel_bits, r.s_lo, r.s_hi);
  axis_range(ut, t.texture->height, p.subtexel_bits, r.t_lo, r.t_hi);
  return r;
}

ByteRange colour_range(const GeometryTriangle& t, Mode mode, std::int64_t texel, double sx, double sy, const RuleParameters& p) {
  const double d = snap_reach_px(t, p);
  glm::dvec3 tex(1.0);
  if (t.texture && texel >= 0 && std::size_t(texel) < std::size_t(t.texture->width) * std::size_t(t.texture->height))
    for (int c = 0; c < 3; ++c) tex[c] = t.texture->rgb[std::size_t(texel) * 3 + std::size_t(c)] / 255.0;
  ByteRange out{};
  for (int c = 0; c < 3; ++c) {
    auto gouraud = [&](double x, double y) {
      const glm::dvec3 w = sample_at(t, x, y).weights;
      return w.x * t.colour[0][c] + w.y * t.colour[1][c] + w.z * t.colour[2][c];
    };
    Interval v;
    switch (mode) {
      case Mode::depth: v = depth_interval(t, sx, sy, p); break;
      case Mode::faceted: v = widen(t.faceted[c], 0.0); break;
      case Mode::texture: v = widen(tex[c], 0.0); break;
      case Mode::texture_faceted: v = widen(tex[c] * t.faceted[c], 0.0); break;
      case Mode::smooth: v = widen(gouraud(sx, sy), spread(gouraud, sx, sy, d)); break;
      case Mode::texture_smooth:
      case Mode::multi_object: {
        const Interval g = widen(gouraud(sx, sy), spread(gouraud, sx, sy, d));
        v = {tex[c] * g.lo, tex[c] * g.hi};
        break;
      }
      case Mode::wireframe: v = {0.0, 1.0}; break;
    }
    out[size_t(c)] = to_bytes(v);
  }
  return out;
}

}  // namespace ro
