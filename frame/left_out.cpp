#include "left_out.h"

namespace ro {

const std::array<OmissionInfo, OMISSION_COUNT>& omissions() {
  using O = Omission;
  static const std::array<OmissionInfo, OMISSION_COUNT> table = {{
      {O::vertex_lighting, "vertex lighting", "FramePlan::vertex_lighting", "row \"vertex lighting\""},
      {O::face_lighting, "face lighting", "FramePlan::face_lighting", "row \"face lighting\""},
      {O::texture, "texture", "FramePlan::texture", "row \"texture\""},
      {O::depth_output, "depth output", "FramePlan::write_depth", "row \"depth / id / texel output\""},
      {O::id_output, "id output", "FramePlan::write_ids", "row \"depth / id / texel output\""},
      {O::texel_output, "texel output", "FramePlan::write_texels", "row \"depth / id / texel output\""},
      {O::near_far_test, "near/far test", "FramePlan::near_far_test",
       "row \"near/far test\"; \"Depths inside [0, 1), without testing\""},
      {O::depth_test, "depth test", "FramePlan::depth_test", "row \"depth test\"; \"No pixel covered twice, per frame\""},
      {O::barycentrics, "barycentrics", "FramePlan::barycentrics", "row \"barycentrics\""},
      {O::untouched_tiles_resolve, "resolve of untouched tiles", "GpuFrameChoices::tiled",
       "row \"resolve of untouched tiles (gpu)\"; \"The resolve of tiles nothing touched, on the gpu\""},
      {O::binning_pass, "binning pass", "GpuFrameChoices::planned_binning", "row \"binning pass (gpu)\""},
      {O::small_triangle_binning, "binning of small triangles by tile", "GpuFrameChoices::planned_binning",
       "row \"binning of small triangles by tile (gpu)\""},
      {O::pixels_outside_run, "pixels of a row outside its covered run", "GpuFrameChoices::planned_binning",
       "row \"pixels of a row outside its covered run (gpu)\""},
      {O::setup_record_vertices, "vertex positions and indices in the setup record", "GpuFrameChoices::lean_records",
       "row \"vertex positions and indices in the setup record (gpu)\""},
      {O::face_lighting_from_model, "face lighting from the model positions", "FramePlan::vertex_lighting",
       "row \"face lighting from the model positions (gpu)\""},
      {O::resolve_per_pixel, "one resolve invocation a pixel", "GpuFrameChoices::wide_resolve",
       "row \"one resolve invocation a pixel (gpu)\""},
      {O::resolve, "resolve", "GpuFrameChoices::raster_colours", "row \"resolve (gpu)\""},
      {O::wireframe_resolve, "wireframe resolve", "GpuFrameChoices::wire_direct", "row \"wireframe resolve (gpu)\""},
      {O::edges64, "64-bit edge functions", "GpuFrameChoices::small_edges",
       "row \"64-bit edge functions (gpu)\"; \"32-bit edge arithmetic on the gpu\""},
      {O::single_cover_depth_test, "depth test and resolve of tiles one object covers once", "GpuFrameChoices::split_tiles",
       "row \"depth test and resolve of tiles one object covers once (gpu)\"; \"Split tiles, on the gpu\""},
      {O::keyed_raster_items, "keyed raster over the single-cover objects' items", "GpuFrameChoices::keyed_copies",
       "row \"keyed raster over the single-cover objects' items (gpu)\""},
      {O::quad_stores, "one colour store a pixel where the raster shades", "GpuFrameChoices::quad_stores",
       "row \"one colour store a pixel where the raster shades (gpu)\""},
      {O::single_cover_texture, "texture sampling in the single-cover tiles", "GpuFrameChoices::untextured_single_cover",
       "row \"texture sampling in the single-cover tiles (gpu)\""},
      {O::colour_read_back, "colour read-back copy", "GpuFrameChoices::colour_in_place", "row \"colour read-back copy (gpu)\""},
  }};
  return table;
}

const OmissionInfo& omission(Omission id) { return omissions()[std::size_t(id)]; }

}  // namespace ro
