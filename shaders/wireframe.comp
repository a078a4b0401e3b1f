#version 450
#extension GL_GOOGLE_include_directive : require
// Wireframe (cpu/wireframe.h, cpu/renderer.cpp draw_outline): one thread per edge of a kept
// triangle walks the same integer Bresenham line, over the steps on the target only
// (line_clip_major). A clipped triangle's edge is first clipped to the guard band, as on the CPU.
// Where outlines cross, the id buffer keeps the smallest global index (atomicMin); the colour is
// the CPU's last writer, the largest index (atomicMax into wire_last), resolved to its object's
// colour in shading.comp. No depth test. When the plan has no ids to return (PLAN_WIRE_RESOLVE
// cleared), the host dispatches the outlines object by object, in draw order, and each outline
// pixel gets its object's colour by a plain store: within an object every outline has the same
// colour, so the last object wins as on the CPU, and there is no resolve.
#include "common.glsl"

uint direct_colour;  // PLAN_WIRE_RESOLVE cleared: this thread's object's colour

void plot(int x, int y, uint t) {
  if (x < 0 || y < 0 || x >= int(params.width) || y >= int(params.height)) return;
  const uint p = uint(y) * params.width + uint(x);
  if (!planned(PLAN_WIRE_RESOLVE)) {
    colour_out[p] = direct_colour;
    return;
  }
  atomicMin(id_out[p], t);
  atomicMax(wire_last[p], t);
}

// cpu/wireframe.h's bresenham_on_target: raster_shared.h's LineWalk, from the end with the
// smaller major coordinate, so a shared edge gives the same pixels from both triangles.
void draw_pixels(int x0, int y0, int x1, int y1, uint t) {
  LineWalk l = line_begin(x0, y0, x1, y1);
  line_clip_major(l, int(params.width), int(params.height));
  for (int k = 0; k < l.steps; ++k) {
    plot(l.x, l.y, t);
    line_advance(l);
  }
}

void draw_line(i64vec2 a, i64vec2 b, uint t) {
  draw_pixels(int(a.x >> SUBPIXEL_BITS), int(a.y >> SUBPIXEL_BITS), int(b.x >> SUBPIXEL_BITS), int(b.y >> SUBPIXEL_BITS), t);
}

void main() {
  const uint i = linear_id();
  if (i >= 3u * params.triangle_count) return;
  const uint t = params.first_triangle + i / 3u;
  const int e = int(i % 3u);
  const uint flags = triangle_flags_word(t).x;
  if ((flags & TRIANGLE_KEPT) == 0u) return;
  if (!planned(PLAN_WIRE_RESOLVE)) direct_colour = objects[object_of_triangle(t)].wire_colour;
  const int s = (e + 1) % 3, f = (e + 2) % 3;  // edge e runs from vertex e+1 to vertex e+2
  if (FLOAT_EDGES != 0u && perspective_frame()) {  // float and homogeneous variants in perspective: clipped to near, divided, floored
    const uvec3 vi = triangle_vertices(t);
    const mat4 m = objects[object_of_triangle(t)].model_to_window;
    ClipVertex a, b;
    if (clip_segment_perspective(vertex_homogeneous(vi[s], m), vertex_homogeneous(vi[f], m), params.near_w, GUARD_BAND_PIXELS, a, b))
      draw_pixels(int(floor(a.x)), int(floor(a.y)), int(floor(b.x)), int(floor(b.y)), t);
    return;
  }
  if (FLOAT_EDGES != 0u) {  // a float variant: the unsnapped ends, clipped to the band, floored
    const uvec3 vi = triangle_vertices(t);
    ClipVertex a = clip_vertex(vertex_window(vi[s]), vec3(0.0));
    ClipVertex b = clip_vertex(vertex_window(vi[f]), vec3(0.0));
    if (clip_segment_to_band(a, b, GUARD_BAND_PIXELS))
      draw_pixels(int(floor(a.x)), int(floor(a.y)), int(floor(b.x)), int(floor(b.y)), t);
    return;
  }
  if (perspective_frame()) {  // each edge clipped to the near plane, divided, clipped to the band
    const uvec3 vi = triangle_vertices(t);
    const mat4 m = objects[object_of_triangle(t)].model_to_window;
    ClipVertex a, b;
    if (clip_segment_perspective(vertex_homogeneous(vi[s], m), vertex_homogeneous(vi[f], m), params.near_w,
                                 params.guard_band, a, b))
      draw_line(i64vec2(snap(a.x), snap(a.y)), i64vec2(snap(b.x), snap(b.y)), t);
    return;
  }
  if (!CLIPPING || (flags & TRIANGLE_CLIPPED) == 0u) {
    i64vec2 v[3];
    triangle_xy(t, v);
    draw_line(v[s], v[f], t);
    return;
  }
  const uvec3 vi = triangle_vertices(t);
  ClipVertex a = clip_vertex(vertex_window(vi[s]), vec3(0.0));
  ClipVertex b = clip_vertex(vertex_window(vi[f]), vec3(0.0));
  if (clip_segment_to_band(a, b, params.guard_band)) draw_line(i64vec2(snap(a.x), snap(a.y)), i64vec2(snap(b.x), snap(b.y)), t);
}
