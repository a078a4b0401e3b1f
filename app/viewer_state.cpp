#include "viewer_state.h"

#include <cctype>
#include <cstdio>

namespace ro {

std::optional<ViewKey> key_for_char(int c) {
  if (c == 27) return ViewKey::quit;
  if (c < 0 || c > 127) return std::nullopt;
  switch (std::toupper(c)) {
    case 'W': return ViewKey::next_mode;
    case 'R': return ViewKey::toggle_rotation;
    case 'X': return ViewKey::axis_x;
    case 'Y': return ViewKey::axis_y;
    case 'Z': return ViewKey::axis_z;
    case 'L': return ViewKey::toggle_light;
    case 'M': return ViewKey::toggle_model;
    case 'B': return ViewKey::toggle_backend;
    case 'D': return ViewKey::toggle_diff;
    case 'P': return ViewKey::toggle_projection;
    case 'S': return ViewKey::save;
    default: return std::nullopt;
  }
}

KeyEffect apply_key(ViewerState& s, ViewKey key) {
  KeyEffect e;
  auto set_axis = [&](Axis a) {
    // The axis keys act only while the model rotates (as the seed's viewer did).
    if (!s.rotating || s.axis == a) return;
    s.axis = a;
    e.changed = true;
  };
  switch (key) {
    case ViewKey::next_mode:
      s.mode = static_cast<Mode>((static_cast<int>(s.mode) + 1) % MODE_COUNT);
      e.changed = true;
      break;
    case ViewKey::toggle_rotation: s.rotating = !s.rotating, e.changed = true; break;
    case ViewKey::axis_x: set_axis(Axis::xy); break;
    case ViewKey::axis_y: set_axis(Axis::y); break;
    case ViewKey::axis_z: set_axis(Axis::xyz); break;
    case ViewKey::toggle_light: s.light_rotating = !s.light_rotating, e.changed = true; break;
    case ViewKey::toggle_model:
      s.model = s.model == ViewModel::primary ? ViewModel::cube : ViewModel::primary;
      e.changed = true;
      break;
    case ViewKey::toggle_backend:  // cpu -> gpu -> vk-raster -> cpu
      s.backend = s.backend == "cpu" ? "gpu" : s.backend == "gpu" ? "vk-raster" : "cpu";
      e.changed = true;
      break;
    case ViewKey::toggle_diff: s.diff = !s.diff, e.changed = true; break;
    case ViewKey::toggle_projection: s.perspective = !s.perspective, e.changed = true; break;
    case ViewKey::save: e.save = true; break;
    case ViewKey::quit: e.quit = true; break;
  }
  return e;
}

glm::vec3 axis_vector(Axis a) {
  switch (a) {
    case Axis::xy: return {1.0f, 1.0f, 0.0f};
    case Axis::xyz: return {1.0f, 1.0f, 1.0f};
    default: return {0.0f, 1.0f, 0.0f};
  }
}

const char* axis_name(Axis a) {
  switch (a) {
    case Axis::xy: return "1,1,0";
    case Axis::xyz: return "1,1,1";
    default: return "0,1,0";
  }
}

const char* projection_name(const ViewerState& s) { return s.perspective ? "perspective" : "orthographic"; }

std::string window_title(const ViewerState& s, const FrameFacts& f) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, "%s | %zu vertices | %zu triangles | %zu culled | %s | %s | %s | %.1f ms",
                f.model.c_str(), f.vertices, f.triangles, f.culled, std::string(mode_name(s.mode)).c_str(),
                s.backend.c_str(), projection_name(s), f.ms);
  std::string title = buffer;
  if (f.diff_pixels) title += " | diff: " + std::to_string(*f.diff_pixels) + " px";
  return title;
}

std::string state_line(const ViewerState& s, const FrameFacts& f) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "state mode=%s backend=%s model=%s rotating=%d axis=%s light=%d diff=%d projection=%s size=%dx%d angle=%.9g ms=%.2f",
                std::string(mode_name(s.mode)).c_str(), s.backend.c_str(), f.model.c_str(), int(s.rotating),
                axis_name(s.axis), int(s.light_rotating), int(s.diff), projection_name(s), f.width, f.height,
                double(f.angle_deg), f.ms);
  std::string line = buffer;
  if (f.diff_pixels) line += " diff_px=" + std::to_string(*f.diff_pixels);
  return line;
}

}  // namespace ro
