#include "verdict_rules.h"

#include "errors.h"

namespace ro {

const std::vector<Rule>& all_rules() {
  // Vulkan 1.3 sections by title (numbers move between revisions).
  static const std::vector<Rule> rules = {
      {RuleId::contract_exact, "contract.exact", "any", false,
       "both sides implement the numeric contract: any differing pixel", "the class", "DESIGN.md, The numeric contract"},
      {RuleId::coverage_snapping, "coverage.snapping", "coverage", true,
       "the sample is inside the triangle under one allowed snapping of its vertices and outside under another",
       "the sample's distance from the edge that decides it, in subpixels",
       "Vulkan 1.3, Rasterization > Basic Polygon Rasterization; Limits: subPixelPrecisionBits"},
      {RuleId::coverage_outside, "coverage.outside", "coverage", false,
       "the test's triangle covers a sample that is outside it under every allowed snapping",
       "how far outside, in subpixels", "Vulkan 1.3, Rasterization > Basic Polygon Rasterization"},
      {RuleId::coverage_missed, "coverage.missed", "coverage", false,
       "a triangle covers the sample under every allowed snapping (depth inside [0,1)), the test shows nothing",
       "how far inside, in subpixels", "Vulkan 1.3, Rasterization > Basic Polygon Rasterization"},
      {RuleId::coverage_hole, "coverage.hole", "coverage", false,
       "the sample lies inside two triangles sharing an edge (under every snapping), the test covers neither",
       "how far inside the pair's outer edges, in subpixels",
       "Vulkan 1.3, Rasterization > Basic Polygon Rasterization (a sample on a shared edge: exactly one covers it)"},
      {RuleId::visibility_depth_tie, "visibility.depth-tie", "visibility", true,
       "both winners cover the sample and their depths overlap within the snapping and depth precision",
       "the depth gap in units of the format's r (negative: overlap)",
       "Vulkan 1.3, Fragment Operations > Depth Test; Rasterization > Depth Bias (r)"},
      {RuleId::visibility_depth_order, "visibility.depth-order", "visibility", false,
       "the test's winner is farther, beyond the precision, than a triangle that covers the sample under every snapping",
       "the depth gap in units of r", "Vulkan 1.3, Fragment Operations > Depth Test"},
      {RuleId::visibility_unknown, "visibility.unknown-winner", "visibility", false,
       "the test's id names no drawable triangle of the frame", "the id", "DESIGN.md, Backends (the id buffer)"},
      {RuleId::shading_precision, "shading.precision", "shading", true,
       "each channel within the colour the winner's attributes give under any allowed snapping, converted to 8 bits "
       "by either nearest value",
       "the allowed range's width in LSB",
       "Vulkan 1.3, Fixed-Point Data Conversions (either of the two nearest); Rasterization > Barycentric Interpolation"},
      {RuleId::shading_beyond, "shading.beyond", "shading", false, "a channel outside that range",
       "LSB beyond the range", "Vulkan 1.3, Fixed-Point Data Conversions"},
      {RuleId::texel_subtexel, "texel.subtexel", "texel", true,
       "the test's texel is reached by the texture coordinate under some snapping, within 2^-subTexelPrecisionBits of a texel boundary",
       "the coordinate's distance from the nearest boundary, in texels",
       "Vulkan 1.3, Textures > Unnormalized Texel Coordinate Operations; Limits: subTexelPrecisionBits"},
      {RuleId::texel_wrong, "texel.wrong", "texel", false, "a texel no allowed coordinate reaches",
       "texels beyond the allowed range", "Vulkan 1.3, Textures > Unnormalized Texel Coordinate Operations"},
      {RuleId::line_deviation, "line.deviation", "line", true,
       "a pixel within one unit (minor axis) of the diamond-exit line of an outline, or a missing pixel with a test "
       "line pixel within one unit",
       "the minor-axis distance from the nearest outline, in pixels",
       "VK_EXT_line_rasterization, Bresenham Line Segment Rasterization (its allowed deviations)"},
      {RuleId::line_stray, "line.stray", "line", false, "a lit pixel more than one unit from every outline's diamond-exit pixels",
       "the minor-axis distance from the nearest outline, in pixels", "VK_EXT_line_rasterization, Bresenham Line Segment Rasterization"},
      {RuleId::line_missing, "line.missing", "line", false,
       "an outline pixel of the reference with no test line pixel within one unit", "1 (pixels)",
       "VK_EXT_line_rasterization, Bresenham Line Segment Rasterization"},
      {RuleId::perspective_near_plane, "perspective.near-plane", "coverage", true,
       "the test's winner lies wholly behind the near plane, but within near_relative of it: float32 clip "
       "coordinates put it on either side",
       "how far behind, relative to near", "Vulkan 1.3, Vertex Post-Processing > Primitive Clipping (0 <= z_c <= w_c)"},
  };
  return rules;
}

const Rule& rule(RuleId id) { return all_rules()[size_t(id)]; }

RuleSet parse_rule_set(const std::string& what, const std::string& name) {
  if (name == "contract") return RuleSet::contract;
  if (name == "vulkan") return RuleSet::vulkan;
  input_error(what, "unknown rule set '" + name + "' (contract, vulkan; compare also takes none)");
}

std::vector<RuleId> rules_of(RuleSet set) {
  if (set == RuleSet::contract) return {RuleId::contract_exact};
  std::vector<RuleId> ids;
  for (const Rule& r : all_rules())
    if (r.id != RuleId::contract_exact) ids.push_back(r.id);
  return ids;
}

}  // namespace ro
