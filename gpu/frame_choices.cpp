#include "frame_choices.h"

#include <algorithm>
#include <string>

#include "plan_bits.h"

namespace ro::gpu {
namespace {

// A small-edge extent of `units` at `bits` subpixel bits, for the left-out reason: "127 pixels",
// or below a pixel "2047/4096 pixel".
std::string extent_text(std::uint32_t units, int bits) {
  const std::uint32_t pixels = units >> bits;
  if (pixels >= 1) return std::to_string(pixels) + (pixels == 1 ? " pixel" : " pixels");
  return std::to_string(units) + "/" + std::to_string(1 << bits) + " pixel";
}

// Why each of the gpu's items can go, where its field is set (the 64-bit edges' reason names the
// frame's extent, so it is written below).
const char* reason(Omission what) {
  switch (what) {
    case Omission::untouched_tiles_resolve:
      return "binning listed the 16x16 tiles that some triangle's box touches; the others keep the background, filled";
    case Omission::binning_pass: return "setup bins each triangle it keeps, from the box in its registers";
    case Omission::small_triangle_binning:
      return "a triangle whose pixel box is at most 32x32 is one work item, walked whole, whatever tiles it straddles";
    case Omission::pixels_outside_run:
      return "a row's covered pixels are one run (three half-lines of x meet in one interval): the raster walks from its first to its last";
    case Omission::setup_record_vertices:
      return "the raster reads the shade record's 32-bit copies of the snapped vertices (exact inside the guard band); only the wireframe reads the indices";
    case Omission::face_lighting_from_model:
      return "the mode has no Gouraud colour: the vertex stage puts each vertex in the lighting frame once, where the colour would be, and setup lights each face from its corners";
    case Omission::resolve_per_pixel:
      return "the width is a multiple of 4: each invocation resolves four pixels of a row, one vector access for the four";
    case Omission::resolve:
      return "one fragment a pixel (no depth test) and only colour asked for: the raster shades each fragment and stores its colour";
    case Omission::wireframe_resolve:
      return "no triangle ids were asked for: the outlines are drawn object by object, storing their colour";
    case Omission::single_cover_depth_test:
      return "setup marked each tile with the objects whose triangles touch it; a tile only an object whose front faces cover each pixel once reaches gets one fragment a pixel: the raster shades it";
    case Omission::keyed_raster_items:
      return "the shading raster copied for it only the items that reach a keyed tile, and counted its grid on the device (an indirect dispatch)";
    case Omission::quad_stores:
      return "rows are whole groups of four pixels and no fragment is dropped: each covered group of four of a row is stored as one vector";
    case Omission::single_cover_texture: return "no object drawn there has a texture: its texels are white";
    case Omission::colour_read_back:
      return "the device works in host memory: the caller's colour buffer was imported (VK_EXT_external_memory_host) and written in place";
    default: return "";
  }
}

}  // namespace

GpuFrameChoices choose_frame(const FramePlan& plan, Mode mode, bool leaving_out, std::uint32_t width,
                             std::vector<GpuObject>& objects) {
  GpuFrameChoices c;
  c.wireframe = mode == Mode::wireframe;
  c.leaving_out = leaving_out;
  if (!leaving_out) {
    for (GpuObject& o : objects) o.tile_bit = 1u;
    return c;
  }
  const bool only_colour = !plan.write_depth && !plan.write_ids && !plan.write_texels;
  // No resolve at all where the plan proved one fragment a pixel (the depth test left out) and
  // only colour is returned: the raster shades each fragment with the resolve's functions.
  c.raster_colours = !c.wireframe && !plan.depth_test && only_colour;
  // Else the resolve only where binning put work (--full and the study's variants resolve every pixel).
  c.tiled = !c.wireframe && !c.raster_colours;
  // Wireframe without a resolve where no ids are returned: the outlines object by object, each
  // storing its colour, so the last object drawn at a pixel gives its colour, as on the cpu.
  c.wire_direct = c.wireframe && !plan.write_ids;
  c.planned_binning = !c.wireframe;
  c.lean_records = c.planned_binning && plan.barycentrics;
  c.light_frame_vertices = plan.face_lighting && !plan.vertex_lighting;  // common.glsl's light_frame_vertices()
  static_assert(TILE_SIZE * TILE_SIZE % (4 * LOCAL_SIZE) == 0, "a tile is whole workgroups of four pixels an invocation");
  c.wide_resolve = c.tiled && width % 4 == 0;
  // Split tiles: a depth-tested frame of several objects, one of them covering each pixel at most
  // once, colour only. Binning marks each tile with its objects' bits; a tile only such an object
  // reaches is shaded by the raster (one fragment a pixel), the others keyed and resolved.
  c.split_tiles = c.tiled && plan.depth_test && objects.size() > 1 && only_colour &&
                  std::find(plan.covers_once.begin(), plan.covers_once.end(), true) != plan.covers_once.end();
  // The raster that shades stores whole groups of four pixels of a row where rows are whole
  // groups and no fragment is dropped by the near/far test.
  c.quad_stores = c.shades_in_raster() && width % 4 == 0 && !plan.near_far_test;
  bool single_cover_textured = false;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    objects[i].tile_bit = !c.split_tiles ? 1u : plan.covers_once[i] && i < TILE_OBJECT_BITS ? 1u << i : TILE_KEYED;
    single_cover_textured = single_cover_textured || (objects[i].tile_bit < TILE_KEYED && objects[i].texture_width != 0);
  }
  c.untextured_single_cover = c.split_tiles && has_texture_pass(mode) && !single_cover_textured;
  return c;
}

void choose_after_setup(GpuFrameChoices& c, const std::uint64_t* counters, bool clipping, std::uint32_t work_capacity,
                        std::uint32_t max_groups_x) {
  c.small_edges = c.leaving_out && !c.wireframe && !clipping && counters[COUNTER_LARGE_EDGES] == 0;
  const std::uint64_t front = counters[COUNTER_WORK_ITEMS], back = counters[COUNTER_BACK_ITEMS];
  c.keyed_copies = c.split_tiles && front + 2 * back <= work_capacity && (front + back + LOCAL_SIZE - 1) / LOCAL_SIZE <= max_groups_x;
}

std::uint32_t setup_plan_bits(const FramePlan& p, const GpuFrameChoices& c) {
  return (p.depth_test ? PLAN_DEPTH_TEST : 0) | (p.near_far_test ? PLAN_NEAR_FAR : 0) |
         (p.vertex_lighting ? PLAN_VERTEX_LIGHTING : 0) | (p.face_lighting ? PLAN_FACE_LIGHTING : 0) |
         (p.texture ? PLAN_TEXTURE : 0) | (p.write_depth ? PLAN_WRITE_DEPTH : 0) | (p.write_ids ? PLAN_WRITE_IDS : 0) |
         (p.write_texels ? PLAN_WRITE_TEXELS : 0) | (p.barycentrics ? PLAN_BARYCENTRICS : 0) | PLAN_EDGES64 |
         (c.tiled ? PLAN_TILED_RESOLVE : 0) | (c.wire_direct ? 0 : PLAN_WIRE_RESOLVE) | (c.raster_colours ? 0 : PLAN_RESOLVE) |
         (c.planned_binning ? PLAN_FUSED_BINNING | PLAN_WHOLE_BOXES | PLAN_ROW_RUNS : 0) |
         (c.wide_resolve ? PLAN_WIDE_RESOLVE : 0) | (c.lean_records ? PLAN_LEAN_RECORDS : 0) |
         (c.split_tiles ? PLAN_SPLIT_TILES : 0) | (c.quad_stores ? PLAN_QUAD_STORES : 0);
}

std::uint32_t keyed_plan_bits(const FramePlan& p, const GpuFrameChoices& c) {
  const std::uint32_t bits = setup_plan_bits(p, c);
  return (c.small_edges ? bits & ~PLAN_EDGES64 : bits) | (c.keyed_copies ? PLAN_KEYED_COPIES : 0);
}

// The split frame's shading raster: one fragment a pixel, no depth test, no resolve. It draws
// only the single-cover objects: no texture sampling where none of them has a texture (white
// texels), and no weights where then nothing is interpolated and no depth clipped.
std::uint32_t shading_plan_bits(const FramePlan& p, const GpuFrameChoices& c, Mode mode) {
  const bool texture = has_texture_pass(mode) && !c.untextured_single_cover;
  const bool interpolates = p.near_far_test || mode == Mode::depth || has_gouraud_pass(mode) || texture;
  return keyed_plan_bits(p, c) & ~(PLAN_RESOLVE | PLAN_DEPTH_TEST) & ~(texture ? 0u : PLAN_TEXTURE) &
         ~(interpolates ? 0u : PLAN_BARYCENTRICS);
}

const bool* choice_field(const GpuFrameChoices& c, Omission what) {
  switch (what) {
    case Omission::untouched_tiles_resolve: return &c.tiled;
    case Omission::binning_pass:
    case Omission::small_triangle_binning:
    case Omission::pixels_outside_run: return &c.planned_binning;
    case Omission::setup_record_vertices: return &c.lean_records;
    case Omission::face_lighting_from_model: return &c.light_frame_vertices;
    case Omission::resolve_per_pixel: return &c.wide_resolve;
    case Omission::resolve: return &c.raster_colours;
    case Omission::wireframe_resolve: return &c.wire_direct;
    case Omission::edges64: return &c.small_edges;
    case Omission::single_cover_depth_test: return &c.split_tiles;
    case Omission::keyed_raster_items: return &c.keyed_copies;
    case Omission::quad_stores: return &c.quad_stores;
    case Omission::single_cover_texture: return &c.untextured_single_cover;
    case Omission::colour_read_back: return &c.colour_in_place;
    default: return nullptr;
  }
}

std::vector<LeftOut> gpu_left_out(const GpuFrameChoices& c, int subpixel_bits, std::uint32_t small_edge_extent) {
  std::vector<LeftOut> items;
  for (std::size_t k = 0; k < OMISSION_COUNT; ++k) {
    const Omission what = Omission(k);
    const bool* field = choice_field(c, what);
    if (!field || !*field) continue;
    items.push_back(what == Omission::edges64
                        ? left_out(what, "every kept triangle spans at most " + extent_text(small_edge_extent, subpixel_bits) +
                                             ", so every edge value fits in 31 bits")
                        : left_out(what, reason(what)));
  }
  return items;
}

}  // namespace ro::gpu
