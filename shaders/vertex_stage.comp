#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex stage (cpu/vertex_stage.cpp): model frame -> window coordinates with the host-composed
// model-to-window matrix, and the Gouraud colour of each vertex, by the shared equations (or,
// faceted, the vertex in the lighting frame: common.glsl's light_frame_vertices()).
#include "common.glsl"

void main() {
  const uint i = linear_id();
  if (i >= params.vertex_count) return;
  const GpuObject o = objects[object_of_vertex(i)];
  const vec3 p = model_position(i);
  const vec3 n = model_normal(i);
  const vec3 w = transform_point(o.model_to_window, p);
  vec3 c = vec3(0.0);
  if (planned(PLAN_VERTEX_LIGHTING))  // only the smooth modes read the colours
    c = vertex_lambert(o.to_light_frame, o.normal_to_light_frame, vec3_of4(o.light_position), vec3_of4(o.diffuse),
                       vec3_of4(o.intensity), p, n);
  else if (light_frame_vertices())
    c = transform_point(o.to_light_frame, p);
  vertex_words[2 * i] = floatBitsToUint(vec4(w, c.x));
  vertex_words[2 * i + 1] = floatBitsToUint(vec4(c.y, c.z, model_uv(i)));
}
