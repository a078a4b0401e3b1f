// vk-raster: the triangles' vertex shader. The window coordinates come from the contract's
// vertex stage (host); this only scales x and y by 2^-k, which the viewport undoes exactly
// (gpu/vk_raster_pipeline.cpp), so the driver rasterizes the contract's window positions.
#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "vk_raster_shared.h"

layout(push_constant, std430) uniform Push { VkRasterPush push; };

layout(location = 0) in vec4 window;  // x, H - y (Vulkan's y-down framebuffer), z; w (perspective)
layout(location = 1) in vec3 colour;  // Gouraud: Lambert at the vertex
layout(location = 2) in vec2 uv;

// Orthographic, w = 1: interpolation is linear in the window either way; noperspective says so.
// Perspective (compiled with -DPERSPECTIVE): the driver clips in clip space, divides and
// interpolates perspective-correct.
#ifdef PERSPECTIVE
layout(location = 0) smooth out vec3 v_colour;
layout(location = 1) smooth out vec2 v_uv;
#else
layout(location = 0) noperspective out vec3 v_colour;
layout(location = 1) noperspective out vec2 v_uv;
#endif

void main() {
  precise float x = window.x * push.inv_half;
  precise float y = window.y * push.inv_half;
#ifdef PERSPECTIVE
  gl_Position = vec4(x, y, window.z, window.w);
#else
  gl_Position = vec4(x, y, window.z, 1.0);
#endif
  v_colour = colour;
  v_uv = uv;
}
