#include "view_animation.h"

#include <cmath>

namespace ro {

void AnimationClock::advance(double dt_s, const ViewerState& s) {
  if (!(dt_s > 0.0)) return;  // a clock step backwards (or NaN) changes nothing
  if (s.rotating) spin_s += dt_s;
  if (s.light_rotating) light_s += dt_s;
}

float AnimationClock::angle_deg() const {
  // fmod keeps the angle small, so float precision does not decay over a long session.
  return float(std::fmod(spin_s * double(DEFAULT_SPEED_DEG_S), 360.0));
}

LoadedScene animated_scene(const LoadedScene& base, const ViewerState& s, const AnimationClock& c, int width, int height) {
  LoadedScene out = base;
  out.scene.width = width, out.scene.height = height;
  // P: perspective (fovy 40, near 1, far 100, the scene's eye), or back to the seed's orthographic camera.
  out.scene.camera = s.perspective ? perspective_camera(base.scene.camera) : orthographic_camera(base.scene.camera);
  const float angle = c.angle_deg();
  for (LoadedObject& o : out.objects) {
    // As render_cpu adds --angle (angle_deg + extra, in float), so the default speed's frames
    // are `raster render`'s bit for bit.
    const float turned = o.desc.rotation_speed_deg_s == DEFAULT_SPEED_DEG_S
                             ? angle
                             : float(std::fmod(c.spin_s * double(o.desc.rotation_speed_deg_s), 360.0));
    o.desc.angle_deg = o.desc.angle_deg + turned;
    if (o.id == 0) o.desc.rotation_axis = axis_vector(s.axis);
  }
  if (c.light_s == 0.0) return out;  // the light as the scene puts it, exactly
  const double theta = std::fmod(c.light_s * double(LIGHT_SPEED_DEG_S), 360.0) * (M_PI / 180.0);
  const glm::vec3 p = base.scene.light.position;
  const float cs = float(std::cos(theta)), sn = float(std::sin(theta));
  out.scene.light.position = {p.x * cs + p.z * sn, p.y, -p.x * sn + p.z * cs};
  return out;
}

}  // namespace ro
