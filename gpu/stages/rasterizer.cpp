// The raster (shaders/rasterizer.comp): each work item's covered pixels by the edge functions
// and the top-left rule, each fragment's depth key atomicMin'd into its pixel; where the raster
// shades (no resolve, or split tiles' single-cover tiles) each fragment's colour stored instead.
#include "stages.h"

namespace ro::gpu {

void size_raster(GpuFrame& f) {
  f.buffers.ensure(BINDING_DEPTH_KEYS, f.pixels * sizeof(std::uint64_t), "depth keys");
}

void clear_depth_keys(GpuFrame& f, bool full) {
  // All ones: index ID_NONE, and above every fragment's key, since fragments have z < 1. Not
  // where the last frame's resolve put them back over at least this frame's pixels.
  if (f.choices.wireframe || (!full && f.buffers.depth_keys_cleared >= f.pixels)) return;
  vkCmdFillBuffer(f.recorder.cmd(), f.buffer(BINDING_DEPTH_KEYS), 0, f.pixels * 8, 0xffffffffu);
}

void record_raster(GpuFrame& f, std::uint32_t work_capacity) {
  // The items: from the buffer's start, then (split tiles' single-cover objects) its end.
  const std::uint64_t front = f.counters()[COUNTER_WORK_ITEMS], back = f.counters()[COUNTER_BACK_ITEMS];
  f.params.work_front = std::uint32_t(front);
  f.params.work_count = std::uint32_t(front + back);
  const VkBuffer tiles = f.buffer(BINDING_TILES);
  if (f.choices.keyed_copies) {  // the keyed raster's command before any copy: the front's groups
    const std::uint32_t command[3] = {std::uint32_t((front + LOCAL_SIZE - 1) / LOCAL_SIZE), 1, 1};
    vkCmdUpdateBuffer(f.recorder.cmd(), tiles, TILES_KEYED_COMMAND * 4, sizeof command, command);
    f.barrier();
  }
  if (f.choices.split_tiles) {  // the single-cover tiles' pixels (the two rasters' pixels are apart)
    f.pipelines.set_plan(shading_plan_bits(f.plan, f.choices, f.mode));
    GpuParams single_cover = f.params;  // only the single-cover objects' items, at the buffer's end
    single_cover.work_front = 0;
    single_cover.work_count = std::uint32_t(back);
    single_cover.copies_first = std::uint32_t(front);
    f.pipelines.dispatch(f.recorder, f.pipeline(RASTER), single_cover, single_cover.work_count);
    f.pipelines.set_plan(keyed_plan_bits(f.plan, f.choices));
  }
  if (f.choices.keyed_copies) {  // the front, then the copies after it, all from the buffer's start
    GpuParams keyed = f.params;
    keyed.work_front = work_capacity;
    keyed.copies_first = std::uint32_t(front);
    f.barrier();
    f.pipelines.dispatch_indirect(f.recorder, f.pipeline(RASTER), keyed, tiles, TILES_KEYED_COMMAND * 4);
  } else {
    f.pipelines.dispatch(f.recorder, f.pipeline(RASTER), f.params, f.params.work_count);
  }
}

}  // namespace ro::gpu
