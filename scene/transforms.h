// Model, view, orthographic and viewport transforms, composed on the host in float32 (both
// backends receive the same composed matrices), and the choice of lighting frame.
#pragma once
#include <glm/glm.hpp>

#include "scene.h"

namespace ro {

struct FrameTransforms {
  glm::mat4 view, projection, viewport;
  glm::mat4 view_to_window;  // viewport * projection * view, composed once per frame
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

FrameTransforms frame_transforms(const Scene& scene);

// The object's model matrix T * R(axis, angle_deg + extra_angle_deg) * S. Throws InputError
// (naming the mesh) when it is not invertible.
ObjectTransforms object_transforms(const ObjectDesc& object, float extra_angle_deg,
                                   const FrameTransforms& frame, const Light& light);

}  // namespace ro
