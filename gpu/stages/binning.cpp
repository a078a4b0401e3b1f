// Binning (shaders/binning.comp, or setup itself in planned frames): each kept triangle's
// (triangle, tile) work items, at most one for a box of a tile's size; the touched tiles listed
// for the tiled resolve; with split tiles, the keyed tiles listed (shaders/tile_list.comp).
#include <algorithm>
#include <string>

#include "stages.h"

namespace ro::gpu {

void size_binning(GpuFrame& f, std::uint32_t work_capacity) {
  f.buffers.ensure(BINDING_TILES, (TILES_HEADER + 2 * f.tile_count) * 4, "tiles");
  f.buffers.ensure(BINDING_WORK, std::uint64_t(work_capacity) * 8, "work items");
  f.params.work_capacity = work_capacity;
}

void clear_tiles(GpuFrame& f) {
  if (!f.choices.tiled) return;
  // No tile listed yet; the dispatch command's y and z. (Disjoint ranges: transfers without a
  // barrier between them must not overlap.)
  const VkCommandBuffer cmd = f.recorder.cmd();
  const VkBuffer tiles = f.buffer(BINDING_TILES);
  vkCmdFillBuffer(cmd, tiles, 0, 4, 0);
  vkCmdFillBuffer(cmd, tiles, 4, 4, std::uint32_t(TILE_SIZE * TILE_SIZE) / LOCAL_SIZE / (f.choices.wide_resolve ? 4 : 1));
  vkCmdFillBuffer(cmd, tiles, 8, 4, 1);
  vkCmdFillBuffer(cmd, tiles, 12, (TILES_HEADER - 3 + f.tile_count) * 4, 0);
}

void record_binning(GpuFrame& f) {
  if (!f.choices.wireframe && !f.choices.planned_binning)
    f.pipelines.dispatch(f.recorder, f.pipeline(BINNING), f.params, f.params.triangle_count);
  if (f.choices.split_tiles) f.pipelines.dispatch(f.recorder, f.pipeline(TILE_LIST), f.params, f.tile_count);
}

bool binning_needs_rerun(GpuFrame& f, std::uint32_t& work_capacity, std::uint64_t max_items) {
  // Split tiles: room between the two ends for the keyed copies (at most the back's count),
  // where the device's storage buffer range allows.
  const std::uint64_t* counters = f.counters();
  const std::uint64_t needed = counters[COUNTER_WORK_ITEMS] + counters[COUNTER_BACK_ITEMS];
  const std::uint64_t with_copies = needed + (f.choices.split_tiles ? counters[COUNTER_BACK_ITEMS] : 0);
  const std::uint64_t wanted = with_copies <= max_items ? with_copies : needed;
  if (wanted <= work_capacity) return false;
  if (wanted > max_items)
    throw DeviceError("binning needs " + std::to_string(wanted) +
                      " work items, more than the device's storage buffer range holds (" + std::to_string(max_items) + ")");
  work_capacity = std::uint32_t(std::min<std::uint64_t>(std::max<std::uint64_t>(wanted, 2ull * work_capacity), max_items));
  return true;
}

}  // namespace ro::gpu
