// What a frame on the compute backend runs, decided once: the frame plan's decisions
// (frame/frame_plan.h) and the gpu's own, each a named field. The stages read these fields, the
// pipelines are specialised from them (plan bits), and the stats' left_out is listed from them
// (frame/left_out.h), so what runs and what --explain says cannot drift apart.
#pragma once
#include <cstdint>
#include <vector>

#include "frame_plan.h"
#include "gpu_layout.h"
#include "mode.h"

namespace ro::gpu {

struct GpuFrameChoices {
  bool wireframe = false;
  // A planned frame (not --full) of the int64 fixed-point grids (the contract's and the study's
  // fixed variants): only these leave anything out; the 32-bit wrapping and float variants run whole.
  bool leaving_out = false;
  // Set when the item is left out (left_out.h); each decided before the frame unless said.
  bool raster_colours = false;    // no resolve: one fragment a pixel and only colour, so the raster shades
  bool tiled = false;             // the resolve only where binning put work
  bool wire_direct = false;       // wireframe without ids: outlines store their colour object by object
  bool planned_binning = false;   // setup bins (no binning pass), small boxes one item, rows walked by run
  bool lean_records = false;      // setup records without the snapped vertices and indices
  bool light_frame_vertices = false;  // faceted without Gouraud: the vertex stage lights the corners' frame
  bool wide_resolve = false;      // the tiled resolve takes four pixels of a row an invocation
  bool split_tiles = false;       // tiles one object covers once shaded by the raster, the others keyed
  bool quad_stores = false;       // the shading raster stores whole groups of four pixels
  bool untextured_single_cover = false;  // split tiles in a texture mode where no single-cover object has one
  bool colour_in_place = false;   // the caller's colour buffer imported (set once it is)
  bool small_edges = false;       // 32-bit edge values (after setup: from its counters)
  bool keyed_copies = false;      // the keyed raster over the front and its copies (after setup)

  // The buffers the resolve would have written everywhere are filled before the frame instead.
  bool prefilled() const { return tiled || wire_direct || raster_colours; }
  bool shades_in_raster() const { return raster_colours || split_tiles; }
};

// Before the frame. `objects` get their tile bits (split tiles).
GpuFrameChoices choose_frame(const FramePlan& plan, Mode mode, bool leaving_out, std::uint32_t width,
                             std::vector<GpuObject>& objects);
// After setup, from its counters: 32-bit edges where no kept triangle is too large and none was
// clipped; the keyed raster's copies where they fit the work buffer and one row of workgroups.
void choose_after_setup(GpuFrameChoices& c, const std::uint64_t* counters, bool clipping, std::uint32_t work_capacity,
                        std::uint32_t max_groups_x);

// The pipelines' plan bits (PLAN_*): of the first submission (vertex, setup, binning), of the
// keyed raster and resolve, and of split tiles' shading raster.
std::uint32_t setup_plan_bits(const FramePlan& plan, const GpuFrameChoices& c);
std::uint32_t keyed_plan_bits(const FramePlan& plan, const GpuFrameChoices& c);
std::uint32_t shading_plan_bits(const FramePlan& plan, const GpuFrameChoices& c, Mode mode);

// The field of `c` that says `what` (one of the gpu's omissions) is left out; null for the plan's.
const bool* choice_field(const GpuFrameChoices& c, Omission what);
// The gpu's left-out items of the frame, in left_out.h's order, after the plan's.
std::vector<LeftOut> gpu_left_out(const GpuFrameChoices& c, int subpixel_bits, std::uint32_t small_edge_extent);

}  // namespace ro::gpu
