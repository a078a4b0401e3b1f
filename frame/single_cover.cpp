#include "single_cover.h"

#include <map>
#include <vector>

#include "raster_shared.h"

namespace ro {
namespace {

// 0 for directions at angles [0, pi), 1 for [pi, 2 pi).
int half_turn(i64vec2 d) { return (d.y < 0 || (d.y == 0 && d.x < 0)) ? 1 : 0; }

int64_t cross(i64vec2 a, i64vec2 b) { return a.x * b.y - a.y * b.x; }

}  // namespace

std::string fronts_cover_once(const Mesh& mesh, const glm::mat4& m, const FixedGrid& grid) {
  const MeshShape& shape = mesh.shape;
  if (!shape.analysed) return "the mesh's shape was not analysed";
  // The snapped positions, as triangle setup computes them (equal positions, equal results).
  std::vector<i64vec2> s(shape.welded_count);
  std::vector<bool> seen(shape.welded_count, false);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const std::uint32_t w = shape.welded[i];
    if (seen[w]) continue;
    seen[w] = true;
    const glm::vec3 p = transform_point(m, mesh.positions[i]);
    if (!finite_xy(p) || !grid.inside(p)) return "a vertex is beyond the guard band";
    s[w] = grid.snap(glm::vec2(p));
  }
  // The boundary chain of the front-facing triangles: +1 for a -> b with a < b, -1 for b -> a.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> chain;
  bool any_front = false;
  for (const glm::uvec3& t : mesh.triangles) {
    const std::uint32_t v[3] = {shape.welded[t.x], shape.welded[t.y], shape.welded[t.z]};
    if (edge_function(s[v[0]], s[v[1]], s[v[2]]) <= 0) continue;  // culled: back-facing or degenerate
    any_front = true;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = v[k], b = v[(k + 1) % 3];
      if (a < b) ++chain[{a, b}];
      else --chain[{b, a}];
    }
  }
  if (!any_front) return "";
  std::map<std::uint32_t, std::uint32_t> next;
  for (const auto& [edge, net] : chain) {
    if (net == 0) continue;
    if (net != 1 && net != -1) return "an edge is on the boundary more than once";
    const std::uint32_t from = net > 0 ? edge.first : edge.second, to = net > 0 ? edge.second : edge.first;
    if (!next.emplace(from, to).second) return "the boundary branches at a vertex";
  }
  // One loop through every boundary edge, turning left (or straight on) at every corner, once round.
  const std::uint32_t start = next.begin()->first;
  std::uint32_t v = start;
  size_t steps = 0;
  int revolutions = 0;
  do {
    auto here = next.find(v);
    if (here == next.end()) return "the boundary is not closed";
    auto there = next.find(here->second);
    if (there == next.end()) return "the boundary is not closed";
    const i64vec2 d0 = s[here->second] - s[v], d1 = s[there->second] - s[here->second];
    if ((d0.x == 0 && d0.y == 0) || (d1.x == 0 && d1.y == 0)) return "a boundary edge snapped to a point";
    const int64_t turn = cross(d0, d1);
    if (turn < 0 || (turn == 0 && d0.x * d1.x + d0.y * d1.y < 0)) return "the boundary is not convex";
    if (half_turn(d0) == 1 && half_turn(d1) == 0) ++revolutions;
    v = here->second;
    if (++steps > next.size()) return "the boundary is not one loop";
  } while (v != start);
  if (steps != next.size()) return "the boundary is more than one loop";
  if (revolutions != 1) return "the boundary winds more than once";
  return "";
}

}  // namespace ro
