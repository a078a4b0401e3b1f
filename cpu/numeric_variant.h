// The numeric variants of the error-against-run-time study (DESIGN.md, "Numeric variants";
// docs/study.md): how coverage is decided. The contract is fixed8; the others trade exactness or
// range for speed, and `exact` is the ground truth they are measured against.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fixed_grid.h"
#include "scene.h"

namespace ro {

enum class NumericKind {
  fixed,                // N subpixel bits, int64 edge functions stepped incrementally (exact)
  fixed_i32,            // 4 subpixel bits, 32-bit edge functions with defined wrap-around
  float32,              // float32 edge functions evaluated directly on unsnapped coordinates
  float32_incremental,  // float32 edge functions stepped by additions (the seed's method)
  float64,              // float64 edge functions evaluated directly
  homogeneous,          // float32 2D homogeneous edge functions from x w, y w, w (no clip, no divide)
  exact,                // exact signs on the unsnapped float32 coordinates (cpu only)
};

struct NumericVariant {
  std::string name;
  NumericKind kind = NumericKind::fixed;
  int subpixel_bits = 8;  // fixed kinds
  // Guard band in pixels for the fixed kinds: snapped |X|, |Y| <= 2^29 fixed units, as the
  // contract's, so with sample positions below 2^(14+N) <= 2^30 differences stay below 2^31,
  // products below 2^62, edge functions below 2^63, and a clipped polygon's twice-area (at most
  // the band square's, 2 (2^30)^2) at 2^61: 2^21 pixels up to N = 8, then 2^17 and 2^13.
  float guard_band_pixels() const;
  // Why a width x height frame cannot be drawn in this variant (it reaches beyond the guard
  // band; fixed16: 8192 pixels), "" when it can. check_size throws it as an InputError.
  std::string size_problem(int width, int height) const;
  void check_size(int width, int height) const;
  // size_problem, or why the variant cannot draw the scene's camera: perspective frames are drawn
  // by the fixed kinds only (the production renderer on their grid; docs/perspective.md).
  std::string frame_problem(const Scene& scene) const;
  void check_frame(const Scene& scene) const;  // frame_problem as an InputError
  bool is_contract() const { return kind == NumericKind::fixed && subpixel_bits == 8; }
  // The fixed kinds' grid: subpixel_bits and guard_band_pixels (frame/fixed_grid.h).
  FixedGrid grid() const { return {subpixel_bits, guard_band_pixels()}; }
};

// Every variant, in the study's order.
const std::vector<NumericVariant>& numeric_variants();
std::optional<NumericVariant> parse_numeric(std::string_view name);
// "fixed4, fixed8, ..." for messages and --help.
std::string numeric_names();

}  // namespace ro
