#include "verdict_input.h"

#include <algorithm>
#include <cmath>

#include "raster_shared.h"
#include "triangle_setup.h"
#include "vertex_stage.h"

namespace ro {
namespace {

// A kept triangle's outline as the cpu draws it (vk_raster_frame.cpp's add_outline, the same
// clipping): each edge's ends before snapping.
void add_outline(const glm::vec3 w[3], const glm::vec4* h, bool clipped, float near, std::int64_t winner,
                 std::uint32_t colour, bool culled, FrameGeometry& g) {
  double area2 = 0.0, edge_sum = 0.0;
  {  // unsnapped, from the window (divided) positions
    glm::dvec2 p[3];
    for (int c = 0; c < 3; ++c) p[c] = h ? glm::dvec2(h[c].x / h[c].w, h[c].y / h[c].w) : glm::dvec2(w[c].x, w[c].y);
    area2 = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x);
    for (int c = 0; c < 3; ++c) edge_sum += std::fabs(p[(c + 1) % 3].x - p[c].x) + std::fabs(p[(c + 1) % 3].y - p[c].y);
  }
  for (int e = 0; e < 3; ++e) {
    ClipVertex ca = clip_vertex(w[(e + 1) % 3], glm::vec3(0.0f)), cb = clip_vertex(w[(e + 2) % 3], glm::vec3(0.0f));
    if (h) {
      if (!clip_segment_perspective(h[(e + 1) % 3], h[(e + 2) % 3], near, GUARD_BAND_PIXELS, ca, cb)) continue;
    } else if (clipped) {
      if (!clip_segment(ca, cb)) continue;
    }
    g.segments.push_back({winner, glm::dvec2(ca.x, ca.y), glm::dvec2(cb.x, cb.y), colour, culled, area2, edge_sum, h || clipped});
  }
}

// Perspective: the near-clipped, divided polygon (unsnapped) as fan parts, each vertex with its
// source weights b / w; nothing when the whole triangle is behind the near plane.
void add_perspective_parts(GeometryTriangle base, const glm::vec4 h[3], float near, FrameGeometry& g) {
  bool near_clipped = false, finite = true;
  const ClipPolygon poly = near_clip_divided(h[0], h[1], h[2], near, near_clipped, finite);
  base.perspective = true;
  base.cut = near_clipped;
  base.z = glm::dvec3(h[0].z, h[1].z, h[2].z);
  if (poly.n == 0 && finite) {  // wholly behind: kept where it is within 2^-16 of the plane (relative)
    double margin = 0.0;
    for (int c = 0; c < 3; ++c) margin = std::max(margin, (double(near) - double(h[c].w)) / double(near));
    if (!(margin <= 0x1p-16) || !(h[0].w > 0.0f && h[1].w > 0.0f && h[2].w > 0.0f)) return;
    base.beyond_near = true, base.near_margin = margin, base.cut = false;
    for (int c = 0; c < 3; ++c) {
      base.p[c] = glm::dvec2(double(h[c].x) / h[c].w, double(h[c].y) / h[c].w);
      base.q[c] = glm::dvec3(c == 0, c == 1, c == 2) / double(h[c].w);
    }
    g.triangles.push_back(base);
    return;
  }
  for (int k = 1; k + 1 < poly.n; ++k) {
    const int corner[3] = {0, k, k + 1};
    for (int c = 0; c < 3; ++c) {
      base.p[c] = glm::dvec2(poly.v[corner[c]].x, poly.v[corner[c]].y);
      base.q[c] = glm::dvec3(poly.v[corner[c]].b);
    }
    g.triangles.push_back(base);
  }
}

}  // namespace

FrameGeometry build_frame_geometry(const LoadedScene& loaded, Mode mode, float angle_deg) {
  const Scene& scene = loaded.scene;
  FrameGeometry g;
  g.width = scene.width, g.height = scene.height, g.mode = mode, g.background = pack_rgb(scene.background);
  const FrameTransforms frame = frame_transforms(scene);
  const bool wireframe = mode == Mode::wireframe;
  TriangleSetup setup;
  ClippedSetup clipped_setup;
  for (const LoadedObject& object : loaded.objects) {
    const Mesh& mesh = *object.mesh;
    const ObjectTransforms t = object_transforms(object.desc, angle_deg, frame, scene.light);
    const std::vector<WindowVertex> v = run_vertex_stage(mesh, t, object.desc.diffuse, scene.light);
    const Texture* texture = mesh.has_uvs ? object.texture.get() : nullptr;
    const std::uint32_t colour = pack_rgb(object.desc.diffuse);
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
      const glm::uvec3 tri = mesh.triangles[k];
      const std::int64_t winner = std::int64_t(object.id) << 32 | std::int64_t(k);
      const glm::vec3 w[3] = {v[tri.x].window, v[tri.y].window, v[tri.z].window};
      glm::vec4 h[3];
      for (int c = 0; c < 3 && frame.perspective; ++c) h[c] = glm::vec4(w[c], clip_w(t.model_to_window, mesh.positions[tri[c]]));
      if (wireframe) {
        Cull cull;
        bool clipped = true;
        if (frame.perspective) {
          bool near_clipped, band_clipped;
          cull = setup_perspective(h[0], h[1], h[2], frame.near, g.width, g.height, clipped_setup, near_clipped, band_clipped);
        } else {
          cull = setup_triangle(w[0], w[1], w[2], g.width, g.height, setup);
          clipped = cull == Cull::clip;
          if (clipped) cull = setup_clipped(w[0], w[1], w[2], g.width, g.height, clipped_setup);
        }
        if (cull == Cull::kept || cull == Cull::back_facing || cull == Cull::degenerate)
          add_outline(w, frame.perspective ? h : nullptr, clipped, frame.near, winner, colour, cull != Cull::kept, g);
        continue;
      }
      if (!finite_xy(w[0]) || !finite_xy(w[1]) || !finite_xy(w[2])) continue;  // the contract rejects it; nothing to judge
      GeometryTriangle gt;
      gt.winner = winner;
      gt.texture = texture;
      for (int c = 0; c < 3; ++c) {
        gt.colour[c] = v[tri[c]].colour, gt.uv[c] = v[tri[c]].uv;
        gt.q[c] = glm::dvec3(c == 0, c == 1, c == 2);
      }
      gt.faceted = faceted_lambert(t.to_light_frame, t.light_position, object.desc.diffuse, scene.light.intensity,
                                   mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z]);
      if (frame.perspective) {
        add_perspective_parts(gt, h, frame.near, g);
        continue;
      }
      for (int c = 0; c < 3; ++c) gt.p[c] = glm::dvec2(w[c].x, w[c].y);
      gt.z = glm::dvec3(w[0].z, w[1].z, w[2].z);
      g.triangles.push_back(gt);
    }
  }
  return g;
}

}  // namespace ro
