// The wireframe (shaders/wireframe.comp): each front-facing triangle's three edges by
// Bresenham. With ids asked for, each pixel keeps its largest global index and the resolve gives
// its colour; without, the outlines are drawn object by object, each storing its colour.
#include "stages.h"

namespace ro::gpu {

void size_wireframe(GpuFrame& f) { f.buffers.ensure(BINDING_WIRE_LAST, f.pixels * 4, "wireframe"); }

void clear_wireframe(GpuFrame& f) {
  if (!f.choices.wireframe || f.choices.wire_direct) return;
  vkCmdFillBuffer(f.recorder.cmd(), f.buffer(BINDING_ID), 0, f.pixels * 4, ID_NONE);
  vkCmdFillBuffer(f.recorder.cmd(), f.buffer(BINDING_WIRE_LAST), 0, f.pixels * 4, 0);
}

void record_wireframe(GpuFrame& f) {
  if (!f.choices.wire_direct) {
    f.pipelines.dispatch(f.recorder, f.pipeline(WIREFRAME), f.params, 3ull * f.params.triangle_count);
    return;
  }
  for (const GpuObject& o : f.objects) {  // in draw order; each object's stores before the next's
    GpuParams object_params = f.params;
    object_params.first_triangle = o.first_triangle;
    object_params.triangle_count = o.triangle_count;
    f.pipelines.dispatch(f.recorder, f.pipeline(WIREFRAME), object_params, 3ull * o.triangle_count);
    f.barrier();
  }
}

}  // namespace ro::gpu
