#version 450
#extension GL_GOOGLE_include_directive : require
// Split tiles (PLAN_SPLIT_TILES, gpu_shared.h): once setup has marked every tile with the bits of
// the objects whose items touch it, one invocation a tile lists for the resolve each touched tile
// that is keyed, that is, not one single-cover object's alone. The raster shades the others'
// pixels itself, and the resolve must not visit them.
#include "common.glsl"

void main() {
  const uint i = linear_id();
  if (i >= tile_count()) return;
  const uint flag = tiles[TILES_HEADER + i];
  if (flag == 0u || single_cover_tile(flag)) return;
  const uint ty = i / params.tiles_x, tx = i - ty * params.tiles_x;
  tiles[tile_list_index(atomicAdd(tiles[0], 1u))] = (ty << 16) | tx;
}
