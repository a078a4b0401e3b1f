// The CPU reference renderer: one frame of a loaded scene in one mode.
#pragma once
#include "fixed_grid.h"
#include "frame_result.h"

namespace ro {

// Renders at angle_deg (added to every object's own angle). Scene size gives the framebuffer.
// The frame plan (frame/frame_plan.h) decides what is left out: nothing with request.full, and
// buffers the request does not ask for are left empty.
RenderResult render_cpu(const LoadedScene& scene, Mode mode, float angle_deg, const FrameRequest& request = {});
// The same into `out`, reusing its buffers when the size matches (for animation and benchmarks).
// `grid`: the contract's, or a fixed-point numeric variant's (cpu/variant_renderer.h), which
// then runs through this same renderer and frame plan.
void render_cpu(const LoadedScene& scene, Mode mode, float angle_deg, RenderResult& out, const FrameRequest& request = {},
                const FixedGrid& grid = {});

}  // namespace ro
