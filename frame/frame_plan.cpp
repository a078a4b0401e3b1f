#include "frame_plan.h"

#include <algorithm>
#include <cmath>

#include "raster_shared.h"
#include "single_cover.h"
#include "transforms.h"

namespace ro {
namespace {

// Bounds on what the float32 vertex transform can give for row r of model_to_window over the
// mesh's bounding box, for every vertex: the affine row's exact extremes at the box corners
// (double: products of floats are exact, the three sums add under 2^-51 relative) widened by
// 5 u of its magnitude, above the gamma_4 ~ 4 u bound of the float evaluation's four roundings.
struct Range {
  double lo, hi;
};
Range row_range(const glm::mat4& m, int r, const MeshShape& s) {
  double lo = m[3][r], hi = m[3][r], magnitude = std::fabs(double(m[3][r]));
  for (int j = 0; j < 3; ++j) {
    const double a = double(m[j][r]) * s.lo[j], b = double(m[j][r]) * s.hi[j];
    lo += std::min(a, b), hi += std::max(a, b);
    magnitude += std::max(std::fabs(a), std::fabs(b));
  }
  const double margin = 5.0 * 0x1p-24 * magnitude;
  return {lo - margin, hi + margin};
}

bool is_faceted(Mode m) { return m == Mode::faceted || m == Mode::texture_faceted; }

}  // namespace

bool* plan_field(FramePlan& p, Omission what) {
  switch (what) {
    case Omission::vertex_lighting: return &p.vertex_lighting;
    case Omission::face_lighting: return &p.face_lighting;
    case Omission::texture: return &p.texture;
    case Omission::depth_output: return &p.write_depth;
    case Omission::id_output: return &p.write_ids;
    case Omission::texel_output: return &p.write_texels;
    case Omission::near_far_test: return &p.near_far_test;
    case Omission::depth_test: return &p.depth_test;
    case Omission::barycentrics: return &p.barycentrics;
    default: return nullptr;
  }
}

bool has_gouraud_pass(Mode m) { return m == Mode::smooth || m == Mode::texture_smooth || m == Mode::multi_object; }

bool has_texture_pass(Mode m) {
  return m == Mode::texture || m == Mode::texture_faceted || m == Mode::texture_smooth || m == Mode::multi_object;
}

FramePlan plan_frame(const LoadedScene& loaded, Mode mode, float angle_deg, const FrameOutputs& outputs, bool full,
                     const FixedGrid& grid) {
  FramePlan p;
  if (full) return p;
  // The only way an item gets listed: clearing its field (left_out.h).
  auto leave_out = [&](Omission what, std::string reason) {
    *plan_field(p, what) = false;
    p.left_out.push_back(left_out(what, std::move(reason)));
  };
  const std::string mode_text = "mode " + std::string(mode_name(mode));
  if (!has_gouraud_pass(mode)) leave_out(Omission::vertex_lighting, mode_text + " has no Gouraud colour");
  if (!is_faceted(mode)) leave_out(Omission::face_lighting, mode_text + " has no faceted colour");
  if (!has_texture_pass(mode)) leave_out(Omission::texture, mode_text + " samples no texels");
  if (!outputs.depth) leave_out(Omission::depth_output, "no depth buffer was asked for");
  if (!outputs.ids) leave_out(Omission::id_output, "no triangle-id buffer was asked for");
  if (!outputs.texels) leave_out(Omission::texel_output, "no texel-index buffer was asked for");

  if (mode == Mode::wireframe) {
    leave_out(Omission::depth_test, "wireframe draws every front-facing outline");
    leave_out(Omission::near_far_test, "wireframe has no fragments to clip in depth");
    leave_out(Omission::barycentrics, "wireframe interpolates nothing");
    return p;
  }

  // Near/far: every vertex depth provably in [0, 1 - 2^-20] and no triangle clipped (so weights
  // are in [0, 1]): then every interpolated depth is in [0, 1) (docs/numerics.md).
  const FrameTransforms frame = frame_transforms(loaded.scene);
  // The near/far and single-cover proofs are for the orthographic camera (w = 1): a perspective
  // frame keeps the depth test and the per-fragment near/far test (docs/perspective.md).
  if (frame.perspective) return p;
  bool depths_inside = true, within_band = true;
  for (const LoadedObject& o : loaded.objects) {
    const MeshShape& s = o.mesh->shape;
    if (!s.analysed) {
      depths_inside = within_band = false;
      break;
    }
    const ObjectTransforms t = object_transforms(o.desc, angle_deg, frame, loaded.scene.light);
    const Range x = row_range(t.model_to_window, 0, s), y = row_range(t.model_to_window, 1, s);
    const Range z = row_range(t.model_to_window, 2, s);
    const double band = grid.band;
    within_band = within_band && x.lo >= -band && x.hi <= band && y.lo >= -band && y.hi <= band;
    depths_inside = depths_inside && z.lo >= 0.0 && z.hi <= 1.0 - 0x1p-20;
  }
  if (depths_inside && within_band)
    leave_out(Omission::near_far_test, "every vertex depth is inside [0, 1 - 2^-20] and no triangle reaches the guard band");

  // Depth test: one mesh whose front-facing triangles cover every pixel at most once.
  p.covers_once.assign(loaded.objects.size(), false);
  for (size_t i = 0; i < loaded.objects.size(); ++i) {
    const LoadedObject& o = loaded.objects[i];
    if (!o.mesh->shape.convex) continue;
    const ObjectTransforms t = object_transforms(o.desc, angle_deg, frame, loaded.scene.light);
    p.covers_once[i] = fronts_cover_once(*o.mesh, t.model_to_window, grid).empty();
  }
  if (loaded.objects.size() == 1 && p.covers_once[0])
    leave_out(Omission::depth_test,
              "one closed convex mesh, and its front faces' snapped outline is one convex loop: no pixel is covered twice");

  const bool interpolates = mode != Mode::faceted || p.depth_test || p.near_far_test || p.write_depth;
  if (!interpolates) leave_out(Omission::barycentrics, "faceted colour is constant per triangle and no depth is needed");
  return p;
}

std::string explain(const FramePlan& plan) {
  std::string s;
  for (const LeftOut& l : plan.left_out) s += "left out: " + l.item + ": " + l.reason + "\n";
  if (s.empty()) s = "left out: nothing (the whole pipeline runs)\n";
  return s;
}

}  // namespace ro
