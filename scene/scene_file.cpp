// Scene files (JSON), read strictly (json_reader.h).
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "../shaders/raster_shared.h"
#include "errors.h"
#include "install_dirs.h"
#include "json_reader.h"
#include "procedural_mesh.h"
#include "scene.h"
#include "text_parse.h"
#include "transforms.h"

namespace ro {
namespace {

using nlohmann::json;

void read_camera(const JsonReader& r, const json& j, Camera& c) {
  r.only_keys(j, "camera", {"projection", "fovy_deg", "eye", "target", "up", "left", "right", "bottom", "top", "near", "far"});
  if (j.contains("projection")) {
    const std::string p = r.string(j["projection"], "camera.projection", "\"orthographic\" or \"perspective\"");
    if (p == "perspective") c = perspective_camera(c);
    else if (p != "orthographic") r.fail("camera.projection", "expected \"orthographic\" or \"perspective\", not \"" + p + "\"");
  }
  const bool perspective = c.projection == Projection::perspective;
  if (j.contains("fovy_deg")) {
    if (!perspective) r.fail("camera.fovy_deg", "only for \"projection\": \"perspective\"");
    c.fovy_deg = r.number(j["fovy_deg"], "camera.fovy_deg");
  }
  if (j.contains("eye")) c.eye = r.vec3(j["eye"], "camera.eye");
  if (j.contains("target")) c.target = r.vec3(j["target"], "camera.target");
  if (j.contains("up")) c.up = r.vec3(j["up"], "camera.up");
  if (j.contains("left")) c.left = r.number(j["left"], "camera.left");
  if (j.contains("right")) c.right = r.number(j["right"], "camera.right");
  if (j.contains("bottom")) c.bottom = r.number(j["bottom"], "camera.bottom");
  if (j.contains("top")) c.top = r.number(j["top"], "camera.top");
  if (j.contains("near")) c.near = r.number(j["near"], "camera.near");
  if (j.contains("far")) c.far = r.number(j["far"], "camera.far");
  if (c.left.has_value() != c.right.has_value()) r.fail("camera", "give both left and right, or neither");
  if (perspective) {
    const int sides = int(j.contains("left")) + int(j.contains("right")) + int(j.contains("bottom")) + int(j.contains("top"));
    if (sides > 0 && j.contains("fovy_deg"))
      r.fail("camera.fovy_deg", "give fovy_deg or left/right/bottom/top at the near plane, not both");
    if (sides > 0 && sides < 4) r.fail("camera", "a perspective frustum needs all of left, right, bottom and top");
    c.frustum = sides == 4;
  }
  if (const std::string problem = camera_values_problem(c); !problem.empty())
    r.fail(problem.substr(0, problem.find(':')), problem.substr(problem.find(':') + 2));
  if (!(c.top > c.bottom)) r.fail("camera", "top must be greater than bottom");
  if (c.left && !(*c.right > *c.left)) r.fail("camera", "right must be greater than left");
  if (!(c.far > c.near)) r.fail("camera", "far must be greater than near");
  if (const std::string problem = camera_problem(c.eye, c.target, c.up); !problem.empty())
    r.fail(problem.substr(0, problem.find(':')), problem.substr(problem.find(':') + 2));
}

ObjectDesc read_object(const JsonReader& r, const json& j, const std::string& key) {
  r.only_keys(j, key, {"mesh", "texture", "diffuse", "scale", "translation", "rotation_axis",
                       "angle_deg", "rotation_speed_deg_s", "draw_order"});
  ObjectDesc o;
  if (!j.contains("mesh")) r.fail(key + ".mesh", "missing (every object needs a mesh)");
  o.mesh = r.string(j["mesh"], key + ".mesh", "a string (a file path or procedural:KIND:PARAMETERS)");
  if (!is_procedural_mesh(o.mesh)) o.mesh = r.relative_to_file(o.mesh);
  if (j.contains("texture")) o.texture = r.path(j["texture"], key + ".texture");
  if (j.contains("diffuse")) o.diffuse = r.vec3(j["diffuse"], key + ".diffuse");
  if (j.contains("scale")) {
    const json& s = j["scale"];
    o.scale = s.is_number() ? glm::vec3(r.number(s, key + ".scale")) : r.vec3(s, key + ".scale");
  }
  if (j.contains("translation")) o.translation = r.vec3(j["translation"], key + ".translation");
  if (j.contains("rotation_axis")) o.rotation_axis = r.vec3(j["rotation_axis"], key + ".rotation_axis");
  if (j.contains("angle_deg")) o.angle_deg = r.number(j["angle_deg"], key + ".angle_deg");
  if (j.contains("rotation_speed_deg_s"))
    o.rotation_speed_deg_s = r.number(j["rotation_speed_deg_s"], key + ".rotation_speed_deg_s");
  if (j.contains("draw_order")) o.draw_order = r.integer(j["draw_order"], key + ".draw_order");
  if (glm::length(o.rotation_axis) == 0.0f) r.fail(key + ".rotation_axis", "must not be zero");
  return o;
}

}  // namespace

std::string asset_dir() {
  if (const char* env = std::getenv("RASTER_ASSETS")) return env;
  if (std::string installed = installed_data_dir("assets"); !installed.empty()) return installed;
  return RASTER_ASSET_DIR;
}

std::string shared_asset_dir() {
  if (const char* env = std::getenv("RASTER_SHARED_ASSETS")) return env;
  return RASTER_SHARED_ASSET_DIR;
}

Scene default_scene() {
  Scene s;
  ObjectDesc o;
  o.mesh = asset_dir() + "/meshes/torus_knot.obj";
  o.texture = asset_dir() + "/textures/checker.tex";
  s.objects.push_back(o);
  return s;
}

std::string multi_object_scene_path() { return asset_dir() + "/scenes/multi_object.json"; }

void check_size(const std::string& where, long long width, long long height) {
  if (width < 1 || height < 1 || width > MAX_FRAMEBUFFER_SIDE || height > MAX_FRAMEBUFFER_SIDE)
    input_error(where, "size " + std::to_string(width) + "x" + std::to_string(height) +
                           " is outside 1x1 .. " + std::to_string(MAX_FRAMEBUFFER_SIDE) + "x" +
                           std::to_string(MAX_FRAMEBUFFER_SIDE));
}

void parse_size(const std::string& where, const std::string& text, int& width, int& height) {
  long long w = 0, h = 0;
  if (!parse_digits_pair(text, 'x', 9, w, h))
    input_error(where, "expected WIDTHxHEIGHT such as 1600x900, got '" + text + "'");
  check_size(where, w, h);
  width = int(w), height = int(h);
}

Scene load_scene_file(const std::string& path) {
  const json j = read_json_file(path, "scene file");
  JsonReader r{path};
  r.only_keys(j, "", {"window", "camera", "light", "background", "objects"});
  Scene s;
  s.path = path;
  if (j.contains("window")) {
    const json& w = j["window"];
    r.only_keys(w, "window", {"width", "height"});
    if (w.contains("width")) s.width = r.integer(w["width"], "window.width");
    if (w.contains("height")) s.height = r.integer(w["height"], "window.height");
    check_size(path, s.width, s.height);
  }
  if (j.contains("camera")) read_camera(r, j["camera"], s.camera);
  if (j.contains("light")) {
    const json& l = j["light"];
    r.only_keys(l, "light", {"position", "intensity"});
    if (l.contains("position")) s.light.position = r.vec3(l["position"], "light.position");
    if (l.contains("intensity")) s.light.intensity = r.vec3(l["intensity"], "light.intensity");
  }
  if (j.contains("background")) s.background = r.vec3(j["background"], "background");
  if (!j.contains("objects")) r.fail("objects", "missing (a scene needs at least one object)");
  const json& objects = j["objects"];
  if (!objects.is_array() || objects.empty()) r.fail("objects", "expected a non-empty array");
  for (size_t i = 0; i < objects.size(); ++i)
    s.objects.push_back(read_object(r, objects[i], "objects[" + std::to_string(i) + "]"));
  return s;
}

LoadedScene load_scene(const Scene& scene) {
  LoadedScene loaded{scene, {}};
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    LoadedObject o;
    o.id = int(i);
    o.desc = scene.objects[i];
    auto mesh = std::make_shared<Mesh>(is_procedural_mesh(o.desc.mesh) ? make_procedural_mesh(o.desc.mesh)
                                                                       : load_obj(o.desc.mesh));
    analyse_shape(*mesh);
    std::string texture = o.desc.texture.empty() ? mesh->material_texture : o.desc.texture;
    if (!texture.empty()) o.texture = std::make_shared<Texture>(load_texture(texture));
    o.mesh = mesh;
    loaded.objects.push_back(o);
  }
  std::stable_sort(loaded.objects.begin(), loaded.objects.end(),
                   [](const LoadedObject& a, const LoadedObject& b) { return a.desc.draw_order < b.desc.draw_order; });
  return loaded;
}

std::string scene_json(const Scene& s) {
  auto vec = [](glm::vec3 v) { return json::array({v.x, v.y, v.z}); };
  auto absolute = [](const std::string& path) {
    return path.empty() || is_procedural_mesh(path) || path.rfind("procedural:", 0) == 0
               ? path
               : std::filesystem::absolute(path).lexically_normal().string();
  };
  json camera = {{"eye", vec(s.camera.eye)}, {"target", vec(s.camera.target)}, {"up", vec(s.camera.up)},
                 {"bottom", s.camera.bottom}, {"top", s.camera.top}, {"near", s.camera.near}, {"far", s.camera.far}};
  if (s.camera.left) camera["left"] = *s.camera.left, camera["right"] = *s.camera.right;
  if (s.camera.projection == Projection::perspective) {
    camera["projection"] = "perspective";
    if (!s.camera.frustum) camera["fovy_deg"] = s.camera.fovy_deg, camera.erase("bottom"), camera.erase("top");
  }
  json objects = json::array();
  for (const ObjectDesc& o : s.objects) {
    json j = {{"mesh", absolute(o.mesh)}, {"diffuse", vec(o.diffuse)}, {"scale", vec(o.scale)},
              {"translation", vec(o.translation)}, {"rotation_axis", vec(o.rotation_axis)}, {"angle_deg", o.angle_deg},
              {"rotation_speed_deg_s", o.rotation_speed_deg_s}, {"draw_order", o.draw_order}};
    if (!o.texture.empty()) j["texture"] = absolute(o.texture);
    objects.push_back(j);
  }
  const json j = {{"window", {{"width", s.width}, {"height", s.height}}},
                  {"camera", camera},
                  {"light", {{"position", vec(s.light.position)}, {"intensity", vec(s.light.intensity)}}},
                  {"background", vec(s.background)},
                  {"objects", objects}};
  return j.dump(2) + "\n";
}

}  // namespace ro
