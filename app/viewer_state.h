// What `raster view` shows, and how each key changes it: pure logic, no window, so the keys and
// the title are unit-tested (tests/test_viewer_state.cpp). docs/view.md lists the keys.
#pragma once
#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "mode.h"

namespace ro {

enum class ViewKey { next_mode, toggle_rotation, axis_x, axis_y, axis_z, toggle_light, toggle_model, toggle_backend, toggle_diff, toggle_projection, save, quit };

// The model's rotation axis while R rotates it: Y (0,1,0), X (1,1,0), Z (1,1,1).
enum class Axis { y, xy, xyz };
// M toggles between the primary model (--mesh, else the shared ogre, else the scene's own) and the cube.
enum class ViewModel { primary, cube };

struct ViewerState {
  Mode mode = Mode::texture_smooth;
  std::string backend = "cpu";  // "cpu", "gpu" or "vk-raster" (B cycles them)
  ViewModel model = ViewModel::primary;
  bool rotating = true;
  Axis axis = Axis::y;
  bool light_rotating = false;
  bool diff = false;
  bool perspective = false;  // P: the scene's camera made perspective (scene.h's perspective_camera)
};

struct KeyEffect {
  bool changed = false;  // the state changed: show a new frame (and --print-state a line)
  bool save = false;     // S: save the frame on screen
  bool quit = false;     // Esc
};

// The key for a letter (case-insensitive) or Esc (27); nullopt for any other.
std::optional<ViewKey> key_for_char(int c);
KeyEffect apply_key(ViewerState& state, ViewKey key);

glm::vec3 axis_vector(Axis axis);
const char* axis_name(Axis axis);  // "0,1,0", "1,1,0", "1,1,1"

// What the last frame drew, for the title and the state line.
struct FrameFacts {
  std::string model;  // mesh names joined by '+', as RenderStats::model
  std::size_t vertices = 0, triangles = 0, culled = 0;
  double ms = 0.0;    // the shown backend's render time
  int width = 0, height = 0;
  float angle_deg = 0.0f;  // the clock's angle (AnimationClock::angle_deg): `raster render --angle`
  std::optional<std::size_t> diff_pixels;  // diff view: pixels where cpu and the other backend disagree
};

// "ogre | 19985 vertices | 39856 triangles | 11194 culled | faceted | cpu | orthographic | 12.3 ms",
// then " | diff: N px" in the diff view.
std::string window_title(const ViewerState& state, const FrameFacts& frame);
const char* projection_name(const ViewerState& state);  // "orthographic" or "perspective"
// One line for --print-state: "state mode=... backend=... model=... rotating=0|1 axis=x,y,z
// light=0|1 diff=0|1 projection=orthographic|perspective size=WxH angle=A ms=..." (+ " diff_px=N" in the diff view); A with 9
// significant digits, which give the float back exactly.
std::string state_line(const ViewerState& state, const FrameFacts& frame);

}  // namespace ro
