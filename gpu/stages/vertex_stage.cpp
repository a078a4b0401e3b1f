// The vertex stage (shaders/vertex_stage.comp): each vertex to window coordinates, with its
// Gouraud colour, or its lighting-frame position where setup lights faces from it.
#include "stages.h"

namespace ro::gpu {

void size_vertex_stage(GpuFrame& f) {
  f.buffers.ensure(BINDING_VERTICES_OUT, std::uint64_t(f.params.vertex_count) * sizeof(GpuVertex), "window vertices");
}

void record_vertex_stage(GpuFrame& f) {
  f.pipelines.dispatch(f.recorder, f.pipeline(VERTEX), f.params, f.params.vertex_count);
}

}  // namespace ro::gpu
