// vk-raster: the triangles' vertex shader. The window coordinates come from the contract's
// vertex stage (host); this only scales x and y by 2^-k, which the viewport undoes exactly
// (gpu/vk_raster_pipeline.cpp), so the driver rasterizes the contract's window positions.
#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "vk_raster_shared.h"

layout(push_constant, std430) uniform Push { VkRasterPush push; };

layout(location = 0) in vec3 window;  // x, H - y (Vulkan's y-down framebuffer), z
layout(location = 1) in vec3 colour;  // Gouraud: Lambert at the vertex
layout(location = 2) in vec2 uv;

// Orthographic, w = 1: interpolation is linear in the window either way; noperspective says so.
layout(location = 0) noperspective out vec3 v_colour;
layout(location = 1) noperspective out vec2 v_uv;

void main() {
  precise float x = window.x * push.inv_half;
  precise float y = window.y * push.inv_half;
  gl_Position = vec4(x, y, window.z, 1.0);
  v_colour = colour;
  v_uv = uv;
}
