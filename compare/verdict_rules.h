// The rule sets a verdict is taken under (`raster compare --rules NAME`), kept as data: one
// entry per rule with its class, what it decides, its parameters and where it comes from
// (docs/verdicts.md explains each with an example). Another rule set (GL's, a house rule) is
// one more table here.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace ro {

enum class RuleId : int {
  contract_exact,         // contract: any difference
  coverage_snapping,      // allowed: the sample's coverage flips under some allowed snapping
  coverage_outside,       // error: the test's triangle cannot cover the sample under any snapping
  coverage_missed,        // error: a triangle covers the sample under every snapping, the test shows none
  coverage_hole,          // error: a sample inside two triangles sharing an edge, covered by neither
  visibility_depth_tie,   // allowed: the candidates' depths overlap within the depth precision
  visibility_depth_order, // error: the test's winner is clearly behind a triangle that covers the sample
  visibility_unknown,     // error: the test's id names no triangle of the frame
  shading_precision,      // allowed: within the interpolation and conversion precision
  shading_beyond,         // error: beyond it
  texel_subtexel,         // allowed: the coordinate is within the sub-texel precision of that texel
  texel_wrong,            // error: a texel no allowed coordinate reaches
  line_deviation,         // allowed: within the Bresenham relaxation of a diamond-exit line
  line_stray,             // error: a line pixel no outline can produce
  line_missing,           // error: an outline pixel with no test pixel within one unit
  perspective_near_plane, // allowed: a triangle within float32 rounding behind the near plane, drawn
};
inline constexpr int RULE_COUNT = 16;

struct Rule {
  RuleId id;
  const char* name;     // as reports print it
  const char* cls;      // the compare class it judges ("coverage", "visibility", ...)
  bool allows;          // true: an allowed difference; false: an error
  const char* decides;  // one line: when it applies
  const char* figure;   // what its figure measures
  const char* source;   // the specification section (or DESIGN.md's) it comes from
};

const Rule& rule(RuleId id);
const std::vector<Rule>& all_rules();

// The test's own parameters, as the rules read them (DESIGN.md, "Verdicts").
struct RuleParameters {
  int subpixel_bits = 8;        // the snapping grid: subPixelPrecisionBits, N of cpu:fixedN, 8 for exec:
  int subtexel_bits = 8;        // subTexelPrecisionBits (lavapipe 8; Vulkan's minimum 4)
  int depth_mantissa_bits = 23; // D32_SFLOAT: the depth format's precision
  double viewport_ulps = 2.0;   // float32 rounding of the fixed-function viewport transform, per coordinate
  double depth_r_units = 2.0;   // depth interpolation and storage: this many of the format's r
  double cut_relative = 0x1p-18;  // a near-plane cut point's float32 clip: relative to its magnitude
  double near_relative = 0x1p-20; // the near-plane test's float32 rounding: relative distance behind it
  double divide_r_units = 1.0;    // perspective: the divide z_c / w_c rounds once more (units of r)
};

enum class RuleSet { contract, vulkan };
inline constexpr std::string_view RULE_SET_NAMES[2] = {"contract", "vulkan"};
// "contract" or "vulkan"; throws InputError naming `what` otherwise.
RuleSet parse_rule_set(const std::string& what, const std::string& name);
// The rules a set uses, for docs and --help.
std::vector<RuleId> rules_of(RuleSet set);

}  // namespace ro
