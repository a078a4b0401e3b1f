// The frame plan and the gpu's choices as the shaders read them: one bit each of
// specialization constant 5 (common.glsl's PLAN_*, where each is explained).
#pragma once
#include <cstdint>

namespace ro::gpu {

constexpr std::uint32_t PLAN_DEPTH_TEST = 1, PLAN_NEAR_FAR = 2, PLAN_VERTEX_LIGHTING = 4, PLAN_WRITE_DEPTH = 8,
                        PLAN_WRITE_IDS = 16, PLAN_WRITE_TEXELS = 32, PLAN_BARYCENTRICS = 64, PLAN_EDGES64 = 128,
                        PLAN_TILED_RESOLVE = 256, PLAN_WIRE_RESOLVE = 512, PLAN_FACE_LIGHTING = 1024,
                        PLAN_TEXTURE = 2048, PLAN_RESOLVE = 4096, PLAN_WHOLE_BOXES = 8192, PLAN_FUSED_BINNING = 16384,
                        PLAN_WIDE_RESOLVE = 32768, PLAN_ROW_RUNS = 65536,
                        PLAN_LEAN_RECORDS = 131072, PLAN_SPLIT_TILES = 262144, PLAN_QUAD_STORES = 524288,
                        PLAN_KEYED_COPIES = 1048576, PLAN_ALL = 0x1fffff;

}  // namespace ro::gpu
