#include "scene_choice.h"

#include <iostream>
#include <memory>

#include "errors.h"

namespace ro {

void apply_projection(const SceneChoice& c, Camera& camera) {
  if (c.projection == "perspective") {
    camera = perspective_camera(camera, c.fovy_deg);
  } else if (c.projection == "orthographic") {
    if (c.fovy_deg) input_error("--fovy", "only with a perspective camera, not with --projection orthographic");
    camera = orthographic_camera(camera);  // the seed's orthographic values, the eye kept
  } else if (!c.projection.empty()) {
    input_error("--projection", "expected orthographic or perspective, not \"" + c.projection + "\"");
  } else if (c.fovy_deg) {
    if (camera.projection != Projection::perspective)
      input_error("--fovy", "the scene's camera is orthographic: add --projection perspective");
    camera = perspective_camera(camera, c.fovy_deg);
  }
  if (const std::string problem = camera_values_problem(camera); !problem.empty())
    input_error(c.fovy_deg && problem.rfind("camera.fovy_deg", 0) == 0 ? "--fovy" : "camera", problem);
}

Scene choose_scene(Mode mode, const SceneChoice& c) {
  Scene s = !c.scene.empty()              ? load_scene_file(c.scene)
            : mode == Mode::multi_object  ? load_scene_file(multi_object_scene_path())
                                          : default_scene();
  if (!c.size.empty()) parse_size("--size", c.size, s.width, s.height);
  apply_projection(c, s.camera);
  if (!c.mesh.empty()) s.objects[0].mesh = c.mesh, s.objects[0].texture = c.texture;
  else if (!c.texture.empty()) s.objects[0].texture = c.texture;
  return s;
}

LoadedScene load_chosen_scene(const Scene& s, const SceneChoice& c) {
  LoadedScene loaded = load_scene(s);
  for (LoadedObject& obj : loaded.objects) {
    const Mesh& m = *obj.mesh;
    if (m.normals_computed) std::cerr << "note: " << m.path << " has no normals; using averaged face normals\n";
    if (!m.has_uvs) std::cerr << "note: " << m.path << " has no texture coordinates; texture modes use white texels\n";
    if (obj.id == 0 && !c.mesh.empty() && !obj.texture && m.has_uvs) {
      obj.texture = std::make_shared<Texture>(load_texture(default_scene().objects[0].texture));
      std::cerr << "note: no texture for " << m.path << "; using the default checker\n";
    }
  }
  return loaded;
}

const LoadedScene& SceneCache::get(Mode mode, const SceneChoice& c) {
  const Key key{c.scene, c.mesh, c.texture, c.size, mode == Mode::multi_object && c.scene.empty(), c.projection,
                c.fovy_deg.value_or(-1.0f)};
  auto it = cache_.find(key);
  if (it == cache_.end()) it = cache_.emplace(key, load_chosen_scene(choose_scene(mode, c), c)).first;
  return it->second;
}

}  // namespace ro
