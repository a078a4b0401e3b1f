// gpu_shared.h's records on the C++ side, with their std430 sizes and offsets checked.
#pragma once
#include <cstddef>

#include "gpu_shared.h"

namespace ro::gpu {

static_assert(sizeof(GpuParams) == 68);
static_assert(offsetof(GpuParams, work_count) == 28 && offsetof(GpuParams, background) == 36);
static_assert(offsetof(GpuParams, clip_capacity) == 40 && offsetof(GpuParams, guard_band) == 44);
static_assert(offsetof(GpuParams, first_triangle) == 48 && offsetof(GpuParams, work_front) == 52);
static_assert(offsetof(GpuParams, small_edge_extent) == 60 && offsetof(GpuParams, near_w) == 64);

static_assert(sizeof(mat4) == 64 && alignof(GpuObject) <= 16);
static_assert(offsetof(GpuObject, to_light_frame) == 64);
static_assert(offsetof(GpuObject, normal_to_light_frame) == 128);
static_assert(offsetof(GpuObject, light_position) == 192);
static_assert(offsetof(GpuObject, diffuse) == 208);
static_assert(offsetof(GpuObject, intensity) == 224);
static_assert(offsetof(GpuObject, first_vertex) == 240);
static_assert(offsetof(GpuObject, texel_offset) == 256);
static_assert(offsetof(GpuObject, wire_colour) == 268);
static_assert(offsetof(GpuObject, tile_bit) == 272);
static_assert(sizeof(GpuObject) == 288);
// A whole box's tiles fit the raster's 32-bit mask of them (rasterizer.comp's tiles_mine).
static_assert(WHOLE_BOX_TILES * WHOLE_BOX_TILES <= 32);  // a multiple of 16, the std430 alignment of mat4

static_assert(offsetof(GpuVertex, colour) == 12 && offsetof(GpuVertex, uv) == 24);
static_assert(sizeof(GpuVertex) == 32);

static_assert(sizeof(GpuTriangle) == 128);  // TRIANGLE_WORDS uvec4

static_assert(offsetof(GpuClipPart, y) == 24 && offsetof(GpuClipPart, area2) == 48);
static_assert(offsetof(GpuClipPart, bias) == 56 && offsetof(GpuClipPart, min_x) == 68);
static_assert(offsetof(GpuClipPart, weights) == 84 && offsetof(GpuClipPart, triangle) == 120);
static_assert(sizeof(GpuClipPart) == 128);
static_assert(CLIP_MAX_TRIANGLES <= (1 << KEY_PART_BITS), "fan index fits the depth key");

static_assert(LOCAL_SIZE == 64, "common.glsl's local_size_x");
static_assert((1 << TILE_SHIFT) == TILE_SIZE);
static_assert(MAX_FRAMEBUFFER_SIDE / TILE_SIZE <= 0x10000, "tile coordinates are packed in 16 bits");

}  // namespace ro::gpu
