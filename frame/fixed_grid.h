// The fixed-point grid a frame is drawn on: window x and y snapped to multiples of 2^-bits
// pixels, inside a guard band of `band` pixels. The contract's is 8 bits and 2^21 pixels
// (raster_shared.h); the study's fixed-point variants (cpu/numeric_variant.h) draw on others,
// through the same renderers and the same frame plan, so their times compare arithmetic, not
// code paths (docs/study.md).
#pragma once
#include "raster_shared.h"

namespace ro {

struct FixedGrid {
  int bits = SUBPIXEL_BITS;
  float band = GUARD_BAND_PIXELS;

  bool is_contract() const { return bits == SUBPIXEL_BITS && band == GUARD_BAND_PIXELS; }
  int64_t one() const { return int64_t(1) << bits; }
  int64_t snap(float window_coord) const { return snap_bits(window_coord, bits); }
  i64vec2 snap(glm::vec2 w) const { return i64vec2(snap(w.x), snap(w.y)); }
  // Pixel i's centre, i + 1/2, in fixed units.
  int64_t pixel_centre(int i) const { return pixel_centre_bits(i, bits); }
  // The pixel holding fixed coordinate X (an arithmetic shift: floor for negative X too).
  int pixel_of(int64_t X) const { return int(X >> bits); }
  // Window x and y within the band (false for NaN), as inside_guard_band for the contract.
  bool inside(glm::vec3 w) const { return abs(w.x) <= band && abs(w.y) <= band; }
};

}  // namespace ro
