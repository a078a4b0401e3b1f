#version 450
#extension GL_GOOGLE_include_directive : require
// Triangle setup (cpu/triangle_setup.cpp): snap to fixed point, cull in the same fixed order,
// count each cull on the device, and prepare edge biases, the bounding box and the faceted colour.
#include "common.glsl"

void main() {
  const uint t = linear_id();
  if (t >= params.triangle_count) return;
  const uint oi = object_of_triangle(t);
  const GpuObject o = objects[oi];
  uint vi[3] = uint[3](indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]);
  vec3 w[3];
  for (int i = 0; i < 3; ++i) w[i] = vec3_of(vertices[vi[i]].window);
  triangles[t].flags = 0u;
  triangles[t].object = oi;
  // outside: beyond the guard band the edge products could overflow int64
  if (!inside_guard_band(w[0]) || !inside_guard_band(w[1]) || !inside_guard_band(w[2])) {
    atomicAdd(counters[COUNTER_GUARD_BAND], uint64_t(1));
    return;
  }
  i64vec2 v[3];
  for (int i = 0; i < 3; ++i) v[i] = i64vec2(snap(w[i].x), snap(w[i].y));
  const int64_t area2 = edge_function(v[0], v[1], v[2]);
  if (area2 == 0) {  // degenerate: zero area after snapping
    atomicAdd(counters[COUNTER_DEGENERATE], uint64_t(1));
    return;
  }
  if (area2 < 0) {  // back-facing: clockwise on screen
    atomicAdd(counters[COUNTER_BACK_FACING], uint64_t(1));
    return;
  }
  for (int i = 0; i < 3; ++i) {
    triangles[t].x[i] = v[i].x;
    triangles[t].y[i] = v[i].y;
    // edge i runs from v[i+1] to v[i+2], so e_i is the weight of vertex i
    triangles[t].bias[i] = int(edge_bias(v[(i + 1) % 3], v[(i + 2) % 3]));
    triangles[t].v[i] = vi[i];
    triangles[t].z[i] = w[i].z;
  }
  triangles[t].area2 = area2;
  triangles[t].min_x = box_first(v[0].x, v[1].x, v[2].x);
  triangles[t].min_y = box_first(v[0].y, v[1].y, v[2].y);
  triangles[t].max_x = box_last(v[0].x, v[1].x, v[2].x, int(params.width));
  triangles[t].max_y = box_last(v[0].y, v[1].y, v[2].y, int(params.height));
  if (params.mode == 2u || params.mode == 5u) {  // faceted, texture-faceted
    vec3 p[3];
    for (int i = 0; i < 3; ++i) {
      const uint k = vi[i];
      p[i] = vec3(positions[3 * k], positions[3 * k + 1], positions[3 * k + 2]);
    }
    const vec3 c = faceted_lambert(o.to_light_frame, vec3_of4(o.light_position), vec3_of4(o.diffuse),
                                   vec3_of4(o.intensity), p[0], p[1], p[2]);
    triangles[t].faceted[0] = c.x;
    triangles[t].faceted[1] = c.y;
    triangles[t].faceted[2] = c.z;
  }
  triangles[t].flags = TRIANGLE_KEPT;
}
