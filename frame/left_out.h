// Every item a frame may leave out, as data: its name (what --explain and the stats' left_out
// print), the one field whose value makes a backend skip it, and where docs/numerics.md proves
// that skipping it cannot change a bit. The plan (frame_plan.cpp) and the gpu's own choices
// (gpu/frame_choices.cpp) list an item only by setting that field, from these tables, so the
// printed plan and what the backends do cannot drift apart (tests/test_left_out.cpp).
#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace ro {

enum class Omission : std::uint8_t {
  // The frame plan's (FramePlan fields, cleared when left out), every backend.
  vertex_lighting, face_lighting, texture, depth_output, id_output, texel_output, near_far_test, depth_test,
  barycentrics,
  // The gpu's (GpuFrameChoices fields, set when left out, and one FramePlan field).
  untouched_tiles_resolve, binning_pass, small_triangle_binning, pixels_outside_run, setup_record_vertices,
  face_lighting_from_model, resolve_per_pixel, resolve, wireframe_resolve, edges64, single_cover_depth_test,
  keyed_raster_items, quad_stores, single_cover_texture, colour_read_back,
  count
};
constexpr std::size_t OMISSION_COUNT = std::size_t(Omission::count);

struct OmissionInfo {
  Omission id;
  const char* item;   // e.g. "depth test"
  const char* field;  // "FramePlan::depth_test" or "GpuFrameChoices::tiled": what a backend reads
  const char* proof;  // docs/numerics.md, "Leaving out": the table row that proves it, and a
                      // paragraph where the proof is longer than a row
};

const std::array<OmissionInfo, OMISSION_COUNT>& omissions();
const OmissionInfo& omission(Omission id);

struct LeftOut {
  Omission what;
  std::string item;    // omission(what).item
  std::string reason;  // why this frame does not need it
};

inline LeftOut left_out(Omission what, std::string reason) { return {what, omission(what).item, std::move(reason)}; }

}  // namespace ro
