// vk-raster: the wireframe's fragment shader, drawn in two passes over the same lines. The colour
// pass (no depth test) keeps the last line drawn, as the cpu does; the id pass keeps the smallest
// global index where outlines cross, as the cpu's id buffer does, with the depth test as a
// minimum: depth = index * 2^-24 (exact for indices below 2^24), strictly less wins.
#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "vk_raster_shared.h"

layout(push_constant, std430) uniform Push { VkRasterPush push; };

layout(location = 0) flat in uint v_triangle;

layout(location = 0) out uint out_colour;
layout(location = 1) out uint out_id;
layout(location = 2) out uint out_texel;

void main() {
  out_colour = push.wire_colour;
  out_id = v_triangle;
  out_texel = ID_NONE;
  gl_FragDepth = float(v_triangle) * (1.0 / 16777216.0);
}
