#include "renderer.h"

#include <chrono>

#include "rasterizer.h"
#include "shading.h"
#include "triangle_setup.h"
#include "vertex_stage.h"
#include "wireframe.h"

namespace ro {
namespace {

void count_cull(Cull c, RenderStats& s) {
  if (c == Cull::back_facing) ++s.culled_back_facing;
  if (c == Cull::degenerate) ++s.culled_degenerate;
  if (c == Cull::outside) ++s.culled_outside;
  if (c == Cull::non_finite) ++s.rejected_non_finite;
}

// Wireframe: the outline of every front-facing triangle, no depth test. Where outlines cross,
// the id buffer keeps the smallest global index, so the result does not depend on order.
// A line between snapped points, plotted where it is on the target.
void draw_line(i64vec2 a, i64vec2 b, std::uint32_t global, Framebuffer& fb, std::uint32_t colour) {
  auto plot = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= fb.width || y >= fb.height) return;
    const size_t i = fb.index(x, y);
    fb.colour[i] = colour;
    fb.id[i] = std::min(fb.id[i], global);
  };
  bresenham_on_target(int(a.x >> SUBPIXEL_BITS), int(a.y >> SUBPIXEL_BITS), int(b.x >> SUBPIXEL_BITS),
                      int(b.y >> SUBPIXEL_BITS), fb.width, fb.height, plot);
}

void draw_outline(const TriangleSetup& t, std::uint32_t global, Framebuffer& fb, std::uint32_t colour) {
  for (int e = 0; e < 3; ++e) draw_line(t.edge_start(e), t.edge_end(e), global, fb, colour);
}

// A clipped triangle's outline: its own three edges, each clipped to the guard band (not the
// edges of its fan, nor the band's).
void draw_clipped_outline(const glm::vec3 w[3], std::uint32_t global, Framebuffer& fb, std::uint32_t colour) {
  for (int e = 0; e < 3; ++e) {
    ClipVertex a = clip_vertex(w[(e + 1) % 3], glm::vec3(0.0f)), b = clip_vertex(w[(e + 2) % 3], glm::vec3(0.0f));
    if (!clip_segment(a, b)) continue;
    draw_line(i64vec2(snap(a.x), snap(a.y)), i64vec2(snap(b.x), snap(b.y)), global, fb, colour);
  }
}

// Fills a triangle, or one fan triangle of a clipped one; `source_weights` (clipped only) maps
// the fan triangle's weights to the source triangle's, whose vertices hold the attributes.
template <bool Clipped>
void fill_triangle(const TriangleSetup& t, const TriangleAttributes& a, Mode mode, std::uint32_t global,
                   Framebuffer& fb, const glm::vec3* source_weights = nullptr) {
  const float z0 = a.v[0]->window.z, z1 = a.v[1]->window.z, z2 = a.v[2]->window.z;
  rasterize(t, [&](int x, int y, int64_t e0, int64_t e1, int64_t e2) {
    glm::vec3 w = barycentric(e0, e1, e2, t.area2);
    if constexpr (Clipped) w = source_barycentric(source_weights[0], source_weights[1], source_weights[2], w);
    const float z = interpolate(z0, z1, z2, w);
    if (!(z >= 0.0f && z <= 1.0f)) return;  // near/far clipping, per fragment
    const size_t i = fb.index(x, y);
    if (!(z < fb.depth[i])) return;  // strictly less: the earlier triangle wins a tie
    fb.depth[i] = z;
    fb.id[i] = global;
    fb.texel[i] = ID_NONE;
    fb.colour[i] = pack_rgb(shade(mode, a, w, z, fb.texel[i]));
  });
}

}  // namespace

RenderResult render_cpu(const LoadedScene& loaded, Mode mode, float angle_deg) {
  RenderResult r;
  render_cpu(loaded, mode, angle_deg, r);
  return r;
}

void render_cpu(const LoadedScene& loaded, Mode mode, float angle_deg, RenderResult& r) {
  const Scene& scene = loaded.scene;
  const auto start = std::chrono::steady_clock::now();
  begin_frame(mode, r);
  RenderStats& s = r.stats;
  Framebuffer& fb = r.framebuffer;
  clear_framebuffer(scene, fb);

  const FrameTransforms frame = frame_transforms(scene);
  std::uint32_t global = 0;
  ClippedSetup clipped_setup;
  for (const LoadedObject& object : loaded.objects) {
    const Mesh& mesh = *object.mesh;
    add_object(object, global, r);

    const ObjectTransforms t = object_transforms(object.desc, angle_deg, frame, scene.light);
    const std::vector<WindowVertex> vertices = run_vertex_stage(mesh, t, object.desc.diffuse, scene.light);
    const Texture* texture = mesh.has_uvs ? object.texture.get() : nullptr;
    for (const glm::uvec3& tri : mesh.triangles) {
      const std::uint32_t id = global++;
      const WindowVertex& v0 = vertices[tri.x];
      const WindowVertex& v1 = vertices[tri.y];
      const WindowVertex& v2 = vertices[tri.z];
      TriangleSetup setup;
      Cull cull = setup_triangle(v0.window, v1.window, v2.window, fb.width, fb.height, setup);
      const bool clipped = cull == Cull::clip;
      if (clipped) {
        ++s.clipped_guard_band;
        cull = setup_clipped(v0.window, v1.window, v2.window, fb.width, fb.height, clipped_setup);
      }
      count_cull(cull, s);
      if (cull != Cull::kept) continue;
      const std::uint32_t wire_colour = pack_rgb(object.desc.diffuse);
      if (mode == Mode::wireframe) {
        const glm::vec3 w[3] = {v0.window, v1.window, v2.window};
        if (clipped) draw_clipped_outline(w, id, fb, wire_colour);
        else draw_outline(setup, id, fb, wire_colour);
        continue;
      }
      TriangleAttributes a{{&v0, &v1, &v2}, glm::vec3(0.0f), texture};
      if (mode == Mode::faceted || mode == Mode::texture_faceted)
        a.faceted = faceted_lambert(t.to_light_frame, t.light_position, object.desc.diffuse,
                                    scene.light.intensity, mesh.positions[tri.x], mesh.positions[tri.y],
                                    mesh.positions[tri.z]);
      if (!clipped) {
        fill_triangle<false>(setup, a, mode, id, fb);
        continue;
      }
      // The fan in order, so where two parts touch a pixel (only slivers can) the first wins a
      // depth tie, as the GPU's key (z, triangle, part) decides.
      for (int k = 0; k < clipped_setup.count; ++k)
        fill_triangle<true>(clipped_setup.part[k], a, mode, id, fb, clipped_setup.source_weights[k]);
    }
  }
  s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace ro
