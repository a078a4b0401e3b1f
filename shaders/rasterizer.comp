#version 450
#extension GL_GOOGLE_include_directive : require
// Rasterization (cpu/rasterizer.h): one thread per (triangle, tile) work item walks the
// triangle's bounding box inside the tile with the same int64 edge functions, stepped
// incrementally (exact in integers), and the same top-left biases. Each covered fragment inside
// the near/far planes competes for its pixel with one 64-bit atomicMin on
//   (float bits of z) << 32 | global triangle index.
// (The low word is the index shifted by KEY_PART_BITS, plus the fan index of a clipped part.)
// z is in [0,1), so its bit pattern orders like its value (-0.0 is mapped to +0.0, which the
// CPU's strictly-less test treats as equal); ties go to the smaller index, which is the
// earlier triangle, as the CPU's strictly-less test in draw order. The result therefore does
// not depend on the order the threads run in.
// Where the plan says so (PLAN_ROW_RUNS), each row of a box is walked from its first covered
// pixel to its last, not across the box: a row's covered pixels are one run, since each edge's
// test is a half-line of x (its value is affine in x and exact) and three half-lines meet in one
// interval. Only the run's pixels reach memory, which llvmpipe charges for at every step. With
// 32-bit edge values the run's ends are computed (row_bounds), not stepped to.
// Where the plan proved one fragment a pixel (no depth test) and only colour is asked for, there
// is no resolve (PLAN_RESOLVE cleared): each fragment is shaded here, with the resolve's own
// functions (shade.glsl), from the triangle's shade inputs loaded once a work item.
#include "common.glsl"
#include "shade.glsl"

// Split tiles (PLAN_SPLIT_TILES, gpu_shared.h): the frame rasterizes twice, the pipeline that
// shades (PLAN_RESOLVE cleared) drawing only the pixels of single-cover tiles, the keyed one only
// the others'. `mine` has bit WHOLE_BOX_TILES j + i for the item's tile (tx + i, ty + j) this
// pipeline draws, of tiles tx..last_tx by ty..last_ty (a tile item has one tile, a whole box up to
// WHOLE_BOX_TILES a side). `keyed`: whether one of them is keyed.
uint tiles_mine(int tx, int ty, int last_tx, int last_ty, out bool keyed) {
  keyed = false;
  if (!planned(PLAN_SPLIT_TILES)) return ~0u;
  uint mine = 0u;
  for (int j = 0; j <= last_ty - ty; ++j)
    for (int i = 0; i <= last_tx - tx; ++i) {
      const bool single = single_cover_tile(tiles[tile_flag_index(uint(tx + i), uint(ty + j))]);
      keyed = keyed || !single;
      if (single == !planned(PLAN_RESOLVE)) mine |= 1u << uint(WHOLE_BOX_TILES * j + i);
    }
  return mine;
}
// Keyed copies (PLAN_KEYED_COPIES, gpu_shared.h): the shading raster appends an item that reaches a
// keyed tile after the front items, for the keyed raster, and counts a group into that raster's
// command each time the items reach a new multiple of LOCAL_SIZE.
bool keyed_copies() { return planned(PLAN_SPLIT_TILES) && planned(PLAN_KEYED_COPIES); }
void copy_for_keyed(uvec2 item) {
  const uint slot = params.copies_first + atomicAdd(tiles[TILES_KEYED_COPIES], 1u);
  if (slot % LOCAL_SIZE == 0u) atomicAdd(tiles[TILES_KEYED_COMMAND], 1u);
  if (slot < params.work_capacity) work[slot] = item;  // the host left room (gpu_renderer.cpp)
}
// The items this dispatch runs over: the host's count, or the keyed raster's front and copies.
uint work_count() {
  return keyed_copies() && planned(PLAN_RESOLVE) ? params.copies_first + tiles[TILES_KEYED_COPIES] : params.work_count;
}
bool mine_at(uint mine, ivec2 first_tile, int x, int y) {
  if (!planned(PLAN_SPLIT_TILES)) return true;
  const int bit = WHOLE_BOX_TILES * ((y >> TILE_SHIFT) - first_tile.y) + ((x >> TILE_SHIFT) - first_tile.x);
  return ((mine >> uint(bit)) & 1u) != 0u;
}

// A float variant's work item (FLOAT_EDGES): float32 edge values at the pixel centres, directly
// or stepped from the box's first centre as the cpu's loop does, and the top-left rule on the
// unsnapped coordinates.
void raster_homogeneous(uint t, vec3 z, int x0, int x1, int y0, int y1) {
  const HomogeneousEdges E = record_homogeneous_edges(t);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const vec3 e = homogeneous_edges_at(E, x, y);
      if (!homogeneous_inside(e.x, E.e[0]) || !homogeneous_inside(e.y, E.e[1]) || !homogeneous_inside(e.z, E.e[2])) continue;
      const float depth = homogeneous_depth(e, z, E.det);
      if (depth >= 0.0 && depth < 1.0) {
        const uint bits = depth == 0.0 ? 0u : floatBitsToUint(depth);
        atomicMin(depth_keys[uint(y) * params.width + uint(x)], (uint64_t(bits) << 32) | uint64_t(t << KEY_PART_BITS));
      }
    }
}

void raster_float(uint key_low, bool is_part, vec3 b[3], i64vec2 record[3], int64_t area_record, int bx0, int by0, vec3 z,
                  int x0, int x1, int y0, int y1) {
  EDGE_V2 v[3];
  bool tl[3];
  for (int k = 0; k < 3; ++k) v[k] = EDGE_V2(record_float(record[k].x), record_float(record[k].y));
  for (int k = 0; k < 3; ++k) tl[k] = float_top_left(v[(k + 1) % 3], v[(k + 2) % 3]);
  const EDGE_T area2 = record_float(area_record);
  const float z0 = z.x, z1 = z.y, z2 = z.z;
  for (int y = y0; y <= y1; ++y) {
    EDGE_T e[3];
    for (int k = 0; k < 3; ++k) e[k] = float_edge_at(v, k, bx0, by0, x0, y);
    for (int x = x0; x <= x1; ++x) {
      if (x > x0) {
        for (int k = 0; k < 3; ++k) {
          if (FLOAT_EDGES != 2u) {
            e[k] = float_edge_at(v, k, bx0, by0, x, y);
          } else {
            precise EDGE_T sx = -(v[(k + 2) % 3].y - v[(k + 1) % 3].y);
            precise EDGE_T next = e[k] + sx;
            e[k] = next;
          }
        }
      }
      bool inside = true;
      for (int k = 0; k < 3; ++k) inside = inside && (e[k] > 0.0 || (e[k] == 0.0 && tl[k]));
      if (!inside) continue;
      vec3 w = vec3(float(e[0] / area2), float(e[1] / area2), float(e[2] / area2));
      if (is_part) w = source_barycentric(b[0], b[1], b[2], w);  // a perspective fan part: b / w
      const float z = interpolate(z0, z1, z2, w);
      if (z >= 0.0 && z < 1.0) {
        const uint bits = z == 0.0 ? 0u : floatBitsToUint(z);
        atomicMin(depth_keys[uint(y) * params.width + uint(x)], (uint64_t(bits) << 32) | uint64_t(key_low));
      }
    }
  }
}

// A covered fragment of the barycentric path, at pixel p with weights w and depth z: dropped
// outside the near/far planes (z == 1.0 never beats the cleared depth 1.0; the test is left out
// where the plan proved every z in [0, 1)); else shaded and stored where there is no resolve
// (the plan proved one fragment a pixel), or keyed for the resolve: a 64-bit atomicMin, or a
// plain store without the depth test.
void fragment(uint p, uint key_low, ShadeInputs inputs, vec3 w, float z) {
  if (planned(PLAN_NEAR_FAR) && !(z >= 0.0 && z < 1.0)) return;
  if (!planned(PLAN_RESOLVE)) {
    uint texel = ID_NONE;
    colour_out[p] = pack_rgb(shade_fragment(inputs, w, z, texel));
    return;
  }
  const uint bits = z == 0.0 ? 0u : floatBitsToUint(z);
  const uint64_t key = (uint64_t(bits) << 32) | uint64_t(key_low);
  if (planned(PLAN_DEPTH_TEST)) atomicMin(depth_keys[p], key);
  else depth_keys[p] = key;
}

// A covered fragment without barycentrics (one constant colour a triangle: faceted, or white
// texels where the objects drawn have no texture; no depth, the plan proved one fragment a
// pixel): the id is all, or the colour where nothing else is returned.
void flat_fragment(uint p, uint key_low, ShadeInputs inputs) {
  if (planned(PLAN_RESOLVE)) {
    depth_keys[p] = uint64_t(key_low);
  } else {
    uint texel = ID_NONE;
    colour_out[p] = pack_rgb(shade_fragment(inputs, vec3(0.0), 0.0, texel));
  }
}

// Quad stores (PLAN_QUAD_STORES: the raster shades, rows are whole groups of four, no near/far
// test to drop a fragment): a row's run is walked as single pixels up to a multiple of 4, then
// whole covered groups of four, each shaded pixel by pixel and stored as one vector (llvmpipe's
// store is a loop over the lanes whatever its width), then the run's last single pixels. A group
// is covered when a covered pixel precedes or starts it and its last pixel is covered, since the
// run is one interval. One body for the 32-bit edge values (raster_small) and the 64-bit ones: a
// macro, since GLSL has no templates (x, x1, y, e, step, mine and first_tile are the caller's).
bool quad_stores() { return planned(PLAN_QUAD_STORES) && !planned(PLAN_RESOLVE) && !planned(PLAN_NEAR_FAR) && !EDGE32; }

#define QUAD_ROW(shaded, covered)                                                                   \
  const uint row = uint(y) * params.width;                                                          \
  for (; x <= x1 && (x & 3) != 0 && covered(e); ++x, e += step)                                     \
    if (mine_at(mine, first_tile, x, y)) colour_out[row + uint(x)] = shaded(e);                     \
  for (; x + 3 <= x1 && covered(e + 3 * step); x += 4, e += 4 * step) {                             \
    const uvec4 c = uvec4(shaded(e), shaded(e + step), shaded(e + 2 * step), shaded(e + 3 * step)); \
    if (mine_at(mine, first_tile, x, y)) colour_out4[(row + uint(x)) >> 2] = c; /* one tile's */   \
  }                                                                                                 \
  for (; x <= x1 && covered(e); ++x, e += step)                                                     \
    if (mine_at(mine, first_tile, x, y)) colour_out[row + uint(x)] = shaded(e);

// The colour of the covered fragment with (32-bit) edge values e, as raster_small shades it.
uint shaded32(ShadeInputs inputs, ivec3 e, float area, vec3 z) {
  uint texel = ID_NONE;
  if (!planned(PLAN_BARYCENTRICS)) return pack_rgb(shade_fragment(inputs, vec3(0.0), 0.0, texel));
  const vec3 w = vec3(float(e.x) / area, float(e.y) / area, float(e.z) / area);
  return pack_rgb(shade_fragment(inputs, w, interpolate(z.x, z.y, z.z, w), texel));
}

// One row of quad stores from x, the run's first pixel (or past x1: no run), edge values e there.
void quad_row32(ShadeInputs inputs, ivec3 e, ivec3 step, ivec3 bias, float area, vec3 z, int x, int x1, int y, uint mine,
                ivec2 first_tile) {
#define SHADED32(e) shaded32(inputs, e, area, z)
#define COVERED32(e) all(greaterThanEqual(e, bias))
  QUAD_ROW(SHADED32, COVERED32)
}

// Row bounds (PLAN_ROW_RUNS, 32-bit edge values): the offsets [first, last] from a row's first
// pixel of its covered run, last at most w (first > last: none), from the three edges' half-lines
// in closed form. With the row's edge values e at its first pixel, pixel n is inside edge k when
// n step_k >= bias_k - e_k. A float quotient (inv: each step's reciprocal) puts each bound within
// one of the exact one, and an integer test either side makes it exact (raster_shared.h's
// first_inside and last_inside, docs/numerics.md).
void row_bounds(ivec3 e, ivec3 step, ivec3 bias, vec3 inv, int w, out int first, out int last) {
  first = 0, last = w;
  for (int k = 0; k < 3; ++k) {
    const int need = bias[k] - e[k];
    if (step[k] > 0) first = max(first, first_inside(need, step[k], inv[k], w));
    else if (step[k] < 0) last = min(last, last_inside(need, step[k], inv[k], w));
    else if (need > 0) last = -1;  // an edge along the row: the whole row is outside
  }
}

// A frame of small triangles only (gpu_shared.h's small_edge_extent; no clipped parts): the
// same edge values in 32-bit integers, which llvmpipe multiplies and converts natively.
void raster_small(uint key_low, ShadeInputs inputs, i64vec2 v64[3], int64_t bias64[3], int64_t area2, vec3 z, int x0, int x1, int y0, int y1,
                  uint mine, ivec2 first_tile) {
  ivec2 v[3];
  ivec3 bias;
  for (int k = 0; k < 3; ++k) {
    v[k] = ivec2(int(v64[k].x), int(v64[k].y));
    bias[k] = int(bias64[k]);
  }
  const float area = float(int(area2));
  const ivec2 first = ivec2(int(pixel_centre(x0)), int(pixel_centre(y0)));
  ivec3 row, step, step_y;
  for (int k = 0; k < 3; ++k) {
    const ivec2 a = v[(k + 1) % 3], b = v[(k + 2) % 3];
    row[k] = (b.x - a.x) * (first.y - a.y) - (b.y - a.y) * (first.x - a.x);
    step[k] = -(b.y - a.y) * int(SUBPIXEL_ONE);
    step_y[k] = (b.x - a.x) * int(SUBPIXEL_ONE);
  }
  const vec3 inv = vec3(1.0) / vec3(step);  // (infinite for a step of 0, which row_bounds never divides by)
  for (int y = y0; y <= y1; ++y, row += step_y) {
    ivec3 e = row;
    int x = x0, last = x1;
    if (planned(PLAN_ROW_RUNS)) {  // the row's covered run, in closed form: only its pixels are visited
      int first_offset, last_offset;
      row_bounds(row, step, bias, inv, x1 - x0, first_offset, last_offset);
      x = x0 + first_offset, last = x0 + last_offset;
      e += first_offset * step;
    }
    if (quad_stores()) {
      quad_row32(inputs, e, step, bias, area, z, x, last, y, mine, first_tile);
      continue;
    }
    for (; x <= last; ++x, e += step) {
      // (Within a run every pixel is inside; without runs each is tested.)
      if (!planned(PLAN_ROW_RUNS) && !all(greaterThanEqual(e, bias))) continue;
      const uint p = uint(y) * params.width + uint(x);
      if (!mine_at(mine, first_tile, x, y)) {
        // another pipeline's tile (split tiles)
      } else if (!planned(PLAN_BARYCENTRICS)) {
        flat_fragment(p, key_low, inputs);
      } else {
        const vec3 w = vec3(float(e.x) / area, float(e.y) / area, float(e.z) / area);
        fragment(p, key_low, inputs, w, interpolate(z.x, z.y, z.z, w));
      }
    }
  }
}

// The colour of the covered fragment with (int64) edge values e, as main's loop shades it.
uint shaded64(ShadeInputs inputs, i64vec3 e, int64_t area2, bool is_part, vec3 b[3], vec3 z) {
  uint texel = ID_NONE;
  if (!planned(PLAN_BARYCENTRICS)) return pack_rgb(shade_fragment(inputs, vec3(0.0), 0.0, texel));
  vec3 w = barycentric(e.x, e.y, e.z, area2);
  if (is_part) w = source_barycentric(b[0], b[1], b[2], w);
  return pack_rgb(shade_fragment(inputs, w, interpolate(z.x, z.y, z.z, w), texel));
}

// One row of quad stores (above) from x, the run's first pixel (or past x1: no run), edge values e there.
void quad_row64(ShadeInputs inputs, i64vec3 e, i64vec3 step, i64vec3 bias, int64_t area2, bool is_part, vec3 b[3], vec3 z,
                int x, int x1, int y, uint mine, ivec2 first_tile) {
#define SHADED64(e) shaded64(inputs, e, area2, is_part, b, z)
#define COVERED64(e) all(greaterThanEqual(e, bias))
  QUAD_ROW(SHADED64, COVERED64)
}

void main() {
  const uint i = linear_id();
  if (i >= work_count()) return;
  const uvec2 item = work_item(i);
  const uint ref = item.x;
  const uint tile = item.y;
  const bool whole = (tile & WORK_WHOLE_BOX) != 0u;  // the whole box, whatever its tiles
  const int tx = int(tile & 0xffffu), ty = int((tile & ~WORK_WHOLE_BOX) >> 16);
  // A triangle, or one part of a clipped triangle (whose weights map to the source triangle's).
  const bool is_part = CLIPPING && (ref & WORK_CLIP_PART) != 0u;
  const uint part = ref & ~WORK_CLIP_PART;
  const uint t = is_part ? clip_parts[part].triangle : ref;
  const uint key_low = (t << KEY_PART_BITS) | (is_part ? clip_parts[part].fan_index : 0u);
  i64vec2 v[3];
  int64_t bias[3];
  int64_t area2;
  int box[4];
  vec3 b[3];
  if (is_part) {
    for (int k = 0; k < 3; ++k) {
      v[k] = i64vec2(clip_parts[part].x[k], clip_parts[part].y[k]);
      bias[k] = int64_t(clip_parts[part].bias[k]);
      b[k] = part_weights(part, k);
    }
    area2 = clip_parts[part].area2;
    box = int[4](clip_parts[part].min_x, clip_parts[part].max_x, clip_parts[part].min_y, clip_parts[part].max_y);
  } else {
    triangle_xy(t, v);
    int b32[3];
    triangle_area_bias(t, area2, b32);
    for (int k = 0; k < 3; ++k) bias[k] = int64_t(b32[k]);
    const ivec4 bb = triangle_box(t);  // min_x, min_y, max_x, max_y
    box = int[4](bb.x, bb.z, bb.y, bb.w);
  }
  // (A whole box's tiles: tx, ty is its first; the box is inside the frame.)
  bool keyed;
  const uint mine = whole ? tiles_mine(tx, ty, box[1] >> TILE_SHIFT, box[3] >> TILE_SHIFT, keyed) : tiles_mine(tx, ty, tx, ty, keyed);
  if (keyed_copies() && !planned(PLAN_RESOLVE) && keyed) copy_for_keyed(item);
  if (mine == 0u) return;  // none of its tiles is this pipeline's
  const vec3 z = triangle_z(t);
  ShadeInputs inputs;  // what the raster shades with, where it shades (once a work item)
  if (!planned(PLAN_RESOLVE)) inputs = shade_inputs(t);
  const int x0 = whole ? box[0] : max(box[0], tx << TILE_SHIFT);
  const int x1 = whole ? box[1] : min(box[1], (tx << TILE_SHIFT) + TILE_SIZE - 1);
  const int y0 = whole ? box[2] : max(box[2], ty << TILE_SHIFT);
  const int y1 = whole ? box[3] : min(box[3], (ty << TILE_SHIFT) + TILE_SIZE - 1);
  if (FLOAT_EDGES == 4u) {
    raster_homogeneous(t, z, x0, x1, y0, y1);
    return;
  }
  if (FLOAT_EDGES != 0u) {
    raster_float(key_low, is_part, b, v, area2, box[0], box[2], z, x0, x1, y0, y1);
    return;
  }
  if (!planned(PLAN_EDGES64)) {
    raster_small(key_low, inputs, v, bias, area2, z, x0, x1, y0, y1, mine, ivec2(tx, ty));
    return;
  }
  const float z0 = z.x, z1 = z.y, z2 = z.z;
  const i64vec2 first = i64vec2(pixel_centre(x0), pixel_centre(y0));
  int64_t row[3], step_x[3], step_y[3];
  for (int k = 0; k < 3; ++k) {
    const i64vec2 a = v[(k + 1) % 3], b = v[(k + 2) % 3];
    row[k] = edge_value(a, b, first);
    step_x[k] = wrap_edge(edge_step_x(a, b));
    step_y[k] = wrap_edge(edge_step_y(a, b));
  }
  // Where the edge values wrap (the study's fixed4-i32), a row's coverage need not be one run.
  const bool runs = planned(PLAN_ROW_RUNS) && !EDGE32;
  for (int y = y0; y <= y1; ++y) {
    int64_t e0 = row[0], e1 = row[1], e2 = row[2];
    int x = x0;
    if (runs) {
      while (x <= x1 && !(e0 >= bias[0] && e1 >= bias[1] && e2 >= bias[2])) {
        e0 += step_x[0], e1 += step_x[1], e2 += step_x[2];
        ++x;
      }
    }
    if (quad_stores()) {
      quad_row64(inputs, i64vec3(e0, e1, e2), i64vec3(step_x[0], step_x[1], step_x[2]), i64vec3(bias[0], bias[1], bias[2]),
                 area2, is_part, b, z, x, x1, y, mine, ivec2(tx, ty));
      x = x1 + 1;  // (the row loop below has nothing left)
    }
    for (; x <= x1; ++x) {
      if (e0 >= bias[0] && e1 >= bias[1] && e2 >= bias[2]) {
        const uint p = uint(y) * params.width + uint(x);
        if (!mine_at(mine, ivec2(tx, ty), x, y)) {
          // another pipeline's tile (split tiles)
        } else if (!planned(PLAN_BARYCENTRICS)) {
          flat_fragment(p, key_low, inputs);
        } else {
          vec3 w = barycentric(e0, e1, e2, area2);
          if (is_part) w = source_barycentric(b[0], b[1], b[2], w);
          fragment(p, key_low, inputs, w, interpolate(z0, z1, z2, w));
        }
      } else if (runs) {
        break;
      }
      e0 = wrap_edge(e0 + step_x[0]);
      e1 = wrap_edge(e1 + step_x[1]);
      e2 = wrap_edge(e2 + step_x[2]);
    }
    row[0] = wrap_edge(row[0] + step_y[0]);
    row[1] = wrap_edge(row[1] + step_y[1]);
    row[2] = wrap_edge(row[2] + step_y[2]);
  }
}
