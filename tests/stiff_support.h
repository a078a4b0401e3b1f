// Helpers of the stiff-set tests (docs/numerics.md, "Stiff and extreme cases"): the scenes, the vertex stage's window
// coordinates, and an exact coverage written here from DESIGN.md's text (not the renderer's
// functions), so each expected value is computed independently of what it checks.
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "renderer.h"
#include "scene.h"
#include "test_support.h"
#include "transforms.h"
#include "vertex_stage.h"

namespace ro::stiff {

inline Scene stiff_scene(const std::string& file) { return load_scene_file(test::asset("scenes/stiff/" + file)); }

// Window coordinates of object `k`'s vertices as the renderer's vertex stage computes them.
inline std::vector<glm::vec3> vertex_stage_windows(const LoadedScene& s, size_t k = 0, float angle = 0.0f) {
  const FrameTransforms f = frame_transforms(s.scene);
  const LoadedObject& o = s.objects[k];
  const ObjectTransforms t = object_transforms(o.desc, angle, f, s.scene.light);
  std::vector<glm::vec3> out;
  for (const WindowVertex& v : run_vertex_stage(*o.mesh, t, o.desc.diffuse, s.scene.light)) out.push_back(v.window);
  return out;
}

// Round half to even, written out: the integer nearest v, the even one on an exact .5.
inline int64_t round_half_even(double v) {
  const double f = std::floor(v), d = v - f;
  const int64_t i = int64_t(f);
  if (d > 0.5) return i + 1;
  if (d < 0.5) return i;
  return (i % 2 == 0) ? i : i + 1;
}

struct Fixed {
  int64_t x, y;
};
inline Fixed snap8(double x, double y) { return {round_half_even(x * 256.0), round_half_even(y * 256.0)}; }

inline __int128 twice_area(Fixed a, Fixed b, Fixed c) {
  return __int128(b.x - a.x) * (c.y - a.y) - __int128(b.y - a.y) * (c.x - a.x);
}

// DESIGN.md: a sample is inside when every edge function is positive, or zero on a left edge
// (b.y < a.y) or a top edge (b.y == a.y and b.x < a.x), counter-clockwise in the y-up frame.
inline bool inside_edge(Fixed a, Fixed b, int64_t sx, int64_t sy) {
  const __int128 e = __int128(b.x - a.x) * (sy - a.y) - __int128(b.y - a.y) * (sx - a.x);
  return e > 0 || (e == 0 && (b.y < a.y || (b.y == a.y && b.x < a.x)));
}
inline bool covers(Fixed a, Fixed b, Fixed c, int px, int py) {
  const int64_t sx = int64_t(px) * 256 + 128, sy = int64_t(py) * 256 + 128;  // pixel centre
  return inside_edge(a, b, sx, sy) && inside_edge(b, c, sx, sy) && inside_edge(c, a, sx, sy);
}

// The exact coverage of a flat mesh: per pixel, how many front-facing triangles cover its
// centre and the first of them (the winner when all depths tie); degenerate = zero snapped area.
struct ExactCoverage {
  int width = 0, height = 0;
  std::vector<int> count;
  std::vector<std::uint32_t> first;
  size_t degenerate = 0, back_facing = 0;
};

inline ExactCoverage exact_coverage(const std::vector<glm::dvec2>& window, const Mesh& mesh, int width, int height) {
  ExactCoverage c{width, height, std::vector<int>(size_t(width) * size_t(height), 0),
                  std::vector<std::uint32_t>(size_t(width) * size_t(height), ID_NONE), 0, 0};
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const glm::uvec3 tri = mesh.triangles[t];
    const Fixed v[3] = {snap8(window[tri.x].x, window[tri.x].y), snap8(window[tri.y].x, window[tri.y].y),
                        snap8(window[tri.z].x, window[tri.z].y)};
    const __int128 area = twice_area(v[0], v[1], v[2]);
    if (area == 0) { ++c.degenerate; continue; }
    if (area < 0) { ++c.back_facing; continue; }
    // Pixel range holding every centre the triangle can cover, clamped to the window.
    const int64_t lo_x = std::min({v[0].x, v[1].x, v[2].x}), hi_x = std::max({v[0].x, v[1].x, v[2].x});
    const int64_t lo_y = std::min({v[0].y, v[1].y, v[2].y}), hi_y = std::max({v[0].y, v[1].y, v[2].y});
    const int x0 = int(std::max<int64_t>(0, lo_x / 256 - 1)), x1 = int(std::min<int64_t>(width - 1, hi_x / 256 + 1));
    const int y0 = int(std::max<int64_t>(0, lo_y / 256 - 1)), y1 = int(std::min<int64_t>(height - 1, hi_y / 256 + 1));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (covers(v[0], v[1], v[2], x, y)) {
          const size_t i = size_t(y) * size_t(width) + size_t(x);
          if (c.count[i]++ == 0) c.first[i] = std::uint32_t(t);
        }
  }
  return c;
}

inline std::vector<glm::dvec2> as_double(const std::vector<glm::vec3>& w) {
  std::vector<glm::dvec2> out;
  for (const glm::vec3& p : w) out.emplace_back(double(p.x), double(p.y));
  return out;
}

// The 64x64 exact scenes map model (x, y) to window (x*64 + 32, y*64 + 32), exactly.
inline std::vector<glm::dvec2> exact_windows_64(const Mesh& mesh) {
  std::vector<glm::dvec2> out;
  for (const glm::vec3& p : mesh.positions) out.emplace_back(double(p.x) * 64.0 + 32.0, double(p.y) * 64.0 + 32.0);
  return out;
}

}  // namespace ro::stiff
