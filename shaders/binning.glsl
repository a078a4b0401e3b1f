// Binning (gpu_shared.h's work items), shared by binning.comp and by triangle setup, which bins
// each triangle it keeps where the plan fuses the two (PLAN_FUSED_BINNING).

// Lists the tile for the resolve the first time an item lands in it (the plain read first saves
// most of the atomics: a tile is usually touched by many triangles). With split tiles, marks it
// with the item's object's bit instead, and tile_list.comp lists it once every bit is in.
void mark_tile(uint tx, uint ty, uint bit) {
  const uint flag = tile_flag_index(tx, ty);
  if (planned(PLAN_SPLIT_TILES)) {
    if ((tiles[flag] & bit) == 0u) atomicOr(tiles[flag], bit);
    return;
  }
  if (tiles[flag] != 0u || atomicExchange(tiles[flag], 1u) != 0u) return;
  tiles[tile_list_index(atomicAdd(tiles[0], 1u))] = (ty << 16) | tx;
}

// `ref`: a triangle index, or WORK_CLIP_PART | a part index; `bit`: its object's tile_bit.
void bin(uint ref, int min_x, int max_x, int min_y, int max_y, uint bit) {
  if (min_x > max_x || min_y > max_y) return;  // outside: no pixel centre on screen
  const int tx0 = min_x >> TILE_SHIFT, tx1 = max_x >> TILE_SHIFT;
  const int ty0 = min_y >> TILE_SHIFT, ty1 = max_y >> TILE_SHIFT;
  const uint nx = uint(tx1 - tx0 + 1);
  const uint box_tiles = nx * uint(ty1 - ty0 + 1);  // <= (16384 / 16)^2 = 2^20
  // A box of at most WHOLE_BOX_SIZE pixels a side is one item, walked whole, in up to nine tiles.
  const bool whole = planned(PLAN_WHOLE_BOXES) && max_x - min_x < WHOLE_BOX_SIZE && max_y - min_y < WHOLE_BOX_SIZE;
  const uint n = whole ? 1u : box_tiles;
  // Split tiles: a single-cover object's items are counted from the buffer's end, so that the
  // raster that shades runs over those alone (the keyed one over both ends).
  const bool back = planned(PLAN_SPLIT_TILES) && bit != TILE_KEYED;
  const uint64_t base = atomicAdd(counters[back ? COUNTER_BACK_ITEMS : COUNTER_WORK_ITEMS], uint64_t(n));
  if (base >= uint64_t(params.work_capacity)) return;
  const uint room = whole ? box_tiles : uint(min(uint64_t(n), uint64_t(params.work_capacity) - base));
  for (uint k = 0u; k < room; ++k) {
    const uint tx = uint(tx0) + k % nx, ty = uint(ty0) + k / nx;
    if (!whole) work[work_slot(uint(base) + k, back)] = uvec2(ref, (ty << 16) | tx);
    if (planned(PLAN_TILED_RESOLVE)) mark_tile(tx, ty, bit);
  }
  if (whole) work[work_slot(uint(base), back)] = uvec2(ref, WORK_WHOLE_BOX | (uint(ty0) << 16) | uint(tx0));
}

// Bins kept triangle t (flags and clip_first from its setup record): its box, or each part's.
void bin_triangle(uint t, uint flags, uint first, ivec4 box, uint bit) {
  if (!CLIPPING || (flags & TRIANGLE_CLIPPED) == 0u) {
    bin(t, box.x, box.z, box.y, box.w, bit);
    return;
  }
  const uint parts = flags >> TRIANGLE_PARTS_SHIFT;
  if (uint64_t(first) + uint64_t(parts) > uint64_t(params.clip_capacity)) return;  // setup ran out: re-run
  for (uint p = first; p < first + parts; ++p)
    bin(WORK_CLIP_PART | p, clip_parts[p].min_x, clip_parts[p].max_x, clip_parts[p].min_y, clip_parts[p].max_y, bit);
}
