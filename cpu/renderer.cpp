#include "renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <vector>

#include "parallel.h"
#include "quad_shading.h"
#include "quad_store.h"
#include "rasterizer.h"
#include "shading.h"
#include "span_raster.h"
#include "triangle_setup.h"
#include "vertex_stage.h"
#include "wireframe.h"

// The frame in three phases, each split over threads (parallel.h):
//   1. vertex stage, by ranges of each object's vertices;
//   2. triangle setup, by chunks of triangles in draw order: each chunk keeps its triangles'
//      setups (fan parts for a clipped one) and, per band of rows, the indices of those touching it;
//   3. raster, by bands of at most 32 rows: a band is cleared and then every setup touching it is drawn,
//      chunk after chunk, so in draw order, clipped to the band's rows.
// Each pixel belongs to one band, and so is written by one thread, in the serial order: the
// result is the same bits for any thread count and any scheduling. Counts come from phase 2.
namespace ro {
namespace {

constexpr size_t VERTEX_CHUNK = 16384;   // vertices per job of phase 1
constexpr size_t TRIANGLE_CHUNK = 8192;  // triangles per job of phase 2
constexpr int BANDS_PER_THREAD = 6;      // more bands than threads: the busy rows get shared
constexpr int MAX_BAND_ROWS = 32;        // a band's colour and depth stay in cache from its clear to its last fragment

struct ObjectFrame {
  const LoadedObject* object;
  ObjectTransforms transforms;
  std::vector<WindowVertex> vertices;
  std::vector<float> clip_ws;  // perspective: each vertex's clip w (phase 1); empty when orthographic
  const Texture* texture;
  std::uint32_t wire_colour;
  std::uint32_t first;  // global index of its triangle 0
};

// A kept triangle, or one fan part of a clipped one, ready to draw.
struct Item {
  TriangleSetup setup;  // wireframe: the outline's snapped vertices
  glm::vec3 faceted{0.0f};
  std::uint32_t global;
  std::uint32_t local;   // index in its object's mesh
  int object;
  int weights = -1;      // clipped: index of the fan part's source weights in its chunk
};

struct Chunk {
  int object = 0;
  size_t first = 0, last = 0;  // triangles [first, last) of the object's mesh
  std::vector<Item> items;
  std::vector<std::array<glm::vec3, 3>> weights;
  std::vector<std::vector<std::uint32_t>> bins;  // per band, the items touching it, in draw order
  RenderStats counts;
};


struct Bands {
  int rows = 1, count = 1;
  int first_row(int b) const { return b * rows; }
  int last_row(int b, int height) const { return std::min(height, (b + 1) * rows) - 1; }
};

Bands make_bands(int threads, int height) {
  Bands b;
  const int wanted = std::max(1, std::min(height, threads * BANDS_PER_THREAD));
  b.rows = std::clamp((height + wanted - 1) / wanted, 1, MAX_BAND_ROWS);
  b.count = std::max(1, (height + b.rows - 1) / b.rows);
  return b;
}

void count_cull(Cull c, RenderStats& s) {
  if (c == Cull::back_facing) ++s.culled_back_facing;
  if (c == Cull::degenerate) ++s.culled_degenerate;
  if (c == Cull::outside) ++s.culled_outside;
  if (c == Cull::non_finite) ++s.rejected_non_finite;
}

void add_counts(const RenderStats& c, RenderStats& s) {
  s.culled_back_facing += c.culled_back_facing, s.culled_degenerate += c.culled_degenerate;
  s.culled_outside += c.culled_outside, s.clipped_guard_band += c.clipped_guard_band;
  s.clipped_near += c.clipped_near;
  s.rejected_non_finite += c.rejected_non_finite;
}

// The rows [y0, y1] of the target a band thread may write.
struct Rows {
  int y0, y1;
};

// Wireframe: the outline of every front-facing triangle, no depth test. Where outlines cross,
// the id buffer keeps the smallest global index, so the result does not depend on order.
// A line between snapped points, plotted where it is on the target and in the band's rows.
void draw_line(i64vec2 a, i64vec2 b, std::uint32_t global, Framebuffer& fb, std::uint32_t colour, Rows rows,
               const FixedGrid& grid) {
  const bool ids = fb.has_ids();
  auto plot = [&](int x, int y) {
    if (x < 0 || y < rows.y0 || x >= fb.width || y > rows.y1) return;
    const size_t i = fb.index(x, y);
    fb.colour[i] = colour;
    if (ids) fb.id[i] = std::min(fb.id[i], global);
  };
  bresenham_on_target(grid.pixel_of(a.x), grid.pixel_of(a.y), grid.pixel_of(b.x), grid.pixel_of(b.y), fb.width,
                      fb.height, plot);
}

void draw_outline(const TriangleSetup& t, std::uint32_t global, Framebuffer& fb, std::uint32_t colour, Rows rows,
                  const FixedGrid& grid) {
  for (int e = 0; e < 3; ++e) draw_line(t.edge_start(e), t.edge_end(e), global, fb, colour, rows, grid);
}

// A clipped triangle's outline: its own three edges, each clipped to the guard band (not the
// edges of its fan, nor the band's).
void draw_clipped_outline(const glm::vec3 w[3], std::uint32_t global, Framebuffer& fb, std::uint32_t colour, Rows rows,
                          const FixedGrid& grid) {
  for (int e = 0; e < 3; ++e) {
    ClipVertex a = clip_vertex(w[(e + 1) % 3], glm::vec3(0.0f)), b = clip_vertex(w[(e + 2) % 3], glm::vec3(0.0f));
    if (!clip_segment_to_band(a, b, grid.band)) continue;
    draw_line(grid.snap(glm::vec2(a.x, a.y)), grid.snap(glm::vec2(b.x, b.y)), global, fb, colour, rows, grid);
  }
}

// The same in perspective: each edge clipped to the near plane, divided, clipped to the band.
void draw_perspective_outline(const glm::vec4 h[3], float near, std::uint32_t global, Framebuffer& fb,
                              std::uint32_t colour, Rows rows, const FixedGrid& grid) {
  for (int e = 0; e < 3; ++e) {
    ClipVertex a, b;
    if (!clip_segment_perspective(h[(e + 1) % 3], h[(e + 2) % 3], near, grid.band, a, b)) continue;
    draw_line(grid.snap(glm::vec2(a.x, a.y)), grid.snap(glm::vec2(b.x, b.y)), global, fb, colour, rows, grid);
  }
}

// A vertex's homogeneous window coordinates (perspective frames): the vertex stage's x w, y w, z w
// (transform_point's rows) and its clip w.
glm::vec4 homogeneous(const ObjectFrame& o, std::uint32_t vertex) { return glm::vec4(o.vertices[vertex].window, o.clip_ws[vertex]); }

// Where a band tests depth: pixel i's depth is data[i - offset]. The framebuffer's depth where
// depth is returned, else a band-sized buffer of the thread's, which stays in cache from the
// band's clear to its last fragment (a whole depth buffer at 3840x2160 is 33 MB).
struct DepthRows {
  float* data = nullptr;
  size_t offset = 0;
  float& operator[](size_t i) const { return data[i - offset]; }
};

// Fills a triangle, or one fan triangle of a clipped one, in the band's rows; `source_weights`
// (clipped only) maps the fan triangle's weights to the source triangle's, whose vertices hold
// the attributes. What the plan leaves out is not done; what it keeps is done exactly as the
// full pipeline does.
template <bool Clipped>
void fill_triangle(const TriangleSetup& t, const TriangleAttributes& a, Mode mode, const FramePlan& plan,
                   std::uint32_t global, Framebuffer& fb, DepthRows depth, Rows rows,
                   const glm::vec3* source_weights = nullptr) {
  const bool depth_test = plan.depth_test, near_far = plan.near_far_test, write_depth = plan.write_depth;
  const bool ids = plan.write_ids, texels = plan.write_texels;
  if (!plan.barycentrics) {  // faceted, one colour: only coverage is needed
    const std::uint32_t colour = pack_rgb(a.faceted);
    rasterize_rows(t, rows.y0, rows.y1, [&](int x, int y, int64_t, int64_t, int64_t) {
      const size_t i = fb.index(x, y);
      fb.colour[i] = colour;
      if (ids) fb.id[i] = global;
      if (texels) fb.texel[i] = ID_NONE;
    });
    return;
  }
  const float z0 = a.v[0]->window.z, z1 = a.v[1]->window.z, z2 = a.v[2]->window.z;
  auto shade_fragment = [&](int x, int y, glm::vec3 w, float z) {
    // near/far clipping, per fragment; without the depth test z == 1.0 must fail here, as it
    // fails the test against the cleared 1.0
    if (near_far && !(z >= 0.0f && (depth_test ? z <= 1.0f : z < 1.0f))) return;
    const size_t i = fb.index(x, y);
    if (depth_test && !(z < depth[i])) return;  // strictly less: the earlier triangle wins a tie
    if (depth_test || write_depth) depth[i] = z;
    if (ids) fb.id[i] = global;
    std::uint32_t texel = ID_NONE;
    fb.colour[i] = pack_rgb(shade(mode, a, w, z, texel));
    if (texels) fb.texel[i] = texel;
  };
  if constexpr (!Clipped) {  // four pixels a step (span_raster.h, quad_shading.h)
    rasterize_quads(t, rows.y0, rows.y1, z0, z1, z2, [&](int x, int y, int mask, const FragmentQuad& q) {
      const size_t i0 = fb.index(x, y);
      const bool whole = x + 4 <= fb.width;  // the four pixels are in the row (quad_store.h)
      const int kept = depth_test_quad(depth_test || write_depth ? &depth[i0] : nullptr, q, mask, near_far,
                                       depth_test, write_depth, whole);
      if (!kept) return;
      std::uint32_t colour[4], texel[4];
      shade_quad(mode, a, q, kept, colour, texel);
      store_quad(&fb.colour[i0], colour, kept, whole);
      if (ids) {
        const std::uint32_t id[4] = {global, global, global, global};
        store_quad(&fb.id[i0], id, kept, whole);
      }
      if (texels) store_quad(&fb.texel[i0], texel, kept, whole);
    });
  } else {
    rasterize_rows(t, rows.y0, rows.y1, [&](int x, int y, int64_t e0, int64_t e1, int64_t e2) {
      const glm::vec3 w = source_barycentric(source_weights[0], source_weights[1], source_weights[2],
                                             barycentric(e0, e1, e2, t.area2));
      shade_fragment(x, y, w, interpolate(z0, z1, z2, w));
    });
  }
}

// Rows an item draws into: a fill its box's; an outline the rows between its snapped vertices
// (a Bresenham line never leaves its ends' rows); a clipped outline every row.
Rows item_rows(const Item& it, Mode mode, int height) {
  if (mode != Mode::wireframe) return {it.setup.min_y, it.setup.max_y};
  if (it.weights >= 0) return {0, height - 1};
  const TriangleSetup& t = it.setup;
  const int lo = int(std::min({t.v[0].y, t.v[1].y, t.v[2].y}) >> t.bits);
  const int hi = int(std::max({t.v[0].y, t.v[1].y, t.v[2].y}) >> t.bits);
  return {std::max(lo, 0), std::min(hi, height - 1)};
}

// Phase 2 for one chunk: setup, culls and counts, in draw order.
void setup_chunk(const std::vector<ObjectFrame>& objects, Mode mode, const FramePlan& plan, const Scene& scene,
                 const Framebuffer& fb, const Bands& bands, const FixedGrid& grid, float near, Chunk& c) {
  const ObjectFrame& o = objects[size_t(c.object)];
  const Mesh& mesh = *o.object->mesh;
  const bool faceted = plan.face_lighting && (mode == Mode::faceted || mode == Mode::texture_faceted);
  RenderStats& s = c.counts;
  c.bins.assign(size_t(bands.count), {});
  auto keep = [&](Item&& it) {
    // A fill whose box holds no pixel centre covers none (most of a sub-pixel mesh's triangles).
    if (mode != Mode::wireframe && (it.setup.offscreen() || !narrow_to_centres(it.setup))) return;
    const Rows r = item_rows(it, mode, fb.height);
    if (r.y0 > r.y1) return;
    const auto index = std::uint32_t(c.items.size());
    c.items.push_back(it);
    for (int b = r.y0 / bands.rows; b <= r.y1 / bands.rows; ++b) c.bins[size_t(b)].push_back(index);
  };
  ClippedSetup clipped_setup;
  for (size_t local = c.first; local < c.last; ++local) {
    const glm::uvec3 tri = mesh.triangles[local];
    const glm::vec3 w0 = o.vertices[tri.x].window, w1 = o.vertices[tri.y].window, w2 = o.vertices[tri.z].window;
    Item it{};
    it.global = o.first + std::uint32_t(local), it.local = std::uint32_t(local), it.object = c.object;
    Cull cull;
    bool clipped;
    if (near > 0.0f) {  // perspective: every triangle as fan parts (a single one where nothing is cut)
      bool near_clipped, band_clipped;
      cull = setup_perspective(homogeneous(o, tri.x), homogeneous(o, tri.y), homogeneous(o, tri.z), near, fb.width,
                               fb.height, clipped_setup, near_clipped, band_clipped, grid);
      s.clipped_near += near_clipped ? 1 : 0;
      s.clipped_guard_band += band_clipped ? 1 : 0;
      clipped = true;
      // An outline nothing cut is its part's three edges (the same snapped points as the divided ends).
      if (cull == Cull::kept && mode == Mode::wireframe && !near_clipped && !band_clipped && clipped_setup.count == 1) {
        it.setup = clipped_setup.part[0];
        clipped = false;
      }
    } else {
      cull = setup_triangle(w0, w1, w2, fb.width, fb.height, it.setup, grid);
      clipped = cull == Cull::clip;
      if (clipped) {
        ++s.clipped_guard_band;
        cull = setup_clipped(w0, w1, w2, fb.width, fb.height, clipped_setup, grid);
      }
    }
    count_cull(cull, s);
    if (cull != Cull::kept) continue;
    if (mode == Mode::wireframe) {
      if (clipped) it.weights = 0;  // marks a clipped outline; its weights are not read
      keep(std::move(it));
      continue;
    }
    if (faceted)
      it.faceted = faceted_lambert(o.transforms.to_light_frame, o.transforms.light_position, o.object->desc.diffuse,
                                   scene.light.intensity, mesh.positions[tri.x], mesh.positions[tri.y],
                                   mesh.positions[tri.z]);
    if (!clipped) {
      keep(std::move(it));
      continue;
    }
    // The fan in order, so where two parts touch a pixel (only slivers can) the first wins a
    // depth tie, as the GPU's key (z, triangle, part) decides.
    for (int k = 0; k < clipped_setup.count; ++k) {
      Item part = it;
      part.setup = clipped_setup.part[k];
      part.weights = int(c.weights.size());
      c.weights.push_back({clipped_setup.source_weights[k][0], clipped_setup.source_weights[k][1],
                           clipped_setup.source_weights[k][2]});
      keep(std::move(part));
    }
  }
}

// Phase 3 for one band: clear its rows, then draw every item touching it, in draw order.
void draw_band(const std::vector<ObjectFrame>& objects, const std::vector<Chunk>& chunks, Mode mode,
               const FramePlan& plan, std::uint32_t background, const Bands& bands, const FixedGrid& grid, float near,
               int band, Framebuffer& fb) {
  const Rows rows{bands.first_row(band), bands.last_row(band, fb.height)};
  fb.clear_rows(background, rows.y0, rows.y1);
  DepthRows depth{fb.depth.data(), 0};
  if (fb.depth.empty() && plan.depth_test && mode != Mode::wireframe) {
    thread_local std::vector<float> band_depth;
    const size_t n = size_t(rows.y1 - rows.y0 + 1) * size_t(fb.width);
    if (band_depth.size() < n) band_depth.resize(n);
    fill_by_doubling(band_depth.data(), n, 1.0f, size_t(fb.width));
    depth = {band_depth.data(), fb.index(0, rows.y0)};
  }
  for (const Chunk& c : chunks) {
    const ObjectFrame& o = objects[size_t(c.object)];
    const Mesh& mesh = *o.object->mesh;
    for (std::uint32_t index : c.bins[size_t(band)]) {
      const Item& it = c.items[index];
      if (mode == Mode::wireframe) {
        if (it.weights < 0) {
          draw_outline(it.setup, it.global, fb, o.wire_colour, rows, grid);
          continue;
        }
        const glm::uvec3 tri = mesh.triangles[it.local];
        if (near > 0.0f) {
          const glm::vec4 h[3] = {homogeneous(o, tri.x), homogeneous(o, tri.y), homogeneous(o, tri.z)};
          draw_perspective_outline(h, near, it.global, fb, o.wire_colour, rows, grid);
          continue;
        }
        const glm::vec3 w[3] = {o.vertices[tri.x].window, o.vertices[tri.y].window, o.vertices[tri.z].window};
        draw_clipped_outline(w, it.global, fb, o.wire_colour, rows, grid);
        continue;
      }
      const glm::uvec3 tri = mesh.triangles[it.local];
      const TriangleAttributes a{{&o.vertices[tri.x], &o.vertices[tri.y], &o.vertices[tri.z]}, it.faceted, o.texture,
                                 near > 0.0f};
      if (it.weights < 0) fill_triangle<false>(it.setup, a, mode, plan, it.global, fb, depth, rows);
      else fill_triangle<true>(it.setup, a, mode, plan, it.global, fb, depth, rows, c.weights[size_t(it.weights)].data());
    }
  }
}

}  // namespace

RenderResult render_cpu(const LoadedScene& loaded, Mode mode, float angle_deg, const FrameRequest& request) {
  RenderResult r;
  render_cpu(loaded, mode, angle_deg, r, request);
  return r;
}

void render_cpu(const LoadedScene& loaded, Mode mode, float angle_deg, RenderResult& r, const FrameRequest& request,
                const FixedGrid& grid) {
  const Scene& scene = loaded.scene;
  const auto start = std::chrono::steady_clock::now();
  const int threads = resolve_threads(request.threads);
  const FramePlan plan = plan_frame(loaded, mode, angle_deg, request.outputs, request.full, grid);
  begin_frame(mode, r);
  RenderStats& s = r.stats;
  s.left_out = plan.left_out;
  Framebuffer& fb = r.framebuffer;
  fit_framebuffer(scene, fb, plan, false);  // depth is tested by band (draw_band)

  const FrameTransforms frame = frame_transforms(scene);
  const float near = frame.perspective ? frame.near : 0.0f;  // 0: orthographic
  std::vector<ObjectFrame> objects;
  objects.reserve(loaded.objects.size());
  std::uint32_t global = 0;
  for (const LoadedObject& object : loaded.objects) {
    add_object(object, global, r);
    const Mesh& mesh = *object.mesh;
    objects.push_back({&object, object_transforms(object.desc, angle_deg, frame, scene.light),
                       std::vector<WindowVertex>(mesh.positions.size()), std::vector<float>(near > 0.0f ? mesh.positions.size() : 0),
                       mesh.has_uvs && plan.texture ? object.texture.get() : nullptr, pack_rgb(object.desc.diffuse), global});
    global += std::uint32_t(mesh.triangles.size());
  }

  // Phase 1: vertex stage.
  std::vector<std::pair<int, size_t>> vertex_jobs;  // (object, first vertex)
  for (size_t k = 0; k < objects.size(); ++k)
    for (size_t v = 0; v < objects[k].vertices.size(); v += VERTEX_CHUNK) vertex_jobs.emplace_back(int(k), v);
  parallel_for(threads, int(vertex_jobs.size()), [&](int job) {
    ObjectFrame& o = objects[size_t(vertex_jobs[size_t(job)].first)];
    const size_t first = vertex_jobs[size_t(job)].second;
    const size_t last = std::min(first + VERTEX_CHUNK, o.vertices.size());
    run_vertex_stage(*o.object->mesh, o.transforms, o.object->desc.diffuse, scene.light, plan.vertex_lighting,
                     plan.texture, first, last, o.vertices.data());
    for (size_t i = first; i < last && !o.clip_ws.empty(); ++i)
      o.clip_ws[i] = clip_w(o.transforms.model_to_window, o.object->mesh->positions[i]);
  });

  // Phase 2: triangle setup, chunks in draw order.
  const Bands bands = make_bands(threads, fb.height);
  std::vector<Chunk> chunks;
  for (size_t k = 0; k < objects.size(); ++k)
    for (size_t t = 0, n = objects[k].object->mesh->triangles.size(); t < n; t += TRIANGLE_CHUNK) {
      chunks.emplace_back();
      chunks.back().object = int(k), chunks.back().first = t, chunks.back().last = std::min(t + TRIANGLE_CHUNK, n);
    }
  parallel_for(threads, int(chunks.size()),
               [&](int k) { setup_chunk(objects, mode, plan, scene, fb, bands, grid, near, chunks[size_t(k)]); });
  for (const Chunk& c : chunks) add_counts(c.counts, s);

  // Phase 3: raster by bands.
  const std::uint32_t background = pack_rgb(scene.background);
  if (fb.height > 0)
    parallel_for(threads, bands.count,
                 [&](int band) { draw_band(objects, chunks, mode, plan, background, bands, grid, near, band, fb); });
  s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace ro
