#version 450
#extension GL_GOOGLE_include_directive : require
// Resolve and shade (cpu/shading.h): per pixel, decode the depth test's winner, recompute its
// edge functions directly at the pixel centre (equal to the rasterizer's stepped values, being
// exact integers), and shade with the shared equations; write colour, depth and id.
// Wireframe: colour of the last (largest-index) outline drawn, id from the atomicMin, depth 1.
#include "common.glsl"

vec3 texel_at(GpuObject o, vec2 uv) {
  const int s = texel_index(uv.x, int(o.texture_width));
  const int t = texel_index(uv.y, int(o.texture_height));
  const uint c = texels[o.texel_offset + uint(t) * o.texture_width + uint(s)];
  return vec3(texel_channel(c & 0xffu), texel_channel((c >> 8) & 0xffu), texel_channel((c >> 16) & 0xffu));
}

void main() {
  const uint p = linear_id();
  if (p >= params.width * params.height) return;
  if (params.mode == 0u) {  // wireframe
    const uint id = id_out[p];
    colour_out[p] = id == ID_NONE ? params.background : objects[object_of_triangle(wire_last[p])].wire_colour;
    depth_out[p] = 1.0;
    return;
  }
  const uint t = uint(depth_keys[p] & uint64_t(0xffffffffu));
  if (t == ID_NONE) {
    colour_out[p] = params.background;
    depth_out[p] = 1.0;
    id_out[p] = ID_NONE;
    return;
  }
  const int x = int(p % params.width), y = int(p / params.width);
  const i64vec2 c = i64vec2(pixel_centre(x), pixel_centre(y));
  i64vec2 v[3];
  for (int k = 0; k < 3; ++k) v[k] = i64vec2(triangles[t].x[k], triangles[t].y[k]);
  const int64_t e0 = edge_function(v[1], v[2], c);
  const int64_t e1 = edge_function(v[2], v[0], c);
  const int64_t e2 = edge_function(v[0], v[1], c);
  const vec3 w = barycentric(e0, e1, e2, triangles[t].area2);
  const float z = interpolate(triangles[t].z[0], triangles[t].z[1], triangles[t].z[2], w);
  const GpuObject o = objects[triangles[t].object];
  const GpuVertex a0 = vertices[triangles[t].v[0]];
  const GpuVertex a1 = vertices[triangles[t].v[1]];
  const GpuVertex a2 = vertices[triangles[t].v[2]];
  const vec3 faceted = vec3_of(triangles[t].faceted);
  vec3 texel = vec3(1.0);
  if (params.mode >= 4u && o.texture_width != 0u)
    texel = texel_at(o, vec2(interpolate(a0.uv[0], a1.uv[0], a2.uv[0], w),
                             interpolate(a0.uv[1], a1.uv[1], a2.uv[1], w)));
  vec3 gouraud = vec3(0.0);
  if (params.mode == 3u || params.mode >= 6u)
    gouraud = interpolate3(vec3_of(a0.colour), vec3_of(a1.colour), vec3_of(a2.colour), w);
  vec3 colour = vec3(1.0);
  switch (params.mode) {
    case 1u: colour = vec3(z); break;                             // depth
    case 2u: colour = faceted; break;                             // faceted
    case 3u: colour = gouraud; break;                             // smooth
    case 4u: colour = texel; break;                               // texture
    case 5u: colour = modulate(texel, faceted); break;            // texture-faceted
    case 6u: case 7u: colour = modulate(texel, gouraud); break;   // texture-smooth, multi-object
  }
  colour_out[p] = pack_rgb(colour);
  depth_out[p] = z;
  id_out[p] = t;
}
