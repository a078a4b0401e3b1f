// vk-raster: the triangles' fragment shader. Coverage, depth and the attributes come from the
// driver's rasterizer; the shading is the contract's (raster_shared.h), per mode (specialization
// constant 0), written as the packed colour, the global triangle id and the texel index.
#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "vk_raster_shared.h"

layout(constant_id = 0) const uint MODE = 3u;  // scene/mode.h's Mode

layout(push_constant, std430) uniform Push { VkRasterPush push; };
layout(std430, set = 0, binding = 0) readonly buffer Texels { uint texels[]; };
layout(std430, set = 0, binding = 1) readonly buffer Faceted { float faceted[]; };

#ifdef PERSPECTIVE
layout(location = 0) smooth in vec3 v_colour;
layout(location = 1) smooth in vec2 v_uv;
#else
layout(location = 0) noperspective in vec3 v_colour;
layout(location = 1) noperspective in vec2 v_uv;
#endif

layout(location = 0) out uint out_colour;  // pack_rgb
layout(location = 1) out uint out_id;      // global triangle index
layout(location = 2) out uint out_texel;   // T * width + S, or ID_NONE

// Point-sampled texel (cpu/shading.h's texel_at and texel_colour); white without a texture.
vec3 texel_rgb() {
  if (push.texture_width == 0u) return vec3(1.0);
  const int s = texel_index(v_uv.x, int(push.texture_width));
  const int t = texel_index(v_uv.y, int(push.texture_height));
  out_texel = uint(t) * push.texture_width + uint(s);
  const uint c = texels[push.texel_offset + out_texel];
  return vec3(texel_channel(c & 0xffu), texel_channel((c >> 8) & 0xffu), texel_channel((c >> 16) & 0xffu));
}

vec3 faceted_rgb(uint triangle) {
  return vec3(faceted[3u * triangle], faceted[3u * triangle + 1u], faceted[3u * triangle + 2u]);
}

void main() {
  const uint triangle = push.first_triangle + uint(gl_PrimitiveID);
  out_id = triangle;
  out_texel = ID_NONE;
  vec3 c = vec3(1.0);
  if (MODE == 1u) c = vec3(gl_FragCoord.z);  // depth: the driver's interpolated (and tested) z
  else if (MODE == 2u) c = faceted_rgb(triangle);
  else if (MODE == 3u) c = v_colour;
  else if (MODE == 4u) c = texel_rgb();
  else if (MODE == 5u) c = modulate(texel_rgb(), faceted_rgb(triangle));
  else if (MODE == 6u || MODE == 7u) c = modulate(texel_rgb(), v_colour);
  out_colour = pack_rgb(c);
}
