#include "transforms.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "errors.h"

namespace ro {
namespace {

// A similarity's linear part L has L^T L = s^2 I: the columns are orthogonal, of equal length.
// In double, so tiny and huge scales (1e-30, 1e30) neither underflow nor overflow the squares.
bool is_similarity(const glm::mat4& model) {
  const glm::dmat3 linear(model);
  const glm::dmat3 gram = glm::transpose(linear) * linear;
  const double s2 = gram[0][0];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::fabs(gram[i][j] - (i == j ? s2 : 0.0)) > 1e-5 * s2) return false;
  return true;
}

bool finite(const glm::mat4& m) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!std::isfinite(m[i][j])) return false;
  return true;
}

}  // namespace

Camera perspective_camera(Camera c, std::optional<float> fovy_deg) {
  if (c.projection == Projection::orthographic) {
    c.projection = Projection::perspective;
    c.fovy_deg = 40.0f, c.near = 1.0f, c.far = 100.0f, c.frustum = false;
    c.left.reset(), c.right.reset();
  }
  if (fovy_deg) c.fovy_deg = *fovy_deg, c.frustum = false, c.left.reset(), c.right.reset();
  return c;
}

Camera orthographic_camera(const Camera& c) {
  if (c.projection == Projection::orthographic) return c;
  Camera seed;
  seed.eye = c.eye, seed.target = c.target, seed.up = c.up;
  return seed;
}

std::string camera_values_problem(const Camera& c) {
  const float values[] = {c.bottom, c.top, c.near, c.far, c.fovy_deg, c.left.value_or(0.0f), c.right.value_or(0.0f)};
  const char* keys[] = {"bottom", "top", "near", "far", "fovy_deg", "left", "right"};
  for (int i = 0; i < 7; ++i)
    if (!std::isfinite(values[i])) return std::string("camera.") + keys[i] + ": must be finite";
  if (c.projection == Projection::perspective) {
    if (!(c.near > 0.0f)) return "camera.near: must be greater than 0 for a perspective camera";
    if (!c.frustum && !(c.fovy_deg > 0.0f && c.fovy_deg < 180.0f))
      return "camera.fovy_deg: must be between 0 and 180 degrees (exclusive)";
  }
  if (!(c.far > c.near)) return "camera.far: must be greater than near";
  return "";
}

std::string camera_problem(glm::vec3 eye, glm::vec3 target, glm::vec3 up) {
  // In double: the products of float32 inputs are exact, so the test sees the inputs' geometry.
  const glm::dvec3 f = glm::dvec3(target) - glm::dvec3(eye), u(up);
  const double lf = glm::length(f), lu = glm::length(u);
  if (!(lf > 0.0)) return "camera.eye: equals camera.target, so there is no view direction";
  if (!(lu > 0.0)) return "camera.up: must not be zero";
  if (!std::isfinite(lf) || !std::isfinite(lu)) return "camera.eye: too far from camera.target for float32";
  if (glm::length(glm::cross(f, u)) < 1e-6 * lf * lu)
    return "camera.up: parallel to the view direction (camera.target - camera.eye), so the view has no horizontal axis";
  return "";
}

std::string singular_matrix_problem(const glm::mat3& linear) {
  double length[3];
  for (int i = 0; i < 3; ++i) {
    length[i] = glm::length(glm::dvec3(linear[i]));
    if (!std::isfinite(length[i])) return "the model matrix is not finite";
    if (!(length[i] > 0.0)) return "the model matrix is not invertible (scale component " + std::to_string(i) + " is 0)";
  }
  const double det = glm::determinant(glm::dmat3(linear));
  if (!(std::fabs(det) >= 1e-6 * length[0] * length[1] * length[2]))
    return "the model matrix is not invertible (its columns are nearly dependent)";
  const glm::mat3 inverse = glm::inverse(linear);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!std::isfinite(inverse[i][j])) return "the model matrix's inverse overflows float32 (a scale below ~1e-38?)";
  return "";
}

FrameTransforms frame_transforms(const Scene& scene) {
  const Camera& c = scene.camera;
  const std::string where = scene.path.empty() ? std::string("camera") : scene.path;
  if (const std::string problem = camera_problem(c.eye, c.target, c.up); !problem.empty()) input_error(where, problem);
  const float aspect = float(scene.width) / float(scene.height);
  const float left = c.left.value_or(c.bottom * aspect);
  const float right = c.right.value_or(c.top * aspect);
  FrameTransforms f;
  f.view = glm::lookAt(c.eye, c.target, c.up);
  if (const std::string problem = camera_values_problem(c); !problem.empty()) input_error(where, problem);
  f.perspective = c.projection == Projection::perspective;
  f.near = c.near;
  if (!f.perspective)
    f.projection = glm::ortho(left, right, c.bottom, c.top, c.near, c.far);  // z_ndc in [-1,1]
  else if (c.frustum)
    f.projection = glm::frustum(left, right, c.bottom, c.top, c.near, c.far);  // clip w = -z_eye
  else
    f.projection = glm::perspective(glm::radians(c.fovy_deg), aspect, c.near, c.far);
  // NDC -> window: x in [0,W], y in [0,H] (y up), z in [0,1].
  const float w = float(scene.width), h = float(scene.height);
  f.viewport = glm::mat4(1.0f);
  f.viewport[0][0] = w * 0.5f, f.viewport[3][0] = w * 0.5f;
  f.viewport[1][1] = h * 0.5f, f.viewport[3][1] = h * 0.5f;
  f.viewport[2][2] = 0.5f, f.viewport[3][2] = 0.5f;
  f.view_to_window = f.viewport * f.projection * f.view;
  if (!finite(f.view_to_window)) input_error(where, "camera: the view-to-window matrix is not finite (extreme camera values?)");
  return f;
}

ObjectTransforms object_transforms(const ObjectDesc& object, float extra_angle_deg,
                                   const FrameTransforms& frame, const Light& light) {
  glm::mat4 model = glm::translate(glm::mat4(1.0f), object.translation);
  model = glm::rotate(model, glm::radians(object.angle_deg + extra_angle_deg),
                      glm::normalize(object.rotation_axis));
  model = glm::scale(model, object.scale);
  if (const std::string problem = singular_matrix_problem(glm::mat3(model)); !problem.empty())
    input_error(object.mesh, problem);

  ObjectTransforms t;
  t.model = model;
  t.model_to_window = frame.view_to_window * model;
  if (!finite(t.model_to_window)) input_error(object.mesh, "the model-to-window matrix is not finite (extreme scale or translation?)");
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
