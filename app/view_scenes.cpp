#include "view_scenes.h"

#include <filesystem>

#include "scene.h"

namespace ro {

SceneChoice view_scene_choice(const ViewSources& src, Mode mode, ViewModel model, const std::string& shared_dir,
                              const std::string& asset_dir) {
  SceneChoice c;
  c.scene = src.scene;
  c.projection = src.projection, c.fovy_deg = src.fovy_deg;
  if (model == ViewModel::cube) {
    c.mesh = asset_dir + "/meshes/cube.obj";
    c.texture = src.texture;
    return c;
  }
  if (!src.mesh.empty()) {
    c.mesh = src.mesh, c.texture = src.texture;
    return c;
  }
  const std::string ogre = shared_dir + "/meshes/ogre.obj";
  if (src.scene.empty() && mode != Mode::multi_object && std::filesystem::exists(ogre)) {
    c.mesh = ogre;
    const std::string png = shared_dir + "/textures/ogre.png";
    c.texture = !src.texture.empty() ? src.texture : std::filesystem::exists(png) ? png : "";
    return c;
  }
  c.texture = src.texture;  // the scene's own object, perhaps with another texture
  return c;
}

const LoadedScene& ViewScenes::get(Mode mode, ViewModel model) {
  const auto key = std::make_pair(mode == Mode::multi_object, model);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  const SceneChoice choice = view_scene_choice(sources_, mode, model, shared_asset_dir(), asset_dir());
  return cache_.emplace(key, load_chosen_scene(choose_scene(mode, choice), choice)).first->second;
}

}  // namespace ro
