// Records shared between the vk-raster host code (gpu/vk_raster*.cpp) and its graphics shaders
// (shaders/vk_raster*.vert, *.frag), declared once and read as C++ and GLSL. 4-byte scalars only,
// so the C++ and GLSL layouts agree; gpu/vk_raster_pipeline.cpp static_asserts the sizes.
#ifndef RASTER_VK_RASTER_SHARED_H
#define RASTER_VK_RASTER_SHARED_H

#include "raster_shared.h"

#ifdef __cplusplus
namespace ro::gpu {
using ro::uint;
#endif

// Push constants of every draw (one draw per object).
struct VkRasterPush {
  // 2^-k with 2^k >= the framebuffer's sides: gl_Position.xy = window.xy * inv_half, and the
  // viewport (-2^k, -2^k, 2^(k+1), 2^(k+1)) maps it back; both are exact power-of-two scalings.
  float inv_half;
  uint first_triangle;   // the object's global index of triangle 0 (gl_PrimitiveID is per draw)
  uint texel_offset;     // the object's texture in the texel buffer
  uint texture_width;    // 0: no texture (texels are white)
  uint texture_height;
  uint wire_colour;      // pack_rgb(diffuse), wireframe
  uint pad0;
  uint pad1;
};

// A triangle vertex: window x, Vulkan framebuffer y (H - y, the y flip) and z, the Gouraud
// colour and the texture coordinates, all from the contract's vertex stage. Perspective frames
// give the homogeneous x w, (H - y) w, z w and w (1 when orthographic), and the driver clips and divides.
struct VkRasterVertex {
  float x, y, z, w;
  float r, g, b;
  float u, v;
};

// A wireframe line end: the centre of the snapped end pixel, Vulkan framebuffer frame, and the
// global triangle index of its outline.
struct VkRasterLineVertex {
  float x, y;
  uint triangle;
  uint pad;
};

// Descriptor bindings (set 0, fragment stage).
RO_CONST uint VKR_BINDING_TEXELS = 0u;   // uint[]: r | g << 8 | b << 16, textures packed once
RO_CONST uint VKR_BINDING_FACETED = 1u;  // float[3 * global triangle]: the faceted Lambert colour

#ifdef __cplusplus
}  // namespace ro::gpu
#endif
#endif  // RASTER_VK_RASTER_SHARED_H
