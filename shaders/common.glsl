// Declarations shared by every compute shader: extensions, the shared headers, the one
// descriptor set layout (gpu_shared.h's BINDING_*), the push constants and 1-D dispatch ids.
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require

#include "raster_shared.h"
#include "gpu_shared.h"

layout(local_size_x = 64) in;  // gpu_shared.h's LOCAL_SIZE

layout(push_constant, std430) uniform Params { GpuParams params; };

// Guard-band clipping compiled in (specialization constant 1): the host uses pipelines without
// it until a frame has a triangle beyond the band (gpu_renderer.cpp), since llvmpipe would run
// the clipping code under a mask for every triangle and pixel even when none needs it.
layout(constant_id = 1) const bool CLIPPING = true;

// The study's fixed4-i32 variant (specialization constant 3; cpu/variant_renderer.cpp Fixed32):
// edge functions, areas and steps in 32 bits that wrap, read as two's complement. Off in the
// contract, where every value is the exact int64 one.
layout(constant_id = 3) const bool EDGE32 = false;
// The low 32 bits of v as a signed value, written out: the compiler folded int64_t(int(u)) of a
// uint u into a zero extension (lavapipe), which loses every negative value.
int64_t low32_signed(int64_t v) {
  const int64_t low = v & int64_t(0xffffffffu);
  return low >= (int64_t(1) << 31) ? low - (int64_t(1) << 32) : low;
}
int64_t wrap_edge(int64_t v) { return EDGE32 ? low32_signed(v) : v; }

// The study's float variants (specialization constant 4; cpu/variant_renderer.cpp draw_float):
// 1 float32 edge functions evaluated directly on the unsnapped window coordinates, 2 the same
// stepped by additions from the pixel box's first centre (the seed's method), 3 float64
// evaluated directly, in the modules compiled with FLOAT64_EDGES (gpu/CMakeLists.txt) only, so
// the others never declare the Float64 capability. Their setup records hold the coordinates'
// bits in x[] and y[] and the area's in area2.
layout(constant_id = 4) const uint FLOAT_EDGES = 0u;

// The frame plan (frame/frame_plan.h; specialization constant 5): what this frame leaves out,
// one bit each, kept where set. One pipeline per plan, so nothing left out costs a branch.
layout(constant_id = 5) const uint PLAN = 0x7fu;
const uint PLAN_DEPTH_TEST = 1u, PLAN_NEAR_FAR = 2u, PLAN_VERTEX_LIGHTING = 4u, PLAN_WRITE_DEPTH = 8u,
           PLAN_WRITE_IDS = 16u, PLAN_WRITE_TEXELS = 32u, PLAN_BARYCENTRICS = 64u,
           PLAN_EDGES64 = 128u,  // cleared when every kept triangle is small (gpu_shared.h)
           PLAN_TILED_RESOLVE = 256u,  // resolve only the tiles binning touched (gpu_shared.h)
           PLAN_WIRE_RESOLVE = 512u,  // wireframe ids and last writers, resolved to colour (cleared:
                                      // outlines object by object, colour stored directly)
           PLAN_FACE_LIGHTING = 1024u, PLAN_TEXTURE = 2048u,
           PLAN_RESOLVE = 4096u,  // cleared: the raster shades each fragment and stores its colour (shade.glsl)
           PLAN_WHOLE_BOXES = 8192u,  // a box of at most a tile's size is one work item (gpu_shared.h)
           PLAN_FUSED_BINNING = 16384u,  // setup bins each triangle it keeps (binning.glsl): no binning pass
           PLAN_WIDE_RESOLVE = 32768u,  // the tiled resolve takes four pixels an invocation (shading.comp)
           PLAN_ROW_RUNS = 65536u,  // the raster walks each row's covered run only (rasterizer.comp)
           PLAN_LEAN_RECORDS = 131072u,  // setup records without what the shade record holds (below)
           PLAN_SPLIT_TILES = 262144u,  // tiles one object covers once, shaded in the raster (gpu_shared.h)
           PLAN_QUAD_STORES = 524288u,  // the shading raster stores whole groups of four pixels at once (rasterizer.comp)
           PLAN_KEYED_COPIES = 1048576u;  // split tiles' keyed raster over the front and copies only (gpu_shared.h)
bool planned(uint bit) { return (PLAN & bit) != 0u; }
// A perspective frame (docs/perspective.md): triangles are clipped in clip space, their weights are b / w.
bool perspective_frame() { return params.near_w > 0.0; }
// Faceted without Gouraud: the vertex stage stores each vertex's lighting-frame position where
// the colour would be (vertex word 0's w, word 1's xy), and setup lights each face from those.
bool light_frame_vertices() { return planned(PLAN_FACE_LIGHTING) && !planned(PLAN_VERTEX_LIGHTING); }
#ifdef FLOAT64_EDGES
#define EDGE_T double
#define EDGE_V2 dvec2
int64_t float_record(double v) { return doubleBitsToInt64(v); }
double record_float(int64_t v) { return int64BitsToDouble(v); }
#else
#define EDGE_T float
#define EDGE_V2 vec2
int64_t float_record(float v) { return int64_t(floatBitsToUint(v)); }
float record_float(int64_t v) { return uintBitsToFloat(uint(v & int64_t(0xffffffffu))); }
#endif

EDGE_T edge_f(EDGE_V2 a, EDGE_V2 b, EDGE_V2 p) {
  precise EDGE_T l = (b.x - a.x) * (p.y - a.y);
  precise EDGE_T r = (b.y - a.y) * (p.x - a.x);
  precise EDGE_T e = l - r;
  return e;
}

bool float_top_left(EDGE_V2 a, EDGE_V2 b) { return b.y < a.y || (b.y == a.y && b.x < a.x); }

// Edge k (from vertex k+1 to k+2) at pixel (x, y)'s centre, as the cpu's loop computes it: directly,
// or stepped row by row and then pixel by pixel from the box's first centre (bx0, by0).
EDGE_T float_edge_at(EDGE_V2 v[3], int k, int bx0, int by0, int x, int y) {
  const EDGE_V2 a = v[(k + 1) % 3], b = v[(k + 2) % 3];
  if (FLOAT_EDGES != 2u) return edge_f(a, b, EDGE_V2(EDGE_T(x) + EDGE_T(0.5), EDGE_T(y) + EDGE_T(0.5)));
  precise EDGE_T sx = -(b.y - a.y);
  precise EDGE_T sy = b.x - a.x;
  precise EDGE_T row = edge_f(a, b, EDGE_V2(EDGE_T(bx0) + EDGE_T(0.5), EDGE_T(by0) + EDGE_T(0.5)));
  for (int r = by0; r < y; ++r) row += sy;
  precise EDGE_T e = row;
  for (int c = bx0; c < x; ++c) e += sx;
  return e;
}

// The float variants' pixel box: raster_shared.h's float_box_first/last in float32, the cpu's
// double formula (variant_renderer.cpp float_variant_box) in float64.
int edge_box_first(EDGE_T lo) {
#ifdef FLOAT64_EDGES
  return int(max(floor(lo - 0.5lf), 0.0lf));
#else
  return float_box_first(lo);
#endif
}
int edge_box_last(EDGE_T hi, int size) {
#ifdef FLOAT64_EDGES
  return int(min(floor(hi + 0.5lf), double(size - 1)));
#else
  return float_box_last(hi, size);
#endif
}
int64_t edge_value(i64vec2 a, i64vec2 b, i64vec2 p) {
  if (!EDGE32) return edge_function(a, b, p);
  // (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x) modulo 2^32: the low bits of the int64
  // products and difference are those of the 32-bit wrapping ones.
  return low32_signed(low32_signed(b.x - a.x) * low32_signed(p.y - a.y) - low32_signed(b.y - a.y) * low32_signed(p.x - a.x));
}

layout(std430, set = 0, binding = 0) readonly buffer Objects { GpuObject objects[]; };
// bindings 1 to 3, the positions, normals and texture coordinates: read through their views (below)
// binding 4, the indices: read through indices_view (below)
// GpuVertex as two uvec4 words, window xyz and colour r | colour gb and uv, so that reading or
// writing a vertex is two vector accesses (llvmpipe walks the lanes once per access).
layout(std430, set = 0, binding = 5) buffer VerticesOut { uvec4 vertex_words[]; };
layout(std430, set = 0, binding = 6) buffer Setup { uvec4 triangle_words[]; };  // gpu_shared.h's GpuTriangle
layout(std430, set = 0, binding = 7) buffer Counters { uint64_t counters[]; };
layout(std430, set = 0, binding = 8) buffer Work { uvec2 work[]; };  // (triangle, tile): one access each
layout(std430, set = 0, binding = 9) buffer DepthKeys { uint64_t depth_keys[]; };
layout(std430, set = 0, binding = 10) buffer ColourOut { uint colour_out[]; };
layout(std430, set = 0, binding = 11) buffer DepthOut { float depth_out[]; };
layout(std430, set = 0, binding = 12) buffer IdOut { uint id_out[]; };
// binding 13, the texels: read through texels_view (below)
layout(std430, set = 0, binding = 14) buffer WireLast { uint wire_last[]; };
layout(std430, set = 0, binding = 15) buffer TexelOut { uint texel_out[]; };
// The resolve's buffers again, four pixels an element (PLAN_WIDE_RESOLVE): one access for four.
layout(std430, set = 0, binding = 9) buffer DepthKeys4 { u64vec4 depth_keys4[]; };
layout(std430, set = 0, binding = 10) buffer ColourOut4 { uvec4 colour_out4[]; };
layout(std430, set = 0, binding = 11) buffer DepthOut4 { vec4 depth_out4[]; };
layout(std430, set = 0, binding = 12) buffer IdOut4 { uvec4 id_out4[]; };
layout(std430, set = 0, binding = 15) buffer TexelOut4 { uvec4 texel_out4[]; };
layout(std430, set = 0, binding = 16) buffer ClipParts { GpuClipPart clip_parts[]; };
layout(std430, set = 0, binding = 17) buffer Tiles { uint tiles[]; };
layout(std430, set = 0, binding = 18) buffer Shade { uvec4 shade[]; };
// Nine buffers again, read-only, as uniform texel buffers (gpu_shared.h's VIEW_*, bindings 19 + k):
// llvmpipe fetches those with one gather for all lanes, where it walks a storage buffer's load
// lane by lane. Every stage after the one that writes a buffer reads it through its view.
layout(set = 0, binding = 19) uniform usamplerBuffer shade_view;
layout(set = 0, binding = 20) uniform usamplerBuffer setup_view;
layout(set = 0, binding = 21) uniform usamplerBuffer texels_view;
layout(set = 0, binding = 22) uniform usamplerBuffer vertices_view;
layout(set = 0, binding = 23) uniform usamplerBuffer work_view;
layout(set = 0, binding = 24) uniform usamplerBuffer indices_view;
layout(set = 0, binding = 25) uniform usamplerBuffer positions_view;
layout(set = 0, binding = 26) uniform usamplerBuffer normals_view;
layout(set = 0, binding = 27) uniform usamplerBuffer uvs_view;
uvec4 shade_word(uint i) { return texelFetch(shade_view, int(i)); }
uvec4 setup_word(uint i) { return texelFetch(setup_view, int(i)); }
uint texel_word(uint i) { return texelFetch(texels_view, int(i)).x; }
uvec4 vertex_word(uint i) { return texelFetch(vertices_view, int(i)); }
// Work item k of its end of the buffer (binning.glsl), and the raster's i-th of its dispatch:
// params.work_front from the start, then the rest from the end.
uint work_slot(uint k, bool back) { return back ? params.work_capacity - 1u - k : k; }
uvec2 work_item(uint i) {
  return texelFetch(work_view, int(i < params.work_front ? i : work_slot(i - params.work_front, true))).xy;
}
uint index_word(uint i) { return texelFetch(indices_view, int(i)).x; }
// Vertex v's model-frame position, normal and texture coordinates (the uploaded float arrays).
vec3 float3_of(usamplerBuffer view, uint v) {
  return uintBitsToFloat(uvec3(texelFetch(view, int(3u * v)).x, texelFetch(view, int(3u * v + 1u)).x, texelFetch(view, int(3u * v + 2u)).x));
}
vec3 model_position(uint v) { return float3_of(positions_view, v); }
vec3 model_normal(uint v) { return float3_of(normals_view, v); }
vec2 model_uv(uint v) { return uintBitsToFloat(uvec2(texelFetch(uvs_view, int(2u * v)).x, texelFetch(uvs_view, int(2u * v + 1u)).x)); }
vec3 faceted_of(uint t) { return uintBitsToFloat(shade_word(SHADE_RECORD * t + 7u).xyz); }

// The tile buffer's flags and list (gpu_shared.h's BINDING_TILES).
uint tile_count() { return params.tiles_x * ((params.height + uint(TILE_SIZE) - 1u) >> TILE_SHIFT); }
uint tile_flag_index(uint tx, uint ty) { return TILES_HEADER + ty * params.tiles_x + tx; }
uint tile_list_index(uint i) { return TILES_HEADER + tile_count() + i; }
// Split tiles: a touched tile only one object that covers each pixel once reaches (gpu_shared.h).
bool single_cover_tile(uint flag) { return flag != 0u && (flag & (flag - 1u)) == 0u && flag < TILE_KEYED; }

// Linear invocation index of a 1-D dispatch laid out in rows of DISPATCH_ROW_GROUPS groups.
uint linear_id() {
  return gl_GlobalInvocationID.y * (DISPATCH_ROW_GROUPS * LOCAL_SIZE) + gl_GlobalInvocationID.x;
}

vec3 vec3_of(float a[3]) { return vec3(a[0], a[1], a[2]); }

// A clipped part's source weights at its vertex i.
vec3 part_weights(uint part, int i) {
  return vec3(clip_parts[part].weights[3 * i], clip_parts[part].weights[3 * i + 1], clip_parts[part].weights[3 * i + 2]);
}
vec3 vec3_of4(float a[4]) { return vec3(a[0], a[1], a[2]); }

// The object a global vertex / triangle belongs to (objects are few: a linear scan).
uint object_of_vertex(uint v) {
  uint o = 0u;
  while (o + 1u < params.object_count && v >= objects[o + 1u].first_vertex) ++o;
  return o;
}
uint object_of_triangle(uint t) {
  uint o = 0u;
  while (o + 1u < params.object_count && t >= objects[o + 1u].first_triangle) ++o;
  return o;
}

vec3 vertex_window(uint v) { return uintBitsToFloat(vertex_word(2u * v).xyz); }
// Perspective: vertex v's homogeneous window coordinates, the vertex stage's x w, y w, z w and its
// clip w from the object's matrix (cpu/renderer.cpp's homogeneous).
vec4 vertex_homogeneous(uint v, mat4 model_to_window) {
  return vec4(vertex_window(v), clip_w(model_to_window, model_position(v)));
}

// Triangle setup's record (gpu_shared.h's GpuTriangle words), whole in registers.
struct Triangle {
  int64_t x[3], y[3];  // snapped window positions (a float variant: the coordinates' bits)
  int64_t area2;
  int bias[3];
  int min_x, min_y, max_x, max_y;
  uint flags, clip_first;
  uint v[3];
  float z[3];
};
uvec2 split64(int64_t a) { return uvec2(uint(uint64_t(a) & 0xffffffffUL), uint(uint64_t(a) >> 32)); }
int64_t join64(uvec2 w) { return int64_t(uint64_t(w.x) | (uint64_t(w.y) << 32)); }
uint triangle_word(uint t, uint k) { return TRIANGLE_WORDS * t + k; }

// Triangle t's snapped vertices from its shade record, exact in 32 bits (inside the guard band a
// snapped coordinate is at most 2^29, docs/numerics.md), and its twice-area's low 32 bits.
void shade_vertices(uint t, out ivec2 s[3], out int area2_low) {
  const ivec4 r0 = ivec4(shade_word(SHADE_RECORD * t)), r1 = ivec4(shade_word(SHADE_RECORD * t + 1u));
  s = ivec2[3](r0.xy, r0.zw, r1.xy);
  area2_low = r1.z;
}

// Lean records (PLAN_LEAN_RECORDS, planned frames of the contract that interpolate): setup leaves
// out words 0-2 and 7, and word 6 holds z0 z1 z2 (one load for the three) where the vertex
// indices were. The snapped vertices are read from the shade record instead (shade_vertices),
// and the vertex indices only the wireframe reads, which never runs lean.
bool lean_records() { return planned(PLAN_LEAN_RECORDS) && FLOAT_EDGES == 0u; }

void store_triangle(uint t, Triangle r) {
  const uint i = triangle_word(t, 0u);
  const bool lean = lean_records();
  if (!lean) {
    triangle_words[i] = uvec4(split64(r.x[0]), split64(r.x[1]));
    triangle_words[i + 1u] = uvec4(split64(r.x[2]), split64(r.y[0]));
    triangle_words[i + 2u] = uvec4(split64(r.y[1]), split64(r.y[2]));
  }
  triangle_words[i + 3u] = uvec4(split64(r.area2), uint(r.bias[0]), uint(r.bias[1]));
  triangle_words[i + 4u] = uvec4(uint(r.min_x), uint(r.min_y), uint(r.max_x), uint(r.max_y));
  triangle_words[i + 5u] = uvec4(r.flags, r.clip_first, uint(r.bias[2]), r.v[0]);
  if (lean) {
    triangle_words[i + 6u] = uvec4(floatBitsToUint(r.z[0]), floatBitsToUint(r.z[1]), floatBitsToUint(r.z[2]), 0u);
  } else {
    triangle_words[i + 6u] = uvec4(r.v[1], r.v[2], floatBitsToUint(r.z[0]), floatBitsToUint(r.z[1]));
    triangle_words[i + 7u] = uvec4(floatBitsToUint(r.z[2]), 0u, 0u, 0u);
  }
}
Triangle empty_triangle() {
  const int64_t zero = int64_t(0);
  return Triangle(int64_t[3](zero, zero, zero), int64_t[3](zero, zero, zero), zero, int[3](0, 0, 0), 0, 0, 0, 0, 0u, 0u,
                  uint[3](0u, 0u, 0u), float[3](0.0, 0.0, 0.0));
}
// A culled triangle: flags 0, nothing else is read.
void store_culled(uint t) { triangle_words[triangle_word(t, 5u)] = uvec4(0u); }

// The parts of a record a stage reads, each in as few loads as the layout allows.
void triangle_xy(uint t, out i64vec2 v[3]) {
  if (lean_records()) {  // widened, as the resolve does
    ivec2 s[3];
    int area2_low;
    shade_vertices(t, s, area2_low);
    for (int k = 0; k < 3; ++k) v[k] = i64vec2(s[k]);
    return;
  }
  const uvec4 a = setup_word(triangle_word(t, 0u)), b = setup_word(triangle_word(t, 1u)),
              c = setup_word(triangle_word(t, 2u));
  v[0] = i64vec2(join64(a.xy), join64(b.zw));
  v[1] = i64vec2(join64(a.zw), join64(c.xy));
  v[2] = i64vec2(join64(b.xy), join64(c.zw));
}
// flags, clip_first, bias2, v0
uvec4 triangle_flags_word(uint t) { return setup_word(triangle_word(t, 5u)); }
// min_x, min_y, max_x, max_y
ivec4 triangle_box(uint t) { return ivec4(setup_word(triangle_word(t, 4u))); }
// area2 and the three biases
void triangle_area_bias(uint t, out int64_t area2, out int bias[3]) {
  const uvec4 a = setup_word(triangle_word(t, 3u));
  area2 = join64(a.xy);
  bias = int[3](int(a.z), int(a.w), int(triangle_flags_word(t).z));
}
int64_t triangle_area2(uint t) { return join64(setup_word(triangle_word(t, 3u)).xy); }
vec3 triangle_z(uint t) {
  if (lean_records()) return uintBitsToFloat(setup_word(triangle_word(t, 6u)).xyz);
  return vec3(uintBitsToFloat(setup_word(triangle_word(t, 6u)).zw), uintBitsToFloat(setup_word(triangle_word(t, 7u)).x));
}
// (not in lean records)
uvec3 triangle_vertices(uint t) { return uvec3(triangle_flags_word(t).w, setup_word(triangle_word(t, 6u)).xy); }

// The homogeneous variant's record (FLOAT_EDGES 4, triangle_setup.comp setup_homogeneous): vertex
// k's x w and y w in x[k], y[k], its w in bias[k], det in area2; its edges and, at a pixel centre,
// the weights E_i / sum E and the depth (sum E_i z_i w_i) / det, as variant_renderer.cpp's.
HomogeneousEdges record_homogeneous_edges(uint t) {
  i64vec2 v[3];
  triangle_xy(t, v);
  int64_t area2;
  int bias[3];
  triangle_area_bias(t, area2, bias);
  vec3 h[3];
  for (int k = 0; k < 3; ++k) h[k] = vec3(record_float(v[k].x), record_float(v[k].y), intBitsToFloat(bias[k]));
  return homogeneous_edges(h[0], h[1], h[2]);
}
vec3 homogeneous_edges_at(HomogeneousEdges E, int x, int y) {
  const float cx = float(x) + 0.5, cy = float(y) + 0.5;
  return vec3(homogeneous_edge_at(E.e[0], cx, cy), homogeneous_edge_at(E.e[1], cx, cy), homogeneous_edge_at(E.e[2], cx, cy));
}

// A float variant's triangle record's vertex k (window x, y).
EDGE_V2 record_vertex(uint t, int k) {
  i64vec2 v[3];
  triangle_xy(t, v);
  return EDGE_V2(record_float(v[k].x), record_float(v[k].y));
}
