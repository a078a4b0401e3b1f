#include "watertight.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "exact_orient.h"
#include "triangle_setup.h"
#include "transforms.h"
#include "variant_coverage.h"
#include "vertex_stage.h"

namespace ro {
namespace {

using Position = std::tuple<float, float, float>;
using EdgeKey = std::pair<Position, Position>;

Position key(const glm::vec3& p) { return {p.x, p.y, p.z}; }

// The exact sign of a triangle's twice-area in window coordinates: > 0 faces the camera.
int orient_sign_exact(const glm::vec3 w[3]) { return exact_orient(w[0].x, w[0].y, w[1].x, w[1].y, w[2].x, w[2].y).sign; }

int orient(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) { return exact_orient(a.x, a.y, b.x, b.y, p.x, p.y).sign; }

// The variant's own geometry: the snapped vertices for the fixed kinds (round-even(x 2^N) 2^-N,
// exact in float), the window coordinates for the others. Holes and double hits are judged
// against it, so a fixed variant is not blamed for snapping moving a triangle's other edges.
void variant_geometry(const NumericVariant& v, const glm::vec3 w[3], glm::dvec2 out[3]) {
  const bool fixed = v.kind == NumericKind::fixed || v.kind == NumericKind::fixed_i32;
  const float scale = std::ldexp(1.0f, v.subpixel_bits);
  for (int k = 0; k < 3; ++k)
    out[k] = fixed ? glm::dvec2(std::nearbyint(w[k].x * scale) / scale, std::nearbyint(w[k].y * scale) / scale)
                   : glm::dvec2(w[k]);
}

bool strictly_inside(const glm::dvec2 t[3], glm::dvec2 p) {
  return orient(t[0], t[1], p) > 0 && orient(t[1], t[2], p) > 0 && orient(t[2], t[0], p) > 0;
}

// p on segment a-b, not at an end (exactly).
bool on_open_segment(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
  if (orient(a, b, p) != 0 || a == b) return false;
  return a.x != b.x ? (p.x > std::min(a.x, b.x) && p.x < std::max(a.x, b.x)) : (p.y > std::min(a.y, b.y) && p.y < std::max(a.y, b.y));
}

// Calls visit(x, y) for the pixels within a pixel of segment a-b that lie on the target: one
// column (or row) of three pixels per step along the major axis. The segment is first cut to the
// target (with a pixel to spare), so edges reaching far beyond it cost only the screen's width.
template <class Visit>
void pixels_along(glm::dvec2 a, glm::dvec2 b, int width, int height, Visit&& visit) {
  const glm::dvec2 d = b - a;
  double t0 = 0.0, t1 = 1.0;  // Liang-Barsky against [-1, width + 1] x [-1, height + 1]
  const double p[4] = {-d.x, d.x, -d.y, d.y}, q[4] = {a.x + 1.0, width + 1.0 - a.x, a.y + 1.0, height + 1.0 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  if (t0 > t1) return;
  const glm::dvec2 s = a + d * t0, e = a + d * t1;
  const bool x_major = std::fabs(d.x) >= std::fabs(d.y);
  const double from = x_major ? std::min(s.x, e.x) : std::min(s.y, e.y);
  const double to = x_major ? std::max(s.x, e.x) : std::max(s.y, e.y);
  for (int m = int(std::floor(from)); m <= int(std::floor(to)); ++m) {
    const double c = m + 0.5;
    const double major_d = x_major ? d.x : d.y;
    const double minor = major_d == 0.0 ? (x_major ? s.y : s.x)
                                        : (x_major ? a.y + d.y * (c - a.x) / d.x : a.x + d.x * (c - a.y) / d.y);
    for (int k = int(std::floor(minor)) - 1; k <= int(std::floor(minor)) + 1; ++k) {
      const int x = x_major ? m : k, y = x_major ? k : m;
      if (x >= 0 && y >= 0 && x < width && y < height) visit(x, y);
    }
  }
}

// Perspective (the fixed kinds, the only ones that draw it; docs/perspective.md): a triangle as
// the production renderer draws it, its polygon after the near clip, the divide and the band clip,
// snapped to the variant's grid, and its fan parts, whose integer edge tests decide the hits.
struct PerspectiveShape {
  ClippedSetup parts;
  std::vector<glm::dvec2> polygon;  // snapped, in pixels
};

bool perspective_shape(const glm::vec4 h[3], float near, const FixedGrid& grid, int width, int height,
                       PerspectiveShape& out) {
  bool near_clipped, band_clipped;
  if (setup_perspective(h[0], h[1], h[2], near, width, height, out.parts, near_clipped, band_clipped, grid) != Cull::kept)
    return false;
  const PerspectiveClip p = clip_perspective(h[0], h[1], h[2], near, grid.band, grid.bits);
  out.polygon.clear();
  for (int i = 0; i < p.c.n; ++i) out.polygon.push_back(glm::dvec2(p.c.p[i]) / double(grid.one()));
  return true;
}

// Strictly inside a counter-clockwise convex polygon (repeated vertices skipped).
bool strictly_inside(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
  for (size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    if (a != b && orient(a, b, p) <= 0) return false;
  }
  return true;
}

bool covers(const ClippedSetup& s, int x, int y) {
  for (int k = 0; k < s.count; ++k) {
    const TriangleSetup& t = s.part[size_t(k)];
    if (edge_at(t, 0, x, y) >= t.bias[0] && edge_at(t, 1, x, y) >= t.bias[1] && edge_at(t, 2, x, y) >= t.bias[2]) return true;
  }
  return false;
}

WatertightCounts count_cracks_perspective(const LoadedScene& loaded, float angle_deg, const NumericVariant& variant,
                                          const FrameTransforms& frame) {
  const Scene& scene = loaded.scene;
  const FixedGrid grid = variant.grid();
  WatertightCounts counts;
  for (const LoadedObject& object : loaded.objects) {
    const Mesh& mesh = *object.mesh;
    const ObjectTransforms t = object_transforms(object.desc, angle_deg, frame, scene.light);
    const std::vector<WindowVertex> v = run_vertex_stage(mesh, t, object.desc.diffuse, scene.light, false, false);
    auto h = [&](std::uint32_t vertex) { return glm::vec4(v[vertex].window, clip_w(t.model_to_window, mesh.positions[vertex])); };
    std::map<EdgeKey, std::vector<std::uint32_t>> edges;
    for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i)
      for (int e = 0; e < 3; ++e)
        edges[std::minmax(key(mesh.positions[mesh.triangles[i][e]]), key(mesh.positions[mesh.triangles[i][(e + 1) % 3]]))]
            .push_back(i);
    PerspectiveShape s1, s2;
    for (const auto& [edge, tris] : edges) {
      if (tris.size() != 2) continue;
      const glm::uvec3 t1 = mesh.triangles[tris[0]], t2 = mesh.triangles[tris[1]];
      const glm::vec4 h1[3] = {h(t1.x), h(t1.y), h(t1.z)}, h2[3] = {h(t2.x), h(t2.y), h(t2.z)};
      // Both kept (front-facing on their snapped polygons): a silhouette edge is no crack.
      if (!perspective_shape(h1, frame.near, grid, scene.width, scene.height, s1) ||
          !perspective_shape(h2, frame.near, grid, scene.width, scene.height, s2))
        continue;
      std::uint32_t ends[2];
      int n = 0;
      for (int k = 0; k < 3 && n < 2; ++k)
        if (key(mesh.positions[t1[k]]) == edge.first || key(mesh.positions[t1[k]]) == edge.second) ends[n++] = t1[k];
      ClipVertex a, b;  // the shared edge's visible part, as both polygons cut it
      if (n < 2 || !clip_segment_perspective(h(ends[0]), h(ends[1]), frame.near, grid.band, a, b)) continue;
      ++counts.shared_edges;
      const glm::dvec2 e0 = glm::dvec2(grid.snap(glm::vec2(a.x, a.y))) / double(grid.one());
      const glm::dvec2 e1 = glm::dvec2(grid.snap(glm::vec2(b.x, b.y))) / double(grid.one());
      pixels_along(glm::dvec2(a.x, a.y), glm::dvec2(b.x, b.y), scene.width, scene.height, [&](int x, int y) {
        const glm::dvec2 c(x + 0.5, y + 0.5);
        const bool in_union = strictly_inside(s1.polygon, c) || strictly_inside(s2.polygon, c) || on_open_segment(e0, e1, c);
        const int hits = int(covers(s1.parts, x, y)) + int(covers(s2.parts, x, y));
        counts.holes += in_union && hits == 0;
        counts.double_hits += hits == 2;
      });
    }
  }
  return counts;
}

}  // namespace

bool cracks_counted(const NumericVariant& variant, const Scene& scene) {
  return scene.camera.projection == Projection::orthographic || variant.kind == NumericKind::fixed;
}

WatertightCounts count_cracks(const LoadedScene& loaded, float angle_deg, const NumericVariant& variant) {
  const Scene& scene = loaded.scene;
  const FrameTransforms frame = frame_transforms(scene);
  if (frame.perspective) return count_cracks_perspective(loaded, angle_deg, variant, frame);
  WatertightCounts counts;
  for (const LoadedObject& object : loaded.objects) {
    const Mesh& mesh = *object.mesh;
    const ObjectTransforms t = object_transforms(object.desc, angle_deg, frame, scene.light);
    const std::vector<WindowVertex> v = run_vertex_stage(mesh, t, object.desc.diffuse, scene.light);
    std::map<EdgeKey, std::vector<std::uint32_t>> edges;
    for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i)
      for (int e = 0; e < 3; ++e) {
        const Position a = key(mesh.positions[mesh.triangles[i][e]]), b = key(mesh.positions[mesh.triangles[i][(e + 1) % 3]]);
        edges[std::minmax(a, b)].push_back(i);
      }
    auto window = [&](std::uint32_t i, glm::vec3 out[3]) {
      for (int k = 0; k < 3; ++k) out[k] = v[mesh.triangles[i][k]].window;
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(out[k].x) || !std::isfinite(out[k].y)) return false;
      return true;
    };
    for (const auto& [edge, tris] : edges) {
      if (tris.size() != 2) continue;
      glm::vec3 w1[3], w2[3];
      if (!window(tris[0], w1) || !window(tris[1], w2)) continue;
      // Both must face the camera, exactly: a silhouette edge (one neighbour culled) is no crack.
      const int a1 = orient_sign_exact(w1), a2 = orient_sign_exact(w2);
      if (a1 <= 0 || a2 <= 0) continue;
      glm::dvec2 ends[2];
      int n = 0;
      for (int k = 0; k < 3 && n < 2; ++k)
        if (key(mesh.positions[mesh.triangles[tris[0]][k]]) == edge.first || key(mesh.positions[mesh.triangles[tris[0]][k]]) == edge.second)
          ends[n++] = glm::dvec2(w1[k]);
      // The union, open at its outer edges (their centres belong to other neighbours) and closed
      // along the shared edge (each of its centres belongs to exactly one of the two).
      glm::dvec2 g1[3], g2[3], e0(0.0), e1(0.0);
      variant_geometry(variant, w1, g1);
      variant_geometry(variant, w2, g2);
      // A triangle that the variant's snapping collapses (or flips) covers nothing and has no
      // union with its neighbour to crack: its centres fall to the triangles on either side.
      if (orient(g1[0], g1[1], g1[2]) <= 0 || orient(g2[0], g2[1], g2[2]) <= 0) continue;
      ++counts.shared_edges;
      for (int k = 0; k < 3; ++k)
        if (glm::dvec2(w1[k]) == ends[0]) e0 = g1[k];
        else if (glm::dvec2(w1[k]) == ends[1]) e1 = g1[k];
      pixels_along(ends[0], ends[1], scene.width, scene.height, [&](int x, int y) {
        const glm::dvec2 c(x + 0.5, y + 0.5);
        const bool in_union = strictly_inside(g1, c) || strictly_inside(g2, c) || on_open_segment(e0, e1, c);
        const int hits = int(variant_covers(variant, w1, scene.width, scene.height, x, y)) +
                         int(variant_covers(variant, w2, scene.width, scene.height, x, y));
        counts.holes += in_union && hits == 0;
        counts.double_hits += hits == 2;
      });
    }
  }
  return counts;
}

}  // namespace ro
