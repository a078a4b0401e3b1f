#version 450
#extension GL_GOOGLE_include_directive : require
// Triangle setup (cpu/triangle_setup.cpp): snap to fixed point, cull in the same fixed order,
// count each cull on the device, and prepare edge biases, the bounding box and the faceted colour.
// A triangle crossing the guard band is clipped (raster_shared.h's clip_to_guard_band) and its
// fan triangles of positive area written as GpuClipPart records, in a bounded buffer whose
// counter the host checks (grow and re-run, as for the work items).
#include "common.glsl"
#include "binning.glsl"

void count(uint counter) { atomicAdd(counters[counter], uint64_t(1)); }

// Writes the parts of triangle t's clipped polygon c; false when it is culled (counted).
bool write_parts(uint t, ClippedTriangle c, inout Triangle tr) {
  if (c.n == 0) {  // outside: wholly beyond the guard band
    count(COUNTER_OUTSIDE);
    return false;
  }
  if (c.area2 == 0) {  // degenerate: zero area after snapping
    count(COUNTER_DEGENERATE);
    return false;
  }
  if (c.area2 < 0) {  // back-facing: clockwise on screen
    count(COUNTER_BACK_FACING);
    return false;
  }
  uint parts = 0u;
  for (int k = 0; k + 2 < c.n; ++k) parts += edge_value(c.p[0], c.p[k + 1], c.p[k + 2]) > 0 ? 1u : 0u;
  const uint64_t first = atomicAdd(counters[COUNTER_CLIP_PARTS], uint64_t(parts));
  tr.clip_first = uint(min(first, uint64_t(0xffffffffu)));
  tr.flags = TRIANGLE_KEPT | TRIANGLE_CLIPPED | (parts << TRIANGLE_PARTS_SHIFT);
  if (first + uint64_t(parts) > uint64_t(params.clip_capacity)) return true;  // the host grows the buffer
  uint r = uint(first);
  for (int k = 0; k + 2 < c.n; ++k) {
    i64vec2 v[3];
    for (int corner = 0; corner < 3; ++corner) v[corner] = c.p[fan_vertex(k, corner)];
    const int64_t area2 = edge_value(v[0], v[1], v[2]);
    // A fan triangle that snapping made empty or inverted is a sliver of under a subpixel: skipped.
    if (area2 <= 0) continue;
    for (int i = 0; i < 3; ++i) {
      clip_parts[r].x[i] = v[i].x;
      clip_parts[r].y[i] = v[i].y;
      clip_parts[r].bias[i] = int(edge_bias(v[(i + 1) % 3], v[(i + 2) % 3]));
      const vec3 b = c.b[fan_vertex(k, i)];
      clip_parts[r].weights[3 * i] = b.x;
      clip_parts[r].weights[3 * i + 1] = b.y;
      clip_parts[r].weights[3 * i + 2] = b.z;
    }
    clip_parts[r].area2 = area2;
    clip_parts[r].min_x = box_first(v[0].x, v[1].x, v[2].x);
    clip_parts[r].min_y = box_first(v[0].y, v[1].y, v[2].y);
    clip_parts[r].max_x = box_last(v[0].x, v[1].x, v[2].x, int(params.width));
    clip_parts[r].max_y = box_last(v[0].y, v[1].y, v[2].y, int(params.height));
    clip_parts[r].triangle = t;
    clip_parts[r].fan_index = uint(k);
    ++r;
  }
  return true;
}

bool setup_clipped(uint t, vec3 w[3], inout Triangle tr) {
  ClippedTriangle c = clip_to_band(w[0], w[1], w[2], params.guard_band, SUBPIXEL_BITS);
  if (EDGE32) {  // the polygon's area in wrapping 32-bit arithmetic, as the cpu's Fixed32
    c.area2 = int64_t(0);
    for (int k = 0; k + 2 < c.n; ++k) c.area2 += edge_value(c.p[0], c.p[k + 1], c.p[k + 2]);
    c.area2 = wrap_edge(c.area2);
  }
  return write_parts(t, c, tr);
}

// A perspective triangle (cpu/triangle_setup.cpp's setup_perspective): clipped to the near plane,
// divided, clipped to the band; every kept one as parts. Counted as the cpu counts it.
bool setup_perspective(uint t, vec4 h[3], inout Triangle tr) {
  const PerspectiveClip p = clip_perspective(h[0], h[1], h[2], params.near_w, params.guard_band, SUBPIXEL_BITS);
  if (!p.finite) {  // non-finite: NaN or infinite coordinates, or a divide that overflows
    count(COUNTER_NON_FINITE);
    return false;
  }
  if (p.near_clipped) count(COUNTER_NEAR);
  if (p.band_clipped) count(COUNTER_CLIPPED);
  ClippedTriangle c = p.c;
  if (EDGE32) {  // the polygon's area in wrapping 32-bit arithmetic, as setup_clipped
    c.area2 = int64_t(0);
    for (int k = 0; k + 2 < c.n; ++k) c.area2 += edge_value(c.p[0], c.p[k + 1], c.p[k + 2]);
    c.area2 = wrap_edge(c.area2);
  }
  return write_parts(t, c, tr);
}

// A float variant's perspective triangle (variant_renderer.cpp draw_float_perspective): the near
// clip and the divide, then each fan triangle of positive float area as a part whose records hold
// the divided coordinates' bits, facing from the polygon's area.
bool setup_float_perspective(uint t, vec4 h[3], inout Triangle tr) {
  bool near_clipped = false, finite = true;
  const ClipPolygon poly = near_clip_divided(h[0], h[1], h[2], params.near_w, near_clipped, finite);
  if (!finite) {
    count(COUNTER_NON_FINITE);
    return false;
  }
  if (near_clipped) count(COUNTER_NEAR);
  if (poly.n == 0) {  // outside: behind the near plane
    count(COUNTER_OUTSIDE);
    return false;
  }
  EDGE_T area = EDGE_T(0);
  uint parts = 0u;
  for (int k = 1; k + 1 < poly.n; ++k) {
    const EDGE_T a2 = edge_f(EDGE_V2(poly.v[0].x, poly.v[0].y), EDGE_V2(poly.v[k].x, poly.v[k].y),
                             EDGE_V2(poly.v[k + 1].x, poly.v[k + 1].y));
    area += a2;
    parts += a2 > EDGE_T(0) ? 1u : 0u;
  }
  if (area == EDGE_T(0)) {  // degenerate
    count(COUNTER_DEGENERATE);
    return false;
  }
  if (!(area > EDGE_T(0))) {  // back-facing (or NaN)
    count(COUNTER_BACK_FACING);
    return false;
  }
  const uint64_t first = atomicAdd(counters[COUNTER_CLIP_PARTS], uint64_t(parts));
  tr.clip_first = uint(min(first, uint64_t(0xffffffffu)));
  tr.flags = TRIANGLE_KEPT | TRIANGLE_CLIPPED | (parts << TRIANGLE_PARTS_SHIFT);
  if (first + uint64_t(parts) > uint64_t(params.clip_capacity)) return true;  // the host grows the buffer
  uint r = uint(first);
  for (int k = 1; k + 1 < poly.n; ++k) {
    const int c[3] = int[3](0, k, k + 1);
    EDGE_V2 p[3];
    for (int i = 0; i < 3; ++i) p[i] = EDGE_V2(poly.v[c[i]].x, poly.v[c[i]].y);
    const EDGE_T a2 = edge_f(p[0], p[1], p[2]);
    if (!(a2 > EDGE_T(0))) continue;
    for (int i = 0; i < 3; ++i) {
      clip_parts[r].x[i] = float_record(p[i].x);
      clip_parts[r].y[i] = float_record(p[i].y);
      clip_parts[r].bias[i] = 0;
      const vec3 b = poly.v[c[i]].b;
      clip_parts[r].weights[3 * i] = b.x;
      clip_parts[r].weights[3 * i + 1] = b.y;
      clip_parts[r].weights[3 * i + 2] = b.z;
    }
    clip_parts[r].area2 = float_record(a2);
    clip_parts[r].min_x = edge_box_first(min(min(p[0].x, p[1].x), p[2].x));
    clip_parts[r].min_y = edge_box_first(min(min(p[0].y, p[1].y), p[2].y));
    clip_parts[r].max_x = edge_box_last(max(max(p[0].x, p[1].x), p[2].x), int(params.width));
    clip_parts[r].max_y = edge_box_last(max(max(p[0].y, p[1].y), p[2].y), int(params.height));
    clip_parts[r].triangle = t;
    clip_parts[r].fan_index = uint(k - 1);
    ++r;
  }
  return true;
}

// A float variant's triangle t (FLOAT_EDGES): culled on its float32 area, no snapping, no
// clipping (floats do not overflow), the box in float (raster_shared.h's float_box_first/last).
bool setup_float(vec3 w[3], inout Triangle tr) {
  EDGE_V2 p[3];
  for (int i = 0; i < 3; ++i) p[i] = EDGE_V2(w[i].xy);
  const EDGE_T area2 = edge_f(p[0], p[1], p[2]);
  if (area2 == 0.0) {  // degenerate
    count(COUNTER_DEGENERATE);
    return false;
  }
  if (!(area2 > 0.0)) {  // back-facing (or NaN)
    count(COUNTER_BACK_FACING);
    return false;
  }
  for (int i = 0; i < 3; ++i) {
    tr.x[i] = float_record(p[i].x);
    tr.y[i] = float_record(p[i].y);
    tr.bias[i] = 0;
  }
  tr.area2 = float_record(area2);
  tr.min_x = edge_box_first(min(min(p[0].x, p[1].x), p[2].x));
  tr.min_y = edge_box_first(min(min(p[0].y, p[1].y), p[2].y));
  tr.max_x = edge_box_last(max(max(p[0].x, p[1].x), p[2].x), int(params.width));
  tr.max_y = edge_box_last(max(max(p[0].y, p[1].y), p[2].y), int(params.height));
  tr.flags = TRIANGLE_KEPT;
  return true;
}

// The homogeneous variant's triangle (FLOAT_EDGES 4; variant_renderer.cpp draw_homogeneous): h[i] =
// (x w, y w, w), culled on det, no clip, no divide but for the box where every w > 0.
bool setup_homogeneous(vec3 h[3], inout Triangle tr) {
  if (!finite_xy(vec3(h[0].z, h[1].z, 0.0)) || !finite_xy(vec3(h[2].z, 0.0, 0.0))) {  // a w NaN or infinite
    count(COUNTER_NON_FINITE);
    return false;
  }
  const HomogeneousEdges E = homogeneous_edges(h[0], h[1], h[2]);
  if (E.det == 0.0) {  // degenerate
    count(COUNTER_DEGENERATE);
    return false;
  }
  if (!(E.det > 0.0)) {  // back-facing (or NaN)
    count(COUNTER_BACK_FACING);
    return false;
  }
  for (int i = 0; i < 3; ++i) {
    tr.x[i] = float_record(h[i].x);
    tr.y[i] = float_record(h[i].y);
    tr.bias[i] = floatBitsToInt(h[i].z);
  }
  tr.area2 = float_record(E.det);
  const ivec4 box = homogeneous_box(h[0], h[1], h[2], int(params.width), int(params.height));
  tr.min_x = box.x, tr.min_y = box.y, tr.max_x = box.z, tr.max_y = box.w;
  tr.flags = TRIANGLE_KEPT;
  return true;
}

// Triangle t inside the guard band; false when it is culled (counted).
bool setup_unclipped(vec3 w[3], inout Triangle tr) {
  i64vec2 v[3];
  for (int i = 0; i < 3; ++i) v[i] = i64vec2(snap(w[i].x), snap(w[i].y));
  const int64_t area2 = edge_value(v[0], v[1], v[2]);
  if (area2 == 0) {  // degenerate: zero area after snapping
    count(COUNTER_DEGENERATE);
    return false;
  }
  if (area2 < 0) {  // back-facing: clockwise on screen
    count(COUNTER_BACK_FACING);
    return false;
  }
  for (int i = 0; i < 3; ++i) {
    tr.x[i] = v[i].x;
    tr.y[i] = v[i].y;
    // edge i runs from v[i+1] to v[i+2], so e_i is the weight of vertex i
    tr.bias[i] = int(edge_bias(v[(i + 1) % 3], v[(i + 2) % 3]));
  }
  tr.area2 = area2;
  tr.min_x = box_first(v[0].x, v[1].x, v[2].x);
  tr.min_y = box_first(v[0].y, v[1].y, v[2].y);
  tr.max_x = box_last(v[0].x, v[1].x, v[2].x, int(params.width));
  tr.max_y = box_last(v[0].y, v[1].y, v[2].y, int(params.height));
  tr.flags = TRIANGLE_KEPT;
  const int64_t extent_x = max(v[0].x, max(v[1].x, v[2].x)) - min(v[0].x, min(v[1].x, v[2].x));
  const int64_t extent_y = max(v[0].y, max(v[1].y, v[2].y)) - min(v[0].y, min(v[1].y, v[2].y));
  if (extent_x > int64_t(params.small_edge_extent) || extent_y > int64_t(params.small_edge_extent)) count(COUNTER_LARGE_EDGES);
  return true;
}

void main() {
  const uint t = linear_id();
  if (t >= params.triangle_count) return;
  const uint oi = object_of_triangle(t);
  const GpuObject o = objects[oi];
  uint vi[3] = uint[3](index_word(3u * t), index_word(3u * t + 1u), index_word(3u * t + 2u));
  vec3 w[3];
  uvec4 first[3], second[3];  // common.glsl's vertex words; the second only where the mode reads it
  for (int i = 0; i < 3; ++i) {
    first[i] = vertex_word(2u * vi[i]);
    w[i] = uintBitsToFloat(first[i].xyz);
    if (planned(PLAN_TEXTURE) || planned(PLAN_VERTEX_LIGHTING) || light_frame_vertices()) second[i] = vertex_word(2u * vi[i] + 1u);
  }
  Triangle tr = empty_triangle();  // filled by the setup_* functions, stored once below
  // non-finite: a window coordinate is NaN or infinite (an overflowing transform)
  if (!finite_xy(w[0]) || !finite_xy(w[1]) || !finite_xy(w[2])) {
    count(COUNTER_NON_FINITE);
    store_culled(t);
    return;
  }
  bool kept;
  const float band = params.guard_band;
  if (FLOAT_EDGES == 4u) {
    vec3 h[3];
    for (int i = 0; i < 3; ++i)
      h[i] = vec3(w[i].xy, perspective_frame() ? clip_w(o.model_to_window, model_position(vi[i])) : 1.0);
    kept = setup_homogeneous(h, tr);
  } else if (FLOAT_EDGES != 0u && perspective_frame()) {
    vec4 h[3];
    for (int i = 0; i < 3; ++i) h[i] = vec4(w[i], clip_w(o.model_to_window, model_position(vi[i])));
    kept = CLIPPING && setup_float_perspective(t, h, tr);
  } else if (FLOAT_EDGES != 0u) {
    kept = setup_float(w, tr);
  } else if (perspective_frame()) {  // the host runs perspective frames with clipping compiled in
    vec4 h[3];
    for (int i = 0; i < 3; ++i) h[i] = vec4(w[i], clip_w(o.model_to_window, model_position(vi[i])));
    kept = CLIPPING && setup_perspective(t, h, tr);
  } else if (!(abs(w[0].x) <= band && abs(w[0].y) <= band && abs(w[1].x) <= band && abs(w[1].y) <= band &&
               abs(w[2].x) <= band && abs(w[2].y) <= band)) {
    // clip: beyond the guard band the edge products could overflow int64
    count(COUNTER_CLIPPED);
    kept = CLIPPING && setup_clipped(t, w, tr);  // without: the host runs this again with clipping
  } else {
    kept = setup_unclipped(w, tr);
  }
  if (!kept) {
    store_culled(t);
    return;
  }
  for (int i = 0; i < 3; ++i) {
    tr.v[i] = vi[i];
    tr.z[i] = w[i].z;
  }
  store_triangle(t, tr);
  // The resolve's record (gpu_shared.h's SHADE_RECORD): what this frame's mode reads.
  const uint r = SHADE_RECORD * t;
  if (FLOAT_EDGES == 0u && planned(PLAN_BARYCENTRICS))
    shade[r] = uvec4(uint(tr.x[0]), uint(tr.y[0]), uint(tr.x[1]), uint(tr.y[1]));
  if ((FLOAT_EDGES == 0u && planned(PLAN_BARYCENTRICS)) || planned(PLAN_TEXTURE))
    shade[r + 1u] = uvec4(uint(tr.x[2]), uint(tr.y[2]), uint(tr.area2), o.texel_offset);
  if (planned(PLAN_TEXTURE)) {
    vec2 uv[3];
    for (int i = 0; i < 3; ++i) uv[i] = uintBitsToFloat(second[i].zw);
    shade[r + 2u] = floatBitsToUint(vec4(uv[0], uv[1]));
    shade[r + 3u] = uvec4(floatBitsToUint(uv[2]), o.texture_width, o.texture_height);
  }
  if (planned(PLAN_VERTEX_LIGHTING))
    for (uint i = 0u; i < 3u; ++i)
      shade[r + 4u + i] = uvec4(first[i].w, second[i].xy, 0u);
  // Faceted and texture-faceted only: a specialization constant, not the mode, decides, since
  // llvmpipe runs the inside of an `if` under a mask even when no lane takes it.
  if (light_frame_vertices()) {  // the corners the vertex stage put in the lighting frame
    vec3 q[3];
    for (int i = 0; i < 3; ++i) q[i] = uintBitsToFloat(uvec3(first[i].w, second[i].xy));
    const vec3 c = faceted_lambert_of_light_frame(vec3_of4(o.light_position), vec3_of4(o.diffuse), vec3_of4(o.intensity),
                                                  q[0], q[1], q[2]);
    shade[r + 7u] = floatBitsToUint(vec4(c, 0.0));
  } else if (planned(PLAN_FACE_LIGHTING)) {
    vec3 p[3];
    for (int i = 0; i < 3; ++i) p[i] = model_position(vi[i]);
    const vec3 c = faceted_lambert(o.to_light_frame, vec3_of4(o.light_position), vec3_of4(o.diffuse),
                                   vec3_of4(o.intensity), p[0], p[1], p[2]);
    shade[r + 7u] = floatBitsToUint(vec4(c, 0.0));
  }
  // Binning fused into setup (the plan): the box is in registers, and one dispatch fewer.
  if (planned(PLAN_FUSED_BINNING)) bin_triangle(t, tr.flags, tr.clip_first, ivec4(tr.min_x, tr.min_y, tr.max_x, tr.max_y), o.tile_bit);
}
