#include "numeric_variant.h"

#include <algorithm>
#include <cmath>

#include "errors.h"

namespace ro {

float NumericVariant::guard_band_pixels() const {
  if (subpixel_bits == 8) return 2097152.0f;                        // the contract's 2^21
  return std::min(2097152.0f, std::ldexp(1.0f, 29 - subpixel_bits));  // 2^25 -> 2^21; 2^17; 2^13
}

std::string NumericVariant::size_problem(int width, int height) const {
  if (kind != NumericKind::fixed && kind != NumericKind::fixed_i32) return "";
  const float band = guard_band_pixels();
  if (float(width) <= band && float(height) <= band) return "";
  return name + " draws within a guard band of " + std::to_string(int(band)) + " pixels, smaller than the " +
         std::to_string(width) + "x" + std::to_string(height) + " frame";
}

void NumericVariant::check_size(int width, int height) const {
  const std::string problem = size_problem(width, height);
  if (!problem.empty()) input_error("--numeric", problem + "; use a smaller size or fewer subpixel bits");
}

std::string NumericVariant::frame_problem(const Scene& scene) const {
  if (const std::string problem = size_problem(scene.width, scene.height); !problem.empty()) return problem;
  return "";
}

void NumericVariant::check_frame(const Scene& scene) const {
  const std::string problem = frame_problem(scene);
  if (!problem.empty()) input_error("--numeric", problem);
}

const std::vector<NumericVariant>& numeric_variants() {
  static const std::vector<NumericVariant> all = {
      {"fixed4", NumericKind::fixed, 4},       {"fixed8", NumericKind::fixed, 8},
      {"fixed12", NumericKind::fixed, 12},     {"fixed16", NumericKind::fixed, 16},
      {"fixed4-i32", NumericKind::fixed_i32, 4}, {"float32", NumericKind::float32, 0},
      {"float32-incremental", NumericKind::float32_incremental, 0},
      {"float64", NumericKind::float64, 0},    {"homogeneous", NumericKind::homogeneous, 0},
      {"exact", NumericKind::exact, 0}};
  return all;
}

std::optional<NumericVariant> parse_numeric(std::string_view name) {
  for (const NumericVariant& v : numeric_variants())
    if (v.name == name) return v;
  return std::nullopt;
}

std::string numeric_names() {
  std::string s;
  for (const NumericVariant& v : numeric_variants()) s += (s.empty() ? "" : ", ") + v.name;
  return s;
}

}  // namespace ro
