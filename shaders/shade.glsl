// Shading of one fragment (cpu/shading.h), shared by the resolve (shading.comp), which shades
// each pixel's depth-test winner, and the raster (rasterizer.comp), which shades each fragment
// itself where the plan proved one fragment a pixel and only colour is asked for. Both run these
// same functions on the same inputs, so their colours are the same bit for bit.
// Needs common.glsl.

// The mode is a specialization constant, one pipeline per mode: llvmpipe runs both sides of a
// branch under a mask, so a run-time mode switch would cost every mode's shading at every pixel.
layout(constant_id = 0) const uint MODE = 1u;  // (constant 1, CLIPPING, is in common.glsl)

bool mode_textured() { return MODE >= 4u; }
// PLAN_TEXTURE cleared in a texture mode: every object this pipeline draws has no texture, so
// every texel is white (the split tiles' shading raster, gpu_renderer.cpp).
bool texture_sampled() { return mode_textured() && planned(PLAN_TEXTURE); }
bool mode_gouraud() { return MODE == 3u || MODE >= 6u; }
bool mode_faceted() { return MODE == 2u || MODE == 5u; }

// What the mode shades with, from triangle t's shade record (gpu_shared.h's SHADE_RECORD), a few
// vector loads; only the words the mode reads are loaded (MODE is a constant).
struct ShadeInputs {
  vec4 uv01;          // u0 v0 u1 v1
  vec2 uv2;           // u2 v2
  uvec2 texture_size; // width, height; width 0: no texture
  uint texture_offset;
  vec3 colour[3];     // the vertex colours
  vec3 faceted;       // the face's colour
};

ShadeInputs shade_inputs(uint t) {
  ShadeInputs s;
  const uint r = SHADE_RECORD * t;
  s.texture_size = uvec2(0u);
  if (texture_sampled()) {
    s.texture_offset = shade_word(r + 1u).w;
    s.uv01 = uintBitsToFloat(shade_word(r + 2u));
    const uvec4 w3 = shade_word(r + 3u);
    s.uv2 = uintBitsToFloat(w3.xy);
    s.texture_size = w3.zw;
  }
  if (mode_gouraud())
    for (uint k = 0u; k < 3u; ++k) s.colour[k] = uintBitsToFloat(shade_word(r + 4u + k).xyz);
  if (mode_faceted()) s.faceted = faceted_of(t);
  return s;
}

// Point-sampled texel (cpu/shading.h's texel_at, texel_colour); white without a texture.
// `index` gets the texel's T*width + S, or stays ID_NONE.
vec3 texel_at(ShadeInputs s, vec3 w, inout uint index) {
  const uint width = s.texture_size.x, height = s.texture_size.y;
  if (!texture_sampled() || width == 0u) return vec3(1.0);
  const vec2 uv = vec2(interpolate(s.uv01.x, s.uv01.z, s.uv2.x, w), interpolate(s.uv01.y, s.uv01.w, s.uv2.y, w));
  const int si = texel_index(uv.x, int(width));
  const int ti = texel_index(uv.y, int(height));
  index = uint(ti) * width + uint(si);
  const uint c = texel_word(s.texture_offset + index);
  return vec3(texel_channel(c & 0xffu), texel_channel((c >> 8) & 0xffu), texel_channel((c >> 16) & 0xffu));
}

vec3 gouraud_at(ShadeInputs s, vec3 w) { return interpolate3(s.colour[0], s.colour[1], s.colour[2], w); }

// The fragment's colour in this mode, at weights w and depth z (filled modes only).
vec3 shade_fragment(ShadeInputs s, vec3 w, float z, inout uint texel) {
  if (perspective_frame()) w = perspective_weights(w);  // the weights were b / w
  switch (MODE) {
    case 1u: return vec3(z);                                           // depth
    case 2u: return s.faceted;                                         // faceted
    case 3u: return gouraud_at(s, w);                                  // smooth
    case 4u: return texel_at(s, w, texel);                             // texture
    case 5u: return modulate(texel_at(s, w, texel), s.faceted);        // texture-faceted
    case 6u: case 7u: return modulate(texel_at(s, w, texel), gouraud_at(s, w));  // texture-smooth, multi-object
  }
  return vec3(1.0);
}
