// The CPU reference renderer: one frame of a loaded scene in one mode.
#pragma once
#include "frame_result.h"

namespace ro {

// Renders at angle_deg (added to every object's own angle). Scene size gives the framebuffer.
RenderResult render_cpu(const LoadedScene& scene, Mode mode, float angle_deg);
// The same into `out`, reusing its buffers when the size matches (for animation and benchmarks).
void render_cpu(const LoadedScene& scene, Mode mode, float angle_deg, RenderResult& out);

}  // namespace ro
