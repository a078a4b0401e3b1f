#include "vk_raster_frame.h"

#include <cmath>

#include "shading.h"
#include "transforms.h"
#include "triangle_setup.h"
#include "vertex_stage.h"

namespace ro::gpu {
namespace {

void count_cull(Cull c, RenderStats& s) {
  if (c == Cull::back_facing) ++s.culled_back_facing;
  if (c == Cull::degenerate) ++s.culled_degenerate;
  if (c == Cull::outside) ++s.culled_outside;
  if (c == Cull::non_finite) ++s.rejected_non_finite;
}

// Vulkan framebuffer y of contract window y: H - y, one float32 rounding. Where that rounding
// moves the driver's 8-bit snap off the flip of the contract's snapped y (only at a snapping
// tie), the exact flip (H * 2^8 - Y) / 2^8 is given instead and counted.
float flip_y(float y, int height, std::size_t& corrections) {
  const float f = float(height) - y;
  if (!finite_xy(vec3(0.0f, y, 0.0f)) || std::abs(y) >= 32768.0f) return f;  // beyond exact fixed point in float
  const int64_t want = (int64_t(height) << SUBPIXEL_BITS) - snap(y);
  if (snap(f) == want) return f;
  ++corrections;
  return std::ldexp(float(want), -SUBPIXEL_BITS);
}

// A wireframe line's end: the centre of the contract's end pixel, in the Vulkan frame.
VkRasterLineVertex line_end(i64vec2 p, int height, bool no_flip, std::uint32_t triangle) {
  const float px = float(p.x >> SUBPIXEL_BITS), py = float(p.y >> SUBPIXEL_BITS);
  return {px + 0.5f, no_flip ? py + 0.5f : float(height) - py - 0.5f, triangle, 0};
}

// The window vertices in the Vulkan frame; `h`, in perspective, their homogeneous coordinates.
void add_vertices(const std::vector<WindowVertex>& wv, const std::vector<glm::vec4>& h, int H, bool no_flip, FrameInput& in,
                  std::size_t& corrections) {
  for (std::size_t i = 0; i < wv.size(); ++i) {
    const WindowVertex& v = wv[i];
    VkRasterVertex k{v.window.x, no_flip ? v.window.y : flip_y(v.window.y, H, corrections), v.window.z, 1.0f,
                     v.colour.x, v.colour.y, v.colour.z, v.uv.x, v.uv.y};
    if (!h.empty())  // the y flip in homogeneous form, (H - y) w; the driver clips and divides
      k.y = no_flip ? h[i].y : float(H) * h[i].w - h[i].y, k.w = h[i].w;
    if (!finite_xy(v.window)) k.x = k.y = k.z = 0.0f, k.w = 1.0f;  // its triangles are drawn degenerate
    in.vertices.push_back(k);
  }
}

// A kept triangle's outline as the cpu draws it (cpu/renderer.cpp draw_outline,
// draw_clipped_outline): its three edges' snapped ends, clipped where the triangle was.
void add_outline(const TriangleSetup& setup, const glm::vec3 w[3], const std::vector<glm::vec4>* h, glm::uvec3 tri,
                 bool clipped, float near, int H, bool no_flip, std::uint32_t id, FrameInput& in) {
  for (int e = 0; e < 3; ++e) {
    i64vec2 a = setup.edge_start(e), b = setup.edge_end(e);
    if (h) {
      ClipVertex ca, cb;
      if (!clip_segment_perspective((*h)[tri[(e + 1) % 3]], (*h)[tri[(e + 2) % 3]], near, GUARD_BAND_PIXELS, ca, cb)) continue;
      a = i64vec2(snap(ca.x), snap(ca.y)), b = i64vec2(snap(cb.x), snap(cb.y));
    } else if (clipped) {
      ClipVertex ca = clip_vertex(w[(e + 1) % 3], glm::vec3(0.0f)), cb = clip_vertex(w[(e + 2) % 3], glm::vec3(0.0f));
      if (!clip_segment(ca, cb)) continue;
      a = i64vec2(snap(ca.x), snap(ca.y)), b = i64vec2(snap(cb.x), snap(cb.y));
    }
    in.lines.push_back(line_end(a, H, no_flip, id));
    in.lines.push_back(line_end(b, H, no_flip, id));
  }
}

}  // namespace

// The contract's vertex stage and triangle setup on the host (cpu/), for the window
// coordinates, the cull counts and the wireframe's outlines; the driver culls and draws.
void build_frame(const LoadedScene& loaded, Mode mode, float angle_deg, bool no_flip, const std::vector<std::uint32_t>& texel_offsets,
                 FrameInput& in, RenderResult& r, std::size_t& corrections) {
  const Scene& scene = loaded.scene;
  const int W = scene.width, H = scene.height;
  const FrameTransforms frame = frame_transforms(scene);
  const bool wireframe = mode == Mode::wireframe, faceted = mode == Mode::faceted || mode == Mode::texture_faceted;
  RenderStats& s = r.stats;
  std::uint32_t global = 0;
  TriangleSetup setup;
  ClippedSetup clipped_setup;
  for (std::size_t o = 0; o < loaded.objects.size(); ++o) {
    const LoadedObject& object = loaded.objects[o];
    const Mesh& mesh = *object.mesh;
    add_object(object, global, r);
    const ObjectTransforms t = object_transforms(object.desc, angle_deg, frame, scene.light);
    const std::vector<WindowVertex> wv = run_vertex_stage(mesh, t, object.desc.diffuse, scene.light);
    const std::uint32_t base = std::uint32_t(in.vertices.size());
    std::vector<glm::vec4> h;  // perspective: homogeneous window coordinates (cpu/renderer.cpp)
    for (std::size_t i = 0; i < wv.size() && frame.perspective; ++i)
      h.emplace_back(wv[i].window, clip_w(t.model_to_window, mesh.positions[i]));
    add_vertices(wv, h, H, no_flip, in, corrections);
    ObjectDraw draw;
    const Texture* texture = mesh.has_uvs ? object.texture.get() : nullptr;
    draw.push.first_triangle = global;
    draw.push.wire_colour = pack_rgb(object.desc.diffuse);
    if (texture) {
      draw.push.texel_offset = texel_offsets[o];
      draw.push.texture_width = std::uint32_t(texture->width);
      draw.push.texture_height = std::uint32_t(texture->height);
    }
    draw.first = wireframe ? std::uint32_t(in.lines.size()) : std::uint32_t(in.indices.size());
    for (const glm::uvec3& tri : mesh.triangles) {
      const std::uint32_t id = global++;
      const glm::vec3 w[3] = {wv[tri.x].window, wv[tri.y].window, wv[tri.z].window};
      Cull cull;
      bool clipped;
      if (frame.perspective) {  // counted as the cpu counts them; the driver clips what it draws
        bool near_clipped, band_clipped;
        cull = setup_perspective(h[tri.x], h[tri.y], h[tri.z], frame.near, W, H, clipped_setup, near_clipped, band_clipped);
        s.clipped_near += near_clipped ? 1 : 0;
        s.clipped_guard_band += band_clipped ? 1 : 0;
        clipped = true;
      } else {
        cull = setup_triangle(w[0], w[1], w[2], W, H, setup);
        clipped = cull == Cull::clip;
        if (clipped) {
          ++s.clipped_guard_band;
          cull = setup_clipped(w[0], w[1], w[2], W, H, clipped_setup);
        }
      }
      count_cull(cull, s);
      if (wireframe) {
        if (cull == Cull::kept) add_outline(setup, w, frame.perspective ? &h : nullptr, tri, clipped, frame.near, H, no_flip, id, in);
        continue;
      }
      // A non-finite triangle is drawn as (base, base, base): zero area, so nothing, while
      // gl_PrimitiveID still counts it.
      const bool drop = cull == Cull::non_finite;
      in.indices.push_back(drop ? base : base + tri.x);
      in.indices.push_back(drop ? base : base + tri.y);
      in.indices.push_back(drop ? base : base + tri.z);
      if (faceted) {
        const glm::vec3 c = faceted_lambert(t.to_light_frame, t.light_position, object.desc.diffuse, scene.light.intensity,
                                            mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z]);
        in.faceted.insert(in.faceted.end(), {c.x, c.y, c.z});
      }
    }
    draw.count = (wireframe ? std::uint32_t(in.lines.size()) : std::uint32_t(in.indices.size())) - draw.first;
    in.draws.push_back(draw);
  }
  if (!faceted) in.faceted.assign(3, 0.0f);  // the binding needs a buffer
}

}  // namespace ro::gpu
