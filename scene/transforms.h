// Model, view, orthographic and viewport transforms, composed on the host in float32 (both
// backends receive the same composed matrices), and the choice of lighting frame.
#pragma once
#include <glm/glm.hpp>
#include <string>

#include "scene.h"

namespace ro {

struct FrameTransforms {
  glm::mat4 view, projection, viewport;
  glm::mat4 view_to_window;  // viewport * projection * view, composed once per frame
  // Perspective: clip w is the eye-space depth, and the near plane is w = near (raster_shared.h's
  // clip_perspective); orthographic frames have w = 1.
  bool perspective = false;
  float near = 0.0f;
};

// Everything the vertex stage needs for one object.
struct ObjectTransforms {
  glm::mat4 model;
  glm::mat4 model_to_window;
  // Lighting is done in "the lighting frame": the model frame when the model matrix is a
  // similarity (to_light_frame = identity, light moved by the inverse model matrix), else the
  // world frame (to_light_frame = model, normals by the inverse-transpose).
  bool model_frame_lighting = true;
  glm::mat4 to_light_frame{1.0f};
  glm::mat4 normal_to_light_frame{1.0f};
  glm::vec3 light_position{0.0f};  // in the lighting frame
};

// Why lookAt(eye, target, up) has no frame, as "camera.KEY: problem", or "" when it has one:
// eye equal to target (no view direction), up zero or parallel to the view direction (no
// horizontal axis). Parallel means sin(angle) < 1e-6, a test that does not depend on the units.
std::string camera_problem(glm::vec3 eye, glm::vec3 target, glm::vec3 up);

// Throws InputError (naming the scene file and the camera key) for a degenerate camera.
FrameTransforms frame_transforms(const Scene& scene);

// Why a model matrix's linear part is singular, or "" when it is invertible. The test is
// relative to the matrix's own scale, so a mesh in millimetres (scale 1e-7) or light years
// passes: a column of length 0 or not finite, columns nearly dependent (|det| below 1e-6 of
// the product of the column lengths), or an inverse that overflows float32.
std::string singular_matrix_problem(const glm::mat3& linear);

// The object's model matrix T * R(axis, angle_deg + extra_angle_deg) * S. Throws InputError
// (naming the mesh) when it is not invertible.
ObjectTransforms object_transforms(const ObjectDesc& object, float extra_angle_deg,
                                   const FrameTransforms& frame, const Light& light);

}  // namespace ro
