// vk-raster: the wireframe's vertex shader. Line ends are the centres of the contract's snapped
// end pixels (host), scaled by 2^-k as in vk_raster.vert.
#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "vk_raster_shared.h"

layout(push_constant, std430) uniform Push { VkRasterPush push; };

layout(location = 0) in vec2 position;  // Vulkan framebuffer frame
layout(location = 1) in uint triangle;  // global index of the outline's triangle

layout(location = 0) flat out uint v_triangle;

void main() {
  precise float x = position.x * push.inv_half;
  precise float y = position.y * push.inv_half;
  gl_Position = vec4(x, y, 0.0, 1.0);
  v_triangle = triangle;
}
