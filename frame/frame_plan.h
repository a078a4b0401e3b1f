// The frame plan: what a frame may leave out, derived once before the frame from the scene, the
// mode, the angle and the outputs asked for, and used by every backend (docs/numerics.md,
// "Leaving out", has each proof). A plan made with `full` leaves nothing out; the tests render
// every bundled scene both ways and get the same bits.
#pragma once
#include <string>
#include <vector>

#include "fixed_grid.h"
#include "left_out.h"
#include "mode.h"
#include "scene.h"

namespace ro {

// The buffers a caller reads besides colour. Compare, the study and the viewer's diff view ask
// for everything; `raster render` for what its options write.
struct FrameOutputs {
  bool depth = true;
  bool ids = true;
  bool texels = true;
  static FrameOutputs all() { return {}; }
  static FrameOutputs colour_only() { return {false, false, false}; }
};

struct FramePlan {
  bool depth_test = true;       // depth buffer and the strictly-less test
  bool near_far_test = true;    // per-fragment z in [0,1]
  bool vertex_lighting = true;  // Lambert at each vertex (Gouraud)
  bool face_lighting = true;    // Lambert at each centroid (faceted)
  bool texture = true;          // texture coordinates, texel fetch, the texture upload
  bool barycentrics = true;     // weights at each fragment (anything interpolated)
  bool write_depth = true;      // the depth buffer is returned
  bool write_ids = true;        // the triangle-id buffer is returned
  bool write_texels = true;     // the texel-index buffer is returned
  // Per object, in scene order: its front-facing triangles cover every pixel at most once (a
  // closed convex mesh whose front faces' snapped outline is one convex loop). A pixel only such
  // an object can reach needs no depth test (the gpu's split tiles). All false in a full plan.
  std::vector<bool> covers_once;
  std::vector<LeftOut> left_out;  // one entry for each field above that is cleared (left_out.h)
};

// The field of `plan` that says whether `what` (one of the plan's omissions) runs; null for the
// gpu's own omissions.
bool* plan_field(FramePlan& plan, Omission what);

// Modes that sample texels; modes that interpolate the vertex (Gouraud) colours.
bool has_texture_pass(Mode mode);
bool has_gouraud_pass(Mode mode);

// `full`: the whole pipeline, nothing left out (--full). `grid`: the frame's fixed-point grid
// (the guard band and the snapped positions the proofs decide on).
FramePlan plan_frame(const LoadedScene& scene, Mode mode, float angle_deg, const FrameOutputs& outputs, bool full,
                     const FixedGrid& grid = {});

// The plan's left-out items, one line each: "left out: ITEM: REASON".
std::string explain(const FramePlan& plan);

}  // namespace ro
