// Records shared between the Vulkan host code (gpu/) and the compute shaders (shaders/*.comp):
// declared once here, read as C++ and as GLSL (std430 layout). The C++ side checks every size
// and offset with static_assert (gpu/gpu_layout.h), so the two cannot drift apart.
//
// Only 4- and 8-byte scalars, scalar arrays and mat4 are used (no vec3, whose std430 alignment
// of 16 differs from glm's 4), so the C++ and the std430 layouts agree field for field.
#ifndef RASTER_GPU_SHARED_H
#define RASTER_GPU_SHARED_H

#include "raster_shared.h"

#ifdef __cplusplus
namespace ro::gpu {
using ro::int64_t;
using ro::mat4;
using ro::uint;
#endif

// Threads per workgroup of every 1-D stage.
RO_CONST uint LOCAL_SIZE = 64u;
// Workgroups per row of a 1-D dispatch; more are laid out as further rows (gl_WorkGroupID.y),
// since maxComputeWorkGroupCount[0] is only guaranteed to be 65535.
RO_CONST uint DISPATCH_ROW_GROUPS = 32768u;

// Binning: a kept triangle gets one work item per TILE_SIZE x TILE_SIZE screen tile its pixel
// bounding box touches; one raster thread then walks the box inside that tile. A 3-pixel
// triangle costs one thread, a full-screen one ~5700 threads of at most 256 pixels each.
RO_CONST int TILE_SIZE = 16;
RO_CONST int TILE_SHIFT = 4;

// Descriptor bindings (set 0), one layout for every pipeline.
RO_CONST uint BINDING_OBJECTS = 0u;       // GpuObject[]
RO_CONST uint BINDING_POSITIONS = 1u;     // float[3 * vertices], model frame
RO_CONST uint BINDING_NORMALS = 2u;       // float[3 * vertices]
RO_CONST uint BINDING_UVS = 3u;           // float[2 * vertices]
RO_CONST uint BINDING_INDICES = 4u;       // uint[3 * triangles], global vertex indices
RO_CONST uint BINDING_VERTICES_OUT = 5u;  // GpuVertex[vertices]
RO_CONST uint BINDING_SETUP = 6u;         // GpuTriangle[triangles]
RO_CONST uint BINDING_COUNTERS = 7u;      // uint64[COUNTER_COUNT] (64-bit: a sum of tile counts cannot wrap)
RO_CONST uint BINDING_WORK = 8u;          // uint[2 * capacity]: (triangle, tile_y << 16 | tile_x)
RO_CONST uint BINDING_DEPTH_KEYS = 9u;    // uint64[pixels]
RO_CONST uint BINDING_COLOUR = 10u;       // uint[pixels], RGBA8
RO_CONST uint BINDING_DEPTH = 11u;        // float[pixels]
RO_CONST uint BINDING_ID = 12u;           // uint[pixels]
RO_CONST uint BINDING_TEXELS = 13u;       // uint[all textures' texels], RGB8 packed, R low
RO_CONST uint BINDING_WIRE_LAST = 14u;    // uint[pixels]: largest global index plotted (wireframe)
RO_CONST uint BINDING_TEXEL = 15u;        // uint[pixels]: the winner's texel T*width + S, or ID_NONE
RO_CONST uint BINDING_CLIP_PARTS = 16u;   // GpuClipPart[clip_capacity]: fan triangles of clipped triangles
RO_CONST uint BINDING_TILES = 17u;        // uint[TILES_HEADER + 2 * tiles]: the touched tiles (below)
RO_CONST uint BINDING_SHADE = 18u;        // uvec4[SHADE_RECORD * triangles]: what the resolve reads (below)
RO_CONST uint BINDING_COUNT = 19u;
// Six of them again, read-only, as uniform texel buffers (set 0, bindings BINDING_COUNT + k):
// llvmpipe fetches a texel buffer for all lanes with one vector gather, where it walks a storage
// buffer's load lane by lane (docs/gpu.md). Written through the storage binding (setup), read
// through the view (raster, resolve) in a later dispatch.
RO_CONST uint VIEW_SHADE = 0u;   // BINDING_SHADE as R32G32B32A32_UINT: one shade word a texel
RO_CONST uint VIEW_SETUP = 1u;   // BINDING_SETUP as R32G32B32A32_UINT: one GpuTriangle word a texel
RO_CONST uint VIEW_TEXELS = 2u;  // BINDING_TEXELS as R32_UINT: one texel a texel
RO_CONST uint VIEW_VERTICES = 3u;  // BINDING_VERTICES_OUT as R32G32B32A32_UINT: one vertex word a texel
RO_CONST uint VIEW_WORK = 4u;    // BINDING_WORK as R32G32_UINT: one work item a texel
RO_CONST uint VIEW_INDICES = 5u;  // BINDING_INDICES as R32_UINT
RO_CONST uint VIEW_POSITIONS = 6u;  // BINDING_POSITIONS as R32_UINT (float bits)
RO_CONST uint VIEW_NORMALS = 7u;    // BINDING_NORMALS likewise
RO_CONST uint VIEW_UVS = 8u;        // BINDING_UVS likewise
RO_CONST uint VIEW_COUNT = 9u;

// The resolve's per-triangle record, SHADE_RECORD uvec4s written by setup: llvmpipe loads a
// storage buffer lane by lane, one loop per load instruction, so a vector load of four values
// costs about what one scalar load does. [0] x0 y0 x1 y1 and [1] x2 y2 area2 as 32-bit
// integers (snapped coordinates in the guard band fit; the area2 is read only where every triangle
// is small, the 64-bit path recomputes it) and the texture's texel offset, [2] u0 v0
// u1 v1, [3] u2 v2 and the texture's width and height (0: none), [4..6] the vertex colours, [7]
// the faceted colour (floats as their bits).
RO_CONST uint SHADE_RECORD = 8u;

// The tiled resolve (PLAN_TILED_RESOLVE): binning marks each TILE_SIZE^2 tile a work item lands
// in and lists it once; the resolve then runs one workgroup row per listed tile, by an indirect
// dispatch whose command is the buffer's first three words, and every other pixel keeps the
// background the host filled in. Words: [0] listed tiles (the command's x), [1] TILE_SIZE^2 /
// LOCAL_SIZE (its y; a quarter of that where the resolve takes four pixels an invocation,
// PLAN_WIDE_RESOLVE), [2] 1 (its z), [3] unused, [4..6] the keyed raster's command and [7] its
// copied items (PLAN_KEYED_COPIES, below); then one flag per tile (row-major, tiles_x a row),
// then the list, each entry tile_y << 16 | tile_x.
RO_CONST uint TILES_HEADER = 8u;
RO_CONST uint TILES_KEYED_COMMAND = 4u;
RO_CONST uint TILES_KEYED_COPIES = 7u;
// Split tiles (PLAN_SPLIT_TILES, a depth-tested frame where some object covers each pixel at most
// once): a tile's flag is the OR of the tile_bit of every object with an item in it, bit i for
// such an object i < 30, TILE_KEYED for any other. A tile whose flag is one bit below
// TILE_KEYED is one such object's alone: its pixels get one fragment each, which the raster
// shades and stores with no depth test; the other touched tiles are keyed and resolved as
// usual, listed by tile_list.comp once every flag is known. Such an object's work items are
// written from the work buffer's end (COUNTER_BACK_ITEMS counts them), since no other object's
// item can be in a tile its alone: the shading raster runs over those only, the keyed one over
// both ends (GpuParams::work_front). With PLAN_KEYED_COPIES, the keyed one runs over the front and
// the back items the shading raster copied after it because they reach a keyed tile: the copies
// follow the front (GpuParams::copies_first), counted in the tile buffer's word 7, and the keyed
// raster's indirect command (words 4-6, its x a group per LOCAL_SIZE items) grows with them, so
// its grid is the device's count (the host's bound would leave whole vectors masked).
RO_CONST uint TILE_KEYED = 0x40000000u;
RO_CONST uint TILE_OBJECT_BITS = 30u;

// Device counters (BINDING_COUNTERS). WORK_ITEMS and CLIP_PARTS count every item the binning and
// setup stages wanted to write, also those beyond their buffers' capacity, so the host can grow
// the buffers and re-run.
RO_CONST uint COUNTER_BACK_FACING = 0u;
RO_CONST uint COUNTER_DEGENERATE = 1u;
RO_CONST uint COUNTER_OUTSIDE = 2u;      // wholly beyond the guard band after clipping
RO_CONST uint COUNTER_WORK_ITEMS = 3u;
RO_CONST uint COUNTER_CLIPPED = 4u;      // triangles clipped to the guard band
RO_CONST uint COUNTER_NON_FINITE = 5u;
RO_CONST uint COUNTER_CLIP_PARTS = 6u;   // GpuClipPart records wanted
RO_CONST uint COUNTER_LARGE_EDGES = 7u;  // kept triangles wider or taller than params.small_edge_extent
RO_CONST uint COUNTER_BACK_ITEMS = 8u;  // work items of single-cover objects, from the work buffer's end (split tiles)
RO_CONST uint COUNTER_NEAR = 9u;  // perspective: triangles clipped to the near plane
RO_CONST uint COUNTER_COUNT = 10u;

// A kept triangle whose snapped vertices span at most E fixed-point units in x and in y has every
// edge value the rasterizer and the resolve compute inside 31 bits: every sample they evaluate
// lies within E + 2 pixels (E + 2^(N+1) units at N subpixel bits) of each vertex, so
// |e| <= 2 E (E + 2^(N+1)) < 2^31; and each step, at most E 2^N, stays below 2^23, the range
// first_inside's proof covers. A frame where every kept triangle is this small can use 32-bit
// edge arithmetic, the same integers (docs/numerics.md, "Leaving out"). E for N bits is
// small_edge_extent(N) (the host's; setup reads it as params.small_edge_extent): 32512 units
// (127 pixels) at the contract's 8, 2047 pixels at 4, half a pixel at 12, 1/512 at 16.
#ifdef __cplusplus
constexpr int small_edge_extent(int bits) {
  const std::int64_t two_pixels = std::int64_t(2) << bits;
  auto fits = [&](std::int64_t e) { return 2 * e * (e + two_pixels) < (std::int64_t(1) << 31); };
  std::int64_t lo = 0, hi = ((std::int64_t(1) << 23) - 1) >> bits;  // the step bound
  while (lo < hi) {  // the largest e <= hi that fits (fits(0) holds; fits falls as e grows)
    const std::int64_t mid = (lo + hi + 1) / 2;
    if (fits(mid)) lo = mid;
    else hi = mid - 1;
  }
  return int(lo);
}
static_assert(small_edge_extent(8) == 32512 && small_edge_extent(4) == 32752);
#endif

// Triangle setup flags.
RO_CONST uint TRIANGLE_KEPT = 1u;      // front-facing and non-degenerate
RO_CONST uint TRIANGLE_CLIPPED = 2u;   // drawn as parts clip_first .. clip_first + parts - 1
RO_CONST uint TRIANGLE_PARTS_SHIFT = 8u;  // flags >> TRIANGLE_PARTS_SHIFT: its number of parts

// A work item's triangle field: a triangle index, or with this bit a GpuClipPart index.
RO_CONST uint WORK_CLIP_PART = 0x80000000u;
// A work item's tile field (tile_y << 16 | tile_x) with this bit: the box's first tile, and the
// raster walks the whole box, at most TILE_SIZE x TILE_SIZE pixels, whatever tiles it straddles
// (PLAN_WHOLE_BOXES: a small triangle is one work item, not one in each of up to four tiles).
RO_CONST uint WORK_WHOLE_BOX = 0x80000000u;
// The largest box (in pixels, each side) walked whole, and the most tiles a side it straddles.
RO_CONST int WHOLE_BOX_SIZE = 32;
RO_CONST int WHOLE_BOX_TILES = (WHOLE_BOX_SIZE - 2) / TILE_SIZE + 2;
// The depth key's low word is (triangle << KEY_PART_BITS) | fan index, so ties go to the earlier
// triangle and, within a clipped one, the earlier fan triangle, as the CPU's drawing order.
RO_CONST uint KEY_PART_BITS = 3u;  // CLIP_MAX_TRIANGLES <= 8
RO_CONST uint MAX_GPU_TRIANGLES = 0x1fffffffu;  // 2^32 >> KEY_PART_BITS, less one for ID_NONE

// Push constants: the same block for every pipeline.
struct GpuParams {
  uint width;
  uint height;
  uint mode;            // ro::Mode
  uint object_count;
  uint vertex_count;    // all objects
  uint triangle_count;  // all objects
  uint work_capacity;   // work items the work buffer holds
  uint work_count;      // raster: work items to process (<= work_capacity)
  uint tiles_x;
  uint background;      // pack_rgb(scene background)
  uint clip_capacity;   // GpuClipPart records the clip buffer holds
  float guard_band;     // pixels: GUARD_BAND_PIXELS in the contract; the fixed variants' own otherwise
  uint first_triangle;  // wireframe: its dispatch's first triangle (outlines drawn object by object)
  uint work_front;      // raster: of its work_count items, those from the buffer's start (the rest from its end)
  uint copies_first;    // split tiles' keyed copies: the front's item count, where the copies start
  int small_edge_extent;  // small_edge_extent(SUBPIXEL_BITS), above
  float near_w;           // perspective: the near plane's clip w (raster_shared.h's clip_perspective); 0: orthographic
};

// One object: its composed matrices (from scene/transforms, composed on the host), lighting,
// and where its vertices, triangles and texture lie in the concatenated buffers.
struct GpuObject {
  mat4 model_to_window;
  mat4 to_light_frame;
  mat4 normal_to_light_frame;
  float light_position[4];  // xyz in the lighting frame
  float diffuse[4];         // xyz
  float intensity[4];       // xyz
  uint first_vertex;
  uint vertex_count;
  uint first_triangle;
  uint triangle_count;
  uint texel_offset;  // into BINDING_TEXELS
  uint texture_width;  // 0: no texture (or no UVs): white texels
  uint texture_height;
  uint wire_colour;  // pack_rgb(diffuse)
  uint tile_bit;     // what binning marks in each tile this object's items touch (TILES_HEADER)
  uint pad[3];       // (a multiple of 16 bytes, as std430 lays the array out)
};

// Vertex stage output, as cpu/vertex_stage.h's WindowVertex.
struct GpuVertex {
  float window[3];
  float colour[3];
  float uv[2];
};

// Triangle setup output, as cpu/triangle_setup.h's TriangleSetup plus what shading needs:
// common.glsl's Triangle, stored as TRIANGLE_WORDS uvec4 words, so that each stage reads what
// it needs in a few vector loads (llvmpipe walks the lanes once per load instruction):
//   [0] x0 x1  [1] x2 y0  [2] y1 y2  (int64 each: low, high word; snapped, SUBPIXEL_BITS fraction)
//   [3] area2 (int64), bias0, bias1  (edge i covers a sample when e_i >= bias[i])
//   [4] min_x, min_y, max_x, max_y   (the pixel bounding box clamped to the target)
//   [5] flags, clip_first, bias2, v0 (TRIANGLE_KEPT, ...; clipped: its first GpuClipPart)
//   [6] v1, v2, z0, z1               (global vertex indices, window depths as float bits)
//   [7] z2
RO_CONST uint TRIANGLE_WORDS = 8u;
struct GpuTriangle {
  uint words[4 * TRIANGLE_WORDS];
};

// One fan triangle of a triangle clipped to the guard band (cpu/triangle_setup.h's ClippedSetup).
struct GpuClipPart {
  int64_t x[3];  // snapped window positions
  int64_t y[3];
  int64_t area2;
  int bias[3];
  int min_x;
  int min_y;
  int max_x;
  int max_y;
  float weights[9];  // the source triangle's barycentric weights at vertex i: weights[3i .. 3i+2]
  uint triangle;     // the source triangle's global index
  uint fan_index;    // k in the fan: the depth key's low bits
};

#ifdef __cplusplus
}  // namespace ro::gpu
#endif
#endif  // RASTER_GPU_SHARED_H
