// The resolve (shaders/shading.comp): each pixel's winning key to the mode's colour, with its
// depth, id and texel where they are returned; only the listed tiles where the resolve is tiled.
// What it would write for the pixels it skips is filled before the frame instead.
#include "stages.h"

namespace ro::gpu {

void size_resolve(GpuFrame& f) {
  DeviceBuffers& b = f.buffers;
  b.ensure(BINDING_COLOUR, f.pixels * 4, "colour");
  b.ensure(BINDING_DEPTH, f.pixels * 4, "depth");
  b.ensure(BINDING_ID, f.pixels * 4, "id");
  b.ensure(BINDING_TEXEL, f.pixels * 4, "texel");
}

void prefill_unresolved(GpuFrame& f) {
  if (!f.choices.prefilled()) return;
  const VkCommandBuffer cmd = f.recorder.cmd();
  const DeviceBuffers& b = f.buffers;
  vkCmdFillBuffer(cmd, b.colour_buffer(), b.colour_offset() + f.host_filled * 4, (f.pixels - f.host_filled) * 4,
                  f.params.background);
  if (f.plan.write_depth) vkCmdFillBuffer(cmd, f.buffer(BINDING_DEPTH), 0, f.pixels * 4, 0x3f800000u);  // 1.0f
  if (f.plan.write_ids) vkCmdFillBuffer(cmd, f.buffer(BINDING_ID), 0, f.pixels * 4, ID_NONE);
  if (f.plan.write_texels) vkCmdFillBuffer(cmd, f.buffer(BINDING_TEXEL), 0, f.pixels * 4, ID_NONE);
}

void record_resolve(GpuFrame& f) {
  if (f.choices.wire_direct || f.choices.raster_colours) return;
  const VkPipeline resolve = f.pipeline(RESOLVE);
  if (f.choices.tiled) f.pipelines.dispatch_indirect(f.recorder, resolve, f.params, f.buffer(BINDING_TILES), 0);
  else f.pipelines.dispatch_pixels(f.recorder, resolve, f.params);
}

}  // namespace ro::gpu
