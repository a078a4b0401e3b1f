// What to draw: window, camera, light and objects. Every default is DESIGN.md's seed default;
// a scene file overrides them and command-line options override the scene file.
#pragma once
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mesh.h"
#include "texture.h"

namespace ro {

enum class Projection { orthographic, perspective };

struct Camera {
  glm::vec3 eye{0.0f, 0.0f, 10.0f};
  glm::vec3 target{0.0f, 0.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float bottom = -1.5f, top = 1.5f, near = 8.0f, far = 12.0f;
  // Left and right follow the aspect ratio (l = b*ar, r = t*ar) unless a scene fixes them.
  std::optional<float> left, right;
  // Perspective (docs/perspective.md): the vertical field of view, left/right from the aspect
  // ratio; or, with `frustum`, left/right/bottom/top at the near plane (glFrustum).
  Projection projection = Projection::orthographic;
  float fovy_deg = 40.0f;
  bool frustum = false;
};

// The window's P key and `--projection perspective` on an orthographic camera: the same eye,
// target and up, fovy 40 degrees (or `fovy_deg`), near 1, far 100. A perspective camera keeps its
// values, but for `fovy_deg`, which replaces a frustum.
Camera perspective_camera(Camera c, std::optional<float> fovy_deg = std::nullopt);
// The seed's orthographic camera with c's eye, target and up (c itself when orthographic).
Camera orthographic_camera(const Camera& c);
// Why a camera's projection values are invalid ("camera.KEY: problem"), or "": near > 0 and far >
// near in perspective, fovy in (0, 180), every value finite.
std::string camera_values_problem(const Camera& c);

struct Light {
  glm::vec3 position{0.0f, 0.0f, 10.0f};
  glm::vec3 intensity{1.0f, 1.0f, 1.0f};
};

struct ObjectDesc {
  std::string mesh;     // OBJ path
  std::string texture;  // .tex or image path; "" = the mesh's .mtl texture, else none
  glm::vec3 diffuse{1.0f, 1.0f, 1.0f};
  glm::vec3 scale{2.0f, 2.0f, 2.0f};
  glm::vec3 translation{0.0f, 0.0f, 0.0f};
  glm::vec3 rotation_axis{0.0f, 1.0f, 0.0f};
  float angle_deg = 0.0f;              // rotation about rotation_axis at time 0
  float rotation_speed_deg_s = 45.0f;  // for the animated window; still renders ignore it
  int draw_order = 0;                  // smaller is drawn first (and wins exact depth ties)
};

struct Scene {
  std::string path;  // the scene file, "" for the built-in default
  int width = 1600, height = 900;
  Camera camera;
  Light light;
  glm::vec3 background{0.0f, 0.0f, 0.0f};
  std::vector<ObjectDesc> objects;
};

// An object with its mesh and texture loaded. `id` is its index in the scene file.
struct LoadedObject {
  int id = 0;
  ObjectDesc desc;
  std::shared_ptr<const Mesh> mesh;
  std::shared_ptr<const Texture> texture;  // null: texture modes use white texels
};

struct LoadedScene {
  Scene scene;
  std::vector<LoadedObject> objects;  // in draw order
};

// The project's own assets folder: RASTER_ASSETS, else an installed raster's
// (install_dirs.h), else the one in the source tree.
std::string asset_dir();
// The shared test assets, ../shared/assets (RASTER_SHARED_ASSETS, else the folder CMake found:
// cmake/shared_assets.cmake).
std::string shared_asset_dir();
// The default scene: the seed defaults with the project's procedural model and texture.
Scene default_scene();
// The bundled two-object scene for the multi-object mode.
std::string multi_object_scene_path();

// Reads a scene file (JSON; see docs/scene-format.md). Unknown keys and wrong types are errors.
Scene load_scene_file(const std::string& path);
// The scene as a scene file that load_scene_file reads back to the same scene: every key
// written, paths absolute (an external rasterizer's case file, docs/external.md).
std::string scene_json(const Scene& scene);

// Loads every object's mesh and texture, and orders the objects for drawing.
LoadedScene load_scene(const Scene& scene);

// Checks a framebuffer size against the limits (1..MAX_FRAMEBUFFER_SIDE a side).
void check_size(const std::string& where, long long width, long long height);
// Parses WIDTHxHEIGHT and checks it; `where` names the option or file in errors.
void parse_size(const std::string& where, const std::string& text, int& width, int& height);

}  // namespace ro
