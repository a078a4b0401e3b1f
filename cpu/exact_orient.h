// Exact sign of an edge function on double inputs (the `exact` numeric variant): a floating
// filter with Shewchuk's error bound decides almost every case, and the rest are computed in
// exact rationals with GMP (docs/decisions.md says why GMP).
#pragma once
#include <gmpxx.h>

#include <cmath>

namespace ro {

struct OrientResult {
  int sign;       // of (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x), exactly
  double approx;  // the same in double arithmetic (for interpolation weights)
};

// Inputs are float32 window coordinates or pixel centres, exact in double; no overflow or
// underflow is possible for them, the condition of the bound.
inline OrientResult exact_orient(double ax, double ay, double bx, double by, double px, double py) {
  const double l = (bx - ax) * (py - ay), r = (by - ay) * (px - ax);
  const double approx = l - r;
  // Shewchuk's ccwerrboundA, (3 + 16 eps) eps with eps = 2^-53: |approx - exact| <= bound.
  const double bound = 3.3306690738754716e-16 * (std::fabs(l) + std::fabs(r));
  if (approx > bound) return {1, approx};
  if (-approx > bound) return {-1, approx};
  const mpq_class e = (mpq_class(bx) - mpq_class(ax)) * (mpq_class(py) - mpq_class(ay)) -
                      (mpq_class(by) - mpq_class(ay)) * (mpq_class(px) - mpq_class(ax));
  return {sgn(e), approx};
}

}  // namespace ro
