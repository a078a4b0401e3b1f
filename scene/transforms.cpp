#include "transforms.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "errors.h"

namespace ro {
namespace {

// A similarity's linear part L has L^T L = s^2 I: the columns are orthogonal, of equal length.
bool is_similarity(const glm::mat4& model) {
  glm::mat3 linear(model);
  glm::mat3 gram = glm::transpose(linear) * linear;
  float s2 = gram[0][0];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::fabs(gram[i][j] - (i == j ? s2 : 0.0f)) > 1e-5f * s2) return false;
  return true;
}

}  // namespace

FrameTransforms frame_transforms(const Scene& scene) {
  const Camera& c = scene.camera;
  const float aspect = float(scene.width) / float(scene.height);
  const float left = c.left.value_or(c.bottom * aspect);
  const float right = c.right.value_or(c.top * aspect);
  FrameTransforms f;
  f.view = glm::lookAt(c.eye, c.target, c.up);
  f.projection = glm::ortho(left, right, c.bottom, c.top, c.near, c.far);  // z_ndc in [-1,1]
  // NDC -> window: x in [0,W], y in [0,H] (y up), z in [0,1].
  const float w = float(scene.width), h = float(scene.height);
  f.viewport = glm::mat4(1.0f);
  f.viewport[0][0] = w * 0.5f, f.viewport[3][0] = w * 0.5f;
  f.viewport[1][1] = h * 0.5f, f.viewport[3][1] = h * 0.5f;
  f.viewport[2][2] = 0.5f, f.viewport[3][2] = 0.5f;
  f.view_to_window = f.viewport * f.projection * f.view;
  return f;
}

ObjectTransforms object_transforms(const ObjectDesc& object, float extra_angle_deg,
                                   const FrameTransforms& frame, const Light& light) {
  glm::mat4 model = glm::translate(glm::mat4(1.0f), object.translation);
  model = glm::rotate(model, glm::radians(object.angle_deg + extra_angle_deg),
                      glm::normalize(object.rotation_axis));
  model = glm::scale(model, object.scale);
  const float det = glm::determinant(glm::mat3(model));
  if (!std::isfinite(det) || std::fabs(det) < 1e-12f)
    input_error(object.mesh, "the model matrix is not invertible (is a scale 0?)");

  ObjectTransforms t;
  t.model = model;
  t.model_to_window = frame.view_to_window * model;
  t.model_frame_lighting = is_similarity(model);
  if (t.model_frame_lighting) {
    t.light_position = glm::vec3(glm::inverse(model) * glm::vec4(light.position, 1.0f));
  } else {
    t.to_light_frame = model;
    t.normal_to_light_frame = glm::mat4(glm::transpose(glm::inverse(glm::mat3(model))));
    t.light_position = light.position;
  }
  return t;
}

}  // namespace ro
